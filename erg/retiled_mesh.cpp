#include "erg/retiled_mesh.h"

#include <algorithm>

namespace ergc::erg {

RetiledMesh retile(const Mesh& mesh, const MeshEdges& edges, const ErgTrace& trace) {
  const ContourSet& contours = trace.contours;
  const std::vector<SlabIndex>& slab = contours.vertex_slab;
  const auto original = static_cast<VertexIndex>(mesh.positions.size());
  RetiledMesh out;
  out.mesh.positions = mesh.positions;
  out.mesh.positions.insert(out.mesh.positions.end(), contours.cut_position.begin(),
                            contours.cut_position.end());
  out.mesh.triangles.reserve(mesh.triangles.size() + 2 * contours.cut_count());
  out.triangle_region.reserve(out.mesh.triangles.capacity());

  std::vector<VertexIndex> polygon;
  for (FaceIndex t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    const SlabIndex lowest = std::min({slab[tri[0]], slab[tri[1]], slab[tri[2]]});
    const SlabIndex highest = std::max({slab[tri[0]], slab[tri[1]], slab[tri[2]]});
    for (SlabIndex s = lowest; s <= highest; ++s) {
      // Walk the triangle's boundary in its orientation and keep what bounds
      // slab s: corners inside it and cuts on the levels s - 1 and s.
      polygon.clear();
      for (int i = 0; i < 3; ++i) {
        const VertexIndex a = tri[i], b = tri[(i + 1) % 3];
        if (slab[a] == s) polygon.push_back(a);
        const EdgeIndex e = edges.triangle_edges[t][i];
        const SlabIndex low = std::min(slab[a], slab[b]), high = std::max(slab[a], slab[b]);
        const auto add_cut = [&](SlabIndex k) {
          if (k >= low && k < high && (k + 1 == s || k == s)) {
            polygon.push_back(original + contours.cut_begin[e] + (k - low));
          }
        };
        if (slab[a] <= slab[b]) {
          for (SlabIndex k = low; k < high; ++k) add_cut(k);
        } else {
          for (SlabIndex k = high; k-- > low;) add_cut(k);
        }
      }
      const RegionIndex region =
          trace.regions.piece_region[trace.regions.piece_begin[t] + (s - lowest)];
      for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
        out.mesh.triangles.push_back({polygon[0], polygon[i], polygon[i + 1]});
        out.triangle_region.push_back(region);
      }
    }
  }
  return out;
}

}  // namespace ergc::erg
