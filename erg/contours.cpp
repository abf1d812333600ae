#include "erg/contours.h"

#include <algorithm>

namespace ergc::erg {

ContourSet insert_contours(const Mesh& mesh, const MeshEdges& edges,
                           const std::vector<double>& heights, const std::vector<double>& levels) {
  ContourSet set;
  const std::size_t vertex_count = mesh.positions.size();
  set.vertex_slab.resize(vertex_count);
  for (VertexIndex v = 0; v < vertex_count; ++v) {
    set.vertex_slab[v] = static_cast<SlabIndex>(
        std::upper_bound(levels.begin(), levels.end(), heights[v]) - levels.begin());
  }
  const std::vector<SlabIndex>& slab = set.vertex_slab;

  const std::size_t edge_count = edges.edge_count();
  set.cut_begin.resize(edge_count + 1);
  CutIndex cuts = 0;
  for (EdgeIndex e = 0; e < edge_count; ++e) {
    set.cut_begin[e] = cuts;
    const auto [a, b] = edges.endpoints[e];
    cuts += slab[a] > slab[b] ? slab[a] - slab[b] : slab[b] - slab[a];
  }
  set.cut_begin[edge_count] = cuts;

  set.cut_position.resize(cuts);
  set.cut_level.resize(cuts);
  for (EdgeIndex e = 0; e < edge_count; ++e) {
    const auto [a, b] = edges.endpoints[e];
    const VertexIndex low = slab[a] <= slab[b] ? a : b, high = low == a ? b : a;
    const Vec3 p = mesh.positions[low], q = mesh.positions[high];
    const double hp = heights[low], hq = heights[high];
    CutIndex c = set.cut_begin[e];
    for (SlabIndex k = slab[low]; k < slab[high]; ++k, ++c) {
      const double t = (levels[k] - hp) / (hq - hp);
      set.cut_position[c] = p + (q - p) * t;
      set.cut_level[c] = k;
    }
  }

  // Within a triangle, walking its boundary in its own orientation, the level-k
  // segment runs from the cut where the walk goes down through level k to the
  // cut where it comes back up: that keeps the part above on the segment's left.
  set.cut_next.assign(cuts, kNoIndex);
  set.cut_triangle.assign(cuts, kNoIndex);
  const auto cut_on = [&](EdgeIndex e, SlabIndex k) {
    const auto [a, b] = edges.endpoints[e];
    return set.cut_begin[e] + (k - std::min(slab[a], slab[b]));
  };
  for (FaceIndex t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    const SlabIndex s[3] = {slab[tri[0]], slab[tri[1]], slab[tri[2]]};
    const SlabIndex lowest = std::min({s[0], s[1], s[2]});
    const SlabIndex highest = std::max({s[0], s[1], s[2]});
    for (SlabIndex k = lowest; k < highest; ++k) {
      CutIndex down = kNoIndex, up = kNoIndex;
      for (int i = 0; i < 3; ++i) {
        const SlabIndex from = s[i], to = s[(i + 1) % 3];
        if (from > k && to <= k) down = cut_on(edges.triangle_edges[t][i], k);
        if (from <= k && to > k) up = cut_on(edges.triangle_edges[t][i], k);
      }
      set.cut_next[down] = up;
      set.cut_triangle[down] = t;
    }
  }

  set.cut_contour.assign(cuts, kNoIndex);
  for (CutIndex seed = 0; seed < cuts; ++seed) {
    if (set.cut_contour[seed] != kNoIndex) continue;
    const auto id = static_cast<std::uint32_t>(set.contours.size());
    ContourLoop& loop = set.contours.emplace_back();
    loop.level = set.cut_level[seed];
    for (CutIndex c = seed; set.cut_contour[c] == kNoIndex; c = set.cut_next[c]) {
      set.cut_contour[c] = id;
      loop.cuts.push_back(c);
    }
  }
  return set;
}

std::vector<Contour> contour_polygons(const ContourSet& contours,
                                      const std::vector<double>& levels) {
  std::vector<Contour> polygons(contours.contours.size());
  for (std::uint32_t c = 0; c < polygons.size(); ++c) {
    const ContourLoop& loop = contours.contours[c];
    Contour& polygon = polygons[c];
    polygon.level = loop.level;
    polygon.height = levels[loop.level];
    polygon.points.reserve(loop.cuts.size());
    for (CutIndex cut : loop.cuts) polygon.points.push_back(contours.cut_position[cut]);
  }
  return polygons;
}

}  // namespace ergc::erg
