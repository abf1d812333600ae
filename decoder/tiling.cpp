#include "decoder/tiling.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace ergc::decoder {

void tile_band(const std::vector<Vec3>& positions, std::span<const VertexIndex> a,
               std::span<const VertexIndex> b, std::vector<Triangle>& out,
               BandCriterion criterion) {
  const std::size_t m = a.size(), n = b.size();
  assert(m >= 3 && n >= 3);
  std::size_t shift = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < n; ++j) {
    const Vec3 d = positions[b[j]] - positions[a[0]];
    if (dot(d, d) < best) best = dot(d, d), shift = j;
  }
  const auto va = [&](std::size_t i) { return a[i % m]; };
  const auto vb = [&](std::size_t j) { return b[(j + shift) % n]; };
  // The rings' points from the aligned starts, each closed by its first
  // point again: the program below reads them m n times.
  std::vector<Vec3> pa(m + 1), pb(n + 1);
  for (std::size_t i = 0; i <= m; ++i) pa[i] = positions[va(i)];
  for (std::size_t j = 0; j <= n; ++j) pb[j] = positions[vb(j)];

  // Area decides; a little of the spanning edge's length breaks its ties
  // (on a straight wall every fan of one edge to the ring above has the same
  // area, and the longest fans would win as often as the ladder).
  double perimeter_a = 0, perimeter_b = 0;
  std::vector<double> at_a(m + 1, 0), at_b(n + 1, 0);  // arc length from the aligned start
  for (std::size_t i = 0; i < m; ++i) at_a[i + 1] = perimeter_a += norm(pa[i + 1] - pa[i]);
  for (std::size_t j = 0; j < n; ++j) at_b[j + 1] = perimeter_b += norm(pb[j + 1] - pb[j]);
  const double tie_weight = 0.05 * (perimeter_a + perimeter_b) / static_cast<double>(m + n);
  const auto area = [](const Vec3& x, const Vec3& y, const Vec3& z) {
    return 0.5 * norm(cross(y - x, z - x));
  };
  // The cost of a triangle that adds the spanning edge a_i - b_j (of length
  // `length`), its other corner `third`.
  const auto triangle_cost = [&](std::size_t i, std::size_t j, const Vec3& third, double length) {
    switch (criterion) {
      case BandCriterion::kLength:
        return length;
      case BandCriterion::kParameter:
        return std::abs(at_a[i] / std::max(perimeter_a, 1e-300) -
                        at_b[j] / std::max(perimeter_b, 1e-300));
      case BandCriterion::kArea:
        break;
    }
    return area(pa[i], third, pb[j]) + tie_weight * length;
  };

  // cost[i][j]: cheapest path from (0, 0) to (i, j); step[i][j] = 1 when the
  // last move advanced on a, 2 on b. Both moves into (i, j) add the spanning
  // edge a_i - b_j, whose length is found once; on equal cost the move on a wins.
  const std::size_t w = n + 1;
  std::vector<double> cost((m + 1) * w, std::numeric_limits<double>::infinity());
  std::vector<std::uint8_t> step((m + 1) * w, 0);
  cost[0] = 0;
  for (std::size_t i = 0; i <= m; ++i) {
    for (std::size_t j = i == 0 ? 1 : 0; j <= n; ++j) {
      const double length = criterion == BandCriterion::kParameter ? 0 : norm(pa[i] - pb[j]);
      double best = std::numeric_limits<double>::infinity();
      std::uint8_t from = 0;
      // Every spanning edge must join a distinct pair of vertices: the path
      // leaves (0, 0) along a, enters the last column only above row 0 and the
      // last row only in the last column (so no vertex pair recurs modulo m, n).
      if (i > 0 && !(i == m && j == 0)) {  // triangle (a_i-1, a_i, b_j)
        const double c = cost[(i - 1) * w + j] + triangle_cost(i, j, pa[i - 1], length);
        if (c < best) best = c, from = 1;
      }
      if (j > 0 && i > 0 && !(j == n && i != m)) {  // triangle (a_i, b_j, b_j-1)
        const double c = cost[i * w + j - 1] + triangle_cost(i, j, pb[j - 1], length);
        if (c < best) best = c, from = 2;
      }
      cost[i * w + j] = best;
      step[i * w + j] = from;
    }
  }
  const std::size_t first = out.size();
  std::size_t i = m, j = n;
  while (i > 0 || j > 0) {
    if (step[i * w + j] == 1) {
      --i;
      out.push_back({va(i), va(i + 1), vb(j)});
    } else {
      --j;
      out.push_back({va(i), vb(j + 1), vb(j)});
    }
  }
  std::reverse(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

std::optional<ZippedRing> zip_fingers(const std::vector<Vec3>& positions,
                                      std::span<const VertexIndex> ring, double width) {
  const std::size_t m = ring.size();
  if (m < 6 || !(width > 0)) return std::nullopt;
  const auto at = [&](std::ptrdiff_t i) {
    const auto n = static_cast<std::ptrdiff_t>(m);
    return static_cast<std::size_t>(((i % n) + n) % n);
  };
  const auto point = [&](std::ptrdiff_t i) { return positions[ring[at(i)]]; };
  struct Finger {
    std::ptrdiff_t left, right;  // the outermost rung: left, the tip edge, right
    double length;               // along the ring from left to right
  };
  // The finger's width at point `next` as the ladder reaches it: its
  // distance to the other side's next edge out from `other`, the rung's end
  // there (a point to a point would count the sides' offset along the finger).
  const auto width_at = [&](std::ptrdiff_t next, std::ptrdiff_t other, std::ptrdiff_t out) {
    const Vec3 p = point(next), a = point(other), ab = point(other + out) - a;
    const double t = std::clamp(dot(p - a, ab) / std::max(dot(ab, ab), 1e-300), 0.0, 1.0);
    return norm(p - (a + ab * t));
  };
  // From each edge of the ring as the tip, the ladder grows while the
  // finger is within `width`, by the side whose next rung is shorter.
  const auto grow = [&](std::ptrdiff_t tip) {
    Finger f{tip, tip + 1, norm(point(tip + 1) - point(tip))};
    if (f.length > width) return f;
    while (f.right - f.left + 3 < static_cast<std::ptrdiff_t>(m)) {
      const bool left_fits = width_at(f.left - 1, f.right, 1) <= width;
      const bool right_fits = width_at(f.right + 1, f.left, -1) <= width;
      if (!left_fits && !right_fits) break;
      const double by_left = norm(point(f.left - 1) - point(f.right));
      const double by_right = norm(point(f.left) - point(f.right + 1));
      if (left_fits && (!right_fits || by_left <= by_right)) {
        f.length += norm(point(f.left) - point(f.left - 1));
        --f.left;
      } else {
        f.length += norm(point(f.right + 1) - point(f.right));
        ++f.right;
      }
    }
    return f;
  };
  std::vector<Finger> fingers;
  for (std::size_t t = 0; t < m; ++t) {
    const Finger f = grow(static_cast<std::ptrdiff_t>(t));
    // A straight run of the ring makes rungs as long as itself: only one
    // much longer than its widest rung is a finger.
    if (f.right - f.left >= 4 && f.length >= 4 * width) fingers.push_back(f);
  }
  if (fingers.empty()) return std::nullopt;
  std::stable_sort(fingers.begin(), fingers.end(),
                   [](const Finger& x, const Finger& y) { return x.length > y.length; });
  std::vector<bool> inside(m, false);  // strictly between a kept finger's ends
  std::vector<bool> end(m, false);
  ZippedRing out;
  std::size_t removed = 0;
  for (const Finger& f : fingers) {
    bool free = true;
    for (std::ptrdiff_t i = f.left; i <= f.right && free; ++i) free = !inside[at(i)] && !end[at(i)];
    if (!free || removed + static_cast<std::size_t>(f.right - f.left - 1) + 3 > m) continue;
    for (std::ptrdiff_t i = f.left + 1; i < f.right; ++i) inside[at(i)] = true;
    end[at(f.left)] = end[at(f.right)] = true;
    removed += static_cast<std::size_t>(f.right - f.left - 1);
    // Triangulated from the outermost rung in, each step cutting off the
    // shorter next rung: (l, l + 1, r) or (l, r - 1, r), each using a ring
    // edge as given and the rung outside it reversed, down to the tip edge.
    std::ptrdiff_t l = f.left, r = f.right;
    while (r - l > 1) {
      const double by_left = norm(point(l + 1) - point(r));
      const double by_right = norm(point(l) - point(r - 1));
      if (by_left <= by_right) {
        out.ladder.push_back({ring[at(l)], ring[at(l + 1)], ring[at(r)]});
        ++l;
      } else {
        out.ladder.push_back({ring[at(l)], ring[at(r - 1)], ring[at(r)]});
        --r;
      }
    }
  }
  if (removed == 0) return std::nullopt;
  for (std::size_t i = 0; i < m; ++i)
    if (!inside[i]) out.ring.push_back(ring[i]);
  return out;
}

}  // namespace ergc::decoder
