#include "core/position_grid.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ergc {

PositionGrid::PositionGrid(const BoundingBox& box, int bits)
    : min(box.min), max_q((1L << bits) - 1) {
  const double extent = box.extent();
  step = extent > 0 ? extent / static_cast<double>(max_q) : 1.0;
}

std::array<std::uint16_t, 3> PositionGrid::point_of(const Vec3& p) const {
  std::array<std::uint16_t, 3> q{};
  for (int c = 0; c < 3; ++c) {
    q[c] = static_cast<std::uint16_t>(std::clamp(std::lround((p[c] - min[c]) / step), 0L, max_q));
  }
  return q;
}

int distinct_position_bits(const Mesh& mesh, int bits) {
  BoundingBox box;
  for (const Vec3& p : mesh.positions) box.extend(p);
  std::vector<std::uint64_t> keys(mesh.positions.size());
  for (bits = std::clamp(bits, 1, 16); bits < 16; ++bits) {
    const PositionGrid grid(box, bits);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const auto q = grid.point_of(mesh.positions[v]);
      keys[v] = std::uint64_t{q[0]} << 32 | std::uint64_t{q[1]} << 16 | q[2];
    }
    std::sort(keys.begin(), keys.end());
    if (std::adjacent_find(keys.begin(), keys.end()) == keys.end()) break;
  }
  return bits;
}

}  // namespace ergc
