#include "decoder/tiling.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace ergc::decoder {

namespace {

double triangle_area(const Vec3& x, const Vec3& y, const Vec3& z) {
  return 0.5 * norm(cross(y - x, z - x));
}

}  // namespace

BandGeometry::BandGeometry(const std::vector<Vec3>& positions, std::span<const VertexIndex> a,
                           std::span<const VertexIndex> b)
    : a_(a.begin(), a.end()), b_(b.begin(), b.end()) {
  const std::size_t m = a.size(), n = b.size();
  length_.resize(m * n);
  area_a_.resize(m * n);
  area_b_.resize(m * n);
  for (std::size_t x = 0; x < m; ++x) {
    const Vec3 &p = positions[a[x]], &before = positions[a[(x + m - 1) % m]];
    for (std::size_t y = 0; y < n; ++y) {
      const Vec3& q = positions[b[y]];
      length_[x * n + y] = norm(p - q);
      area_a_[x * n + y] = triangle_area(p, before, q);
      area_b_[x * n + y] = triangle_area(p, positions[b[(y + n - 1) % n]], q);
    }
  }
}

bool BandGeometry::fits(std::span<const VertexIndex> a, std::span<const VertexIndex> b) const {
  if (a.size() != a_.size() || !std::equal(b.begin(), b.end(), b_.begin(), b_.end()) || a.empty())
    return false;
  const auto at = std::find(a_.begin(), a_.end(), a[0]);
  if (at == a_.end()) return false;
  const auto r = static_cast<std::size_t>(at - a_.begin());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != a_[(i + r) % a.size()]) return false;
  return true;
}

void tile_band(const std::vector<Vec3>& positions, std::span<const VertexIndex> a,
               std::span<const VertexIndex> b, std::vector<Triangle>& out, BandCriterion criterion,
               const BandGeometry* geometry) {
  assert(!geometry || geometry->fits(a, b));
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
  // Each point's arc-length parameter, for kParameter.
  std::vector<double> param_a(m + 1), param_b(n + 1);
  for (std::size_t i = 0; i <= m; ++i) param_a[i] = at_a[i] / std::max(perimeter_a, 1e-300);
  for (std::size_t j = 0; j <= n; ++j) param_b[j] = at_b[j] / std::max(perimeter_b, 1e-300);
  // Where a_i and b_j sit in `geometry`'s rings.
  std::vector<std::size_t> slot_a, slot_b;
  if (geometry) {
    const auto r = static_cast<std::size_t>(
        std::find(geometry->a_.begin(), geometry->a_.end(), a[0]) - geometry->a_.begin());
    for (std::size_t i = 0; i <= m; ++i) slot_a.push_back(((i + r) % m) * n);
    for (std::size_t j = 0; j <= n; ++j) slot_b.push_back((j + shift) % n);
  }
  // cost[i][j]: cheapest path from (0, 0) to (i, j); step[i][j] = 1 when the
  // last move advanced on a, 2 on b. Both moves into (i, j) add the spanning
  // edge a_i - b_j, whose length is found once; on equal cost the move on a
  // wins. Every cell but (0, 0) is written below, so neither is initialised.
  const std::size_t w = n + 1;
  const std::unique_ptr<double[]> cost(new double[(m + 1) * w]);
  const std::unique_ptr<std::uint8_t[]> step(new std::uint8_t[(m + 1) * w]);
  // costs(i, j, on_b): the costs of the triangles (a_i-1, a_i, b_j) and,
  // with on_b, (a_i, b_j, b_j-1), which add the spanning edge a_i - b_j.
  const auto run = [&](auto costs) {
    cost[0] = 0;
    step[0] = 0;
    // Every spanning edge must join a distinct pair of vertices: the path
    // leaves (0, 0) along a, enters the last column only above row 0 and the
    // last row only in the last column (so no vertex pair recurs modulo m, n).
    for (std::size_t j = 1; j <= n; ++j)
      cost[j] = std::numeric_limits<double>::infinity(), step[j] = 0;
    for (std::size_t i = 1; i <= m; ++i) {
      double* row = &cost[i * w];
      const double* above = &cost[(i - 1) * w];
      std::uint8_t* steps = &step[i * w];
      row[0] = std::numeric_limits<double>::infinity();
      steps[0] = 0;
      if (i != m) {
        const double c = above[0] + costs(i, 0, std::false_type{}).first;
        if (c < row[0]) row[0] = c, steps[0] = 1;
      }
      for (std::size_t j = 1; j <= n; ++j) {
        const auto [on_a, on_b] = costs(i, j, std::true_type{});
        double best = std::numeric_limits<double>::infinity();
        std::uint8_t from = 0;
        const double c = above[j] + on_a;
        if (c < best) best = c, from = 1;
        if (!(j == n && i != m)) {
          const double d = row[j - 1] + on_b;
          if (d < best) best = d, from = 2;
        }
        row[j] = best;
        steps[j] = from;
      }
    }
  };
  switch (criterion) {
    case BandCriterion::kParameter:
      run([&](std::size_t i, std::size_t j, auto) {
        const double c = std::abs(param_a[i] - param_b[j]);
        return std::pair{c, c};
      });
      break;
    case BandCriterion::kLength:
      if (geometry) {
        run([&](std::size_t i, std::size_t j, auto) {
          const double c = geometry->length_[slot_a[i] + slot_b[j]];
          return std::pair{c, c};
        });
      } else {
        run([&](std::size_t i, std::size_t j, auto) {
          const double c = norm(pa[i] - pb[j]);
          return std::pair{c, c};
        });
      }
      break;
    case BandCriterion::kArea:
      // Area, plus a little of the spanning edge's length.
      if (geometry) {
        run([&](std::size_t i, std::size_t j, auto) {
          const std::size_t k = slot_a[i] + slot_b[j];
          const double tie = tie_weight * geometry->length_[k];
          return std::pair{geometry->area_a_[k] + tie, geometry->area_b_[k] + tie};
        });
      } else {
        run([&](std::size_t i, std::size_t j, auto on_b) {
          const double tie = tie_weight * norm(pa[i] - pb[j]);
          const double to_a = triangle_area(pa[i], pa[i - 1], pb[j]) + tie;
          if constexpr (decltype(on_b)::value) {
            return std::pair{to_a, triangle_area(pa[i], pb[j - 1], pb[j]) + tie};
          } else {
            return std::pair{to_a, 0.0};
          }
        });
      }
      break;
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
