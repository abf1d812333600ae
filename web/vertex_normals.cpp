#include "web/vertex_normals.h"

namespace ergc::web {

std::vector<float> area_weighted_vertex_normals(const Mesh& mesh) {
  std::vector<Vec3> sums(mesh.positions.size());
  for (const Triangle& t : mesh.triangles) {
    const Vec3& a = mesh.positions[t[0]];
    const Vec3 twice_area_normal = cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a);
    for (VertexIndex v : t) sums[v] = sums[v] + twice_area_normal;
  }
  std::vector<float> normals;
  normals.reserve(3 * sums.size());
  for (const Vec3& n : sums) {
    const double length = norm(n);
    const Vec3 unit = length > 0 ? n * (1 / length) : Vec3{};
    normals.insert(normals.end(), {static_cast<float>(unit.x), static_cast<float>(unit.y),
                                   static_cast<float>(unit.z)});
  }
  return normals;
}

}  // namespace ergc::web
