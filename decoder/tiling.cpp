#include "decoder/tiling.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>

namespace ergc::decoder {

void tile_band(const std::vector<Vec3>& positions, std::span<const VertexIndex> a,
               std::span<const VertexIndex> b, std::vector<Triangle>& out) {
  const std::size_t m = a.size(), n = b.size();
  assert(m >= 3 && n >= 3);
  std::size_t shift = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < n; ++j) {
    const Vec3 d = positions[b[j]] - positions[a[0]];
    if (dot(d, d) < best) best = dot(d, d), shift = j;
  }
  const auto pa = [&](std::size_t i) { return positions[a[i % m]]; };
  const auto pb = [&](std::size_t j) { return positions[b[(j + shift) % n]]; };
  const auto va = [&](std::size_t i) { return a[i % m]; };
  const auto vb = [&](std::size_t j) { return b[(j + shift) % n]; };

  // Area decides; a little of the spanning edge's length breaks its ties
  // (on a straight wall every fan of one edge to the ring above has the same
  // area, and the longest fans would win as often as the ladder).
  double perimeter = 0;
  for (std::size_t i = 0; i < m; ++i) perimeter += norm(pa(i + 1) - pa(i));
  for (std::size_t j = 0; j < n; ++j) perimeter += norm(pb(j + 1) - pb(j));
  const double tie_weight = 0.05 * perimeter / static_cast<double>(m + n);
  const auto area = [](const Vec3& x, const Vec3& y, const Vec3& z) {
    return 0.5 * norm(cross(y - x, z - x));
  };

  // cost[i][j]: cheapest path from (0, 0) to (i, j); step[i][j] = 1 when the
  // last move advanced on a, 2 on b.
  const std::size_t w = n + 1;
  std::vector<double> cost((m + 1) * w, std::numeric_limits<double>::infinity());
  std::vector<std::uint8_t> step((m + 1) * w, 0);
  cost[0] = 0;
  for (std::size_t i = 0; i <= m; ++i) {
    for (std::size_t j = 0; j <= n; ++j) {
      const double here = cost[i * w + j];
      // Every spanning edge must join a distinct pair of vertices: the path
      // leaves (0, 0) along a, enters the last column only above row 0 and the
      // last row only in the last column (so no vertex pair recurs modulo m, n).
      if (i < m &&
          !(i + 1 == m && j == 0)) {  // triangle (a_i, a_i+1, b_j): new spanning edge a_i+1 - b_j
        const double c =
            here + area(pa(i), pa(i + 1), pb(j)) + tie_weight * norm(pa(i + 1) - pb(j));
        if (c < cost[(i + 1) * w + j]) cost[(i + 1) * w + j] = c, step[(i + 1) * w + j] = 1;
      }
      if (j < n && i > 0 &&
          !(j + 1 == n && i != m)) {  // triangle (a_i, b_j+1, b_j): new spanning edge a_i - b_j+1
        const double c =
            here + area(pa(i), pb(j + 1), pb(j)) + tie_weight * norm(pa(i) - pb(j + 1));
        if (c < cost[i * w + j + 1]) cost[i * w + j + 1] = c, step[i * w + j + 1] = 2;
      }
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

}  // namespace ergc::decoder
