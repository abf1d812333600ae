#include "tests/decoder_helpers.h"

#include <cmath>
#include <numbers>

#include "decoder/patch_crossing.h"

namespace ergc::test {

SketchNode node_at(const Vec3& representative) {
  SketchNode node;
  node.representative = representative;
  return node;
}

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

std::uint32_t LaidRings::add_ring(const std::vector<decoder::Point2>& uv, double height) {
  decoder::Ring ring;
  ring.uv = uv;
  ring.height = height;
  for (const decoder::Point2& p : uv)
    ring.vertices.push_back(surface.add_vertex(frame.lift(p[0], p[1], height), false));
  rings.push_back(std::move(ring));
  return static_cast<std::uint32_t>(rings.size() - 1);
}

Mesh LaidRings::mesh_of(const std::vector<Triangle>& tris) const {
  return Mesh{surface.positions(), tris};
}

}  // namespace ergc::test
