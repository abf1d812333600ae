#include "erg/representatives.h"

#include <algorithm>
#include <cmath>

namespace ergc::erg {
namespace {

// Simulation of simplicity: no two vertices are at the same height.
bool is_below(const std::vector<double>& heights, VertexIndex a, VertexIndex b) {
  return heights[a] < heights[b] || (heights[a] == heights[b] && a < b);
}

struct ExtremeVertices {
  std::vector<VertexIndex> lowest, highest;  //!< per node; kNoIndex for a node without vertex
};

ExtremeVertices extreme_vertices(const VertexHeights& h, const RegionSet& regions,
                                 const std::vector<std::uint32_t>& region_node,
                                 std::size_t node_count) {
  ExtremeVertices extremes{std::vector<VertexIndex>(node_count, kNoIndex),
                           std::vector<VertexIndex>(node_count, kNoIndex)};
  for (VertexIndex v = 0; v < h.heights.size(); ++v) {
    if (!h.referenced[v]) continue;
    const std::uint32_t n = region_node[regions.vertex_region[v]];
    if (n == kNoIndex) continue;
    VertexIndex& lowest = extremes.lowest[n];
    VertexIndex& highest = extremes.highest[n];
    if (lowest == kNoIndex || is_below(h.heights, v, lowest)) lowest = v;
    if (highest == kNoIndex || is_below(h.heights, highest, v)) highest = v;
  }
  return extremes;
}

// Per saddle or macro-node, its vertex with the most sign changes of
// h(neighbour) - h(v) around its link; ties go to the vertex nearest the
// middle of the node's heights.
std::vector<VertexIndex> saddle_vertices(const Mesh& mesh, const VertexHeights& h,
                                         const RegionSet& regions,
                                         const std::vector<std::uint32_t>& region_node,
                                         const std::vector<Node>& nodes,
                                         const ExtremeVertices& extremes) {
  const auto saddle_node = [&](VertexIndex v) {
    const std::uint32_t n = region_node[regions.vertex_region[v]];
    return n != kNoIndex && nodes[n].extremum == ExtremumKind::kNone ? n : kNoIndex;
  };
  // Each corner of a triangle sees one edge of its vertex's link.
  std::vector<std::uint8_t> sign_changes(h.heights.size(), 0);
  for (const Triangle& t : mesh.triangles) {
    for (int i = 0; i < 3; ++i) {
      const VertexIndex v = t[i], a = t[(i + 1) % 3], b = t[(i + 2) % 3];
      if (saddle_node(v) == kNoIndex) continue;
      if (is_below(h.heights, v, a) != is_below(h.heights, v, b) && sign_changes[v] < 255) {
        ++sign_changes[v];
      }
    }
  }
  std::vector<VertexIndex> saddle(nodes.size(), kNoIndex);
  for (VertexIndex v = 0; v < h.heights.size(); ++v) {
    if (!h.referenced[v]) continue;
    const std::uint32_t n = saddle_node(v);
    if (n == kNoIndex) continue;
    const double mid = 0.5 * (h.heights[extremes.lowest[n]] + h.heights[extremes.highest[n]]);
    VertexIndex& best = saddle[n];
    if (best == kNoIndex || sign_changes[v] > sign_changes[best] ||
        (sign_changes[v] == sign_changes[best] &&
         std::abs(h.heights[v] - mid) < std::abs(h.heights[best] - mid))) {
      best = v;
    }
  }
  return saddle;
}

}  // namespace

Status place_representatives(const PreparedMesh& input, const VertexHeights& heights,
                             const RegionSet& regions,
                             const std::vector<std::uint32_t>& region_node,
                             const std::vector<Contour>& contours, std::vector<Node>& nodes) {
  const ExtremeVertices extremes = extreme_vertices(heights, regions, region_node, nodes.size());
  const std::vector<VertexIndex> saddle =
      saddle_vertices(input.mesh, heights, regions, region_node, nodes, extremes);
  for (std::uint32_t n = 0; n < nodes.size(); ++n) {
    Node& node = nodes[n];
    if (extremes.lowest[n] == kNoIndex) return internal_error("a critical region holds no vertex");
    node.height_min = heights.heights[extremes.lowest[n]];
    node.height_max = heights.heights[extremes.highest[n]];
    for (std::uint32_t c : node.contours) {
      node.height_min = std::min(node.height_min, contours[c].height);
      node.height_max = std::max(node.height_max, contours[c].height);
    }
    const VertexIndex rep = node.extremum == ExtremumKind::kMinimum   ? extremes.lowest[n]
                            : node.extremum == ExtremumKind::kMaximum ? extremes.highest[n]
                                                                      : saddle[n];
    node.representative = input.mesh.positions[rep];
    node.component = input.vertex_component[rep];
  }
  return Status::ok();
}

}  // namespace ergc::erg
