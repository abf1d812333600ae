#include "tests/decoder_helpers.h"

#include <cmath>
#include <numbers>

#include "decoder/patch_crossing.h"

namespace ergc::test {

std::vector<bool> everywhere(const Mesh& mesh) {
  return std::vector<bool>(mesh.triangles.size(), true);
}

std::size_t crossing_count(const Mesh& mesh) {
  return decoder::crossing_triangles(mesh.positions, mesh.triangles, everywhere(mesh)).size();
}

std::vector<decoder::Point2> circle(decoder::Point2 center, double radius, int count,
                                    double start) {
  std::vector<decoder::Point2> points;
  for (int i = 0; i < count; ++i) {
    const double angle = start + 2 * std::numbers::pi * i / count;
    points.push_back({center[0] + radius * std::cos(angle), center[1] + radius * std::sin(angle)});
  }
  return points;
}

}  // namespace ergc::test
