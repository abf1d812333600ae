#include "core/vertex_normals.h"

#include <algorithm>
#include <cmath>

namespace ergc {

std::vector<Vec3> area_weighted_vertex_normals(const Mesh& mesh) {
  std::vector<Vec3> sums(mesh.positions.size());
  for (const Triangle& t : mesh.triangles) {
    const Vec3& a = mesh.positions[t[0]];
    const Vec3 n = cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a);
    for (VertexIndex v : t) sums[v] = sums[v] + n;
  }
  for (Vec3& n : sums) {
    const double length = norm(n);
    n = length > 0 && std::isfinite(length) ? n * (1.0 / length) : Vec3{0, 0, 1};
  }
  return sums;
}

std::array<std::int8_t, 4> normal_as_bytes(const Vec3& n) {
  // Of the eight roundings (each component down or up), the one whose
  // dequantized length is nearest 1: plain rounding can be 0.7 % off, and
  // the glTF validator refuses normals that are not unit length.
  const double scaled[3] = {std::clamp(n.x, -1.0, 1.0) * 127.0, std::clamp(n.y, -1.0, 1.0) * 127.0,
                            std::clamp(n.z, -1.0, 1.0) * 127.0};
  std::array<std::int8_t, 4> best{};
  double best_error = HUGE_VAL;
  for (int pick = 0; pick < 8; ++pick) {
    std::array<std::int8_t, 4> bytes{};
    double squared = 0;
    for (int c = 0; c < 3; ++c) {
      const double q = (pick >> c & 1) ? std::ceil(scaled[c]) : std::floor(scaled[c]);
      bytes[c] = static_cast<std::int8_t>(q);
      squared += (q / 127.0) * (q / 127.0);
    }
    const double error = std::abs(std::sqrt(squared) - 1.0);
    if (error < best_error) best_error = error, best = bytes;
  }
  return best;
}

}  // namespace ergc
