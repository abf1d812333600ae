#include "erg/heights.h"

#include <algorithm>

namespace ergc::erg {

VertexHeights measure_heights(const Mesh& mesh, const Vec3& direction) {
  const std::size_t vertex_count = mesh.positions.size();
  VertexHeights h;
  h.heights.resize(vertex_count);
  h.referenced.assign(vertex_count, 0);
  for (const Triangle& t : mesh.triangles) {
    for (VertexIndex v : t) h.referenced[v] = 1;
  }
  // Unreferenced vertices get a height too (T* gives every vertex a slab)
  // but do not widen the range: no level is placed for them.
  for (VertexIndex v = 0; v < vertex_count; ++v) {
    h.heights[v] = dot(mesh.positions[v], direction);
    if (h.referenced[v]) {
      h.min = std::min(h.min, h.heights[v]);
      h.max = std::max(h.max, h.heights[v]);
    }
  }
  return h;
}

}  // namespace ergc::erg
