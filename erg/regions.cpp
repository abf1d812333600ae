#include "erg/regions.h"

#include <algorithm>

namespace ergc::erg {

RegionSet grow_regions(const Mesh& mesh, const MeshEdges& edges, const ContourSet& contours) {
  RegionSet set;
  const std::vector<SlabIndex>& slab = contours.vertex_slab;
  const std::size_t triangle_count = mesh.triangles.size();
  std::vector<SlabIndex> lowest(triangle_count);
  set.piece_begin.resize(triangle_count + 1);
  std::uint32_t pieces = 0;
  for (FaceIndex t = 0; t < triangle_count; ++t) {
    const Triangle& tri = mesh.triangles[t];
    lowest[t] = std::min({slab[tri[0]], slab[tri[1]], slab[tri[2]]});
    set.piece_begin[t] = pieces;
    pieces += std::max({slab[tri[0]], slab[tri[1]], slab[tri[2]]}) - lowest[t] + 1;
  }
  set.piece_begin[triangle_count] = pieces;
  const auto piece = [&](FaceIndex t, SlabIndex s) { return set.piece_begin[t] + (s - lowest[t]); };

  // Every slab an edge spans is an unconstrained sub-edge shared by the pieces
  // of its two triangles in that slab.
  UnionFind pieces_joined(pieces);
  for (EdgeIndex e = 0; e < edges.edge_count(); ++e) {
    const auto [a, b] = edges.endpoints[e];
    const FaceIndex t0 = edges.face(e, 0), t1 = edges.face(e, 1);
    for (SlabIndex s = std::min(slab[a], slab[b]); s <= std::max(slab[a], slab[b]); ++s) {
      pieces_joined.unite(piece(t0, s), piece(t1, s));
    }
  }
  set.piece_region.assign(pieces, kNoIndex);
  std::vector<RegionIndex> region_of_root(pieces, kNoIndex);
  for (FaceIndex t = 0; t < triangle_count; ++t) {
    for (std::uint32_t p = set.piece_begin[t]; p < set.piece_begin[t + 1]; ++p) {
      const std::uint32_t root = pieces_joined.find(p);
      if (region_of_root[root] == kNoIndex) {
        region_of_root[root] = static_cast<RegionIndex>(set.regions.size());
        set.regions.emplace_back().slab = lowest[t] + (p - set.piece_begin[t]);
      }
      set.piece_region[p] = region_of_root[root];
      ++set.regions[region_of_root[root]].faces;
    }
  }
  const auto region_at = [&](FaceIndex t, SlabIndex s) -> Region& {
    return set.regions[set.piece_region[piece(t, s)]];
  };

  // Euler counts of T* per region. Original vertices and sub-edges lie in one
  // region; each cut and contour segment is on the boundary of two.
  std::vector<FaceIndex> vertex_triangle(mesh.positions.size(), kNoIndex);
  for (FaceIndex t = 0; t < triangle_count; ++t) {
    for (VertexIndex v : mesh.triangles[t]) vertex_triangle[v] = t;
  }
  set.vertex_region.assign(mesh.positions.size(), kNoIndex);
  for (VertexIndex v = 0; v < mesh.positions.size(); ++v) {
    if (vertex_triangle[v] == kNoIndex) continue;
    const RegionIndex r = set.piece_region[piece(vertex_triangle[v], slab[v])];
    set.vertex_region[v] = r;
    ++set.regions[r].vertices;
    ++set.regions[r].original_vertices;
  }
  for (EdgeIndex e = 0; e < edges.edge_count(); ++e) {
    const auto [a, b] = edges.endpoints[e];
    const FaceIndex t0 = edges.face(e, 0);
    for (SlabIndex s = std::min(slab[a], slab[b]); s <= std::max(slab[a], slab[b]); ++s) {
      ++region_at(t0, s).edges;
    }
  }
  for (CutIndex c = 0; c < contours.cut_count(); ++c) {
    const FaceIndex t = contours.cut_triangle[c];
    const SlabIndex k = contours.cut_level[c];
    Region& below = region_at(t, k);
    Region& above = region_at(t, k + 1);
    ++below.vertices;
    ++above.vertices;
    ++below.edges;  // the contour segment leaving this cut
    ++above.edges;
  }

  const std::size_t contour_count = contours.contours.size();
  set.contour_below.resize(contour_count);
  set.contour_above.resize(contour_count);
  for (std::uint32_t i = 0; i < contour_count; ++i) {
    const ContourLoop& loop = contours.contours[i];
    const FaceIndex t = contours.cut_triangle[loop.cuts.front()];
    set.contour_below[i] = set.piece_region[piece(t, loop.level)];
    set.contour_above[i] = set.piece_region[piece(t, loop.level + 1)];
    set.regions[set.contour_below[i]].contours.push_back(i);
    set.regions[set.contour_above[i]].contours.push_back(i);
  }
  return set;
}

}  // namespace ergc::erg
