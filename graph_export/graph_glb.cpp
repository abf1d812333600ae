#include "graph_export/graph_glb.h"

#include <unordered_map>

#include "formats/gltf_io.h"

namespace ergc::graph_export {
namespace {

formats::Rgba type_rgba(NodeType type) {
  switch (type) {
    case NodeType::kMinimum:
      return {0.15f, 0.35f, 0.85f, 1};
    case NodeType::kMaximum:
      return {0.85f, 0.15f, 0.15f, 1};
    case NodeType::kSaddle:
      return {0.15f, 0.7f, 0.3f, 1};
    case NodeType::kDegenerate:
      return {0.6f, 0.3f, 0.75f, 1};
    case NodeType::kHandleLike:
      return {0.95f, 0.6f, 0.1f, 1};
    case NodeType::kMacro:
      return {0.1f, 0.65f, 0.75f, 1};
  }
  return {1, 1, 1, 1};
}

constexpr formats::Rgba kRegular{0.7f, 0.7f, 0.7f, 1};

Vec3 centroid(const std::vector<Vec3>& points) {
  Vec3 sum;
  for (const Vec3& p : points) sum = sum + p;
  return sum * (1.0 / static_cast<double>(points.size()));
}

}  // namespace

Expected<std::string> graph_glb(const ReebGraph& graph, const erg::RetiledMesh& retiled,
                                const erg::ErgTrace& trace) {
  formats::GlbScene scene;
  scene.mesh_name = "retiled surface (T*) by region";
  // Colours are per vertex in glTF: a contour vertex gets one copy per region
  // it bounds, so every region is flat-coloured.
  std::unordered_map<std::uint64_t, VertexIndex> copy_of;
  for (std::size_t t = 0; t < retiled.mesh.triangles.size(); ++t) {
    const erg::RegionIndex region = retiled.triangle_region[t];
    const std::uint32_t node = trace.region_node[region];
    const formats::Rgba colour = node == kNoIndex ? kRegular : type_rgba(graph.nodes[node].type);
    Triangle out;
    for (int i = 0; i < 3; ++i) {
      const VertexIndex v = retiled.mesh.triangles[t][i];
      const std::uint64_t key = (static_cast<std::uint64_t>(v) << 32) | region;
      auto [it, inserted] =
          copy_of.try_emplace(key, static_cast<VertexIndex>(scene.mesh.positions.size()));
      if (inserted) {
        scene.mesh.positions.push_back(retiled.mesh.positions[v]);
        scene.vertex_colors.push_back(colour);
      }
      out[i] = it->second;
    }
    scene.mesh.triangles.push_back(out);
  }

  formats::LineSet& contours = scene.lines.emplace_back();
  contours.name = "contours";
  contours.color = {0.1f, 0.1f, 0.1f, 1};
  for (const Contour& contour : graph.contours) {
    const auto first = static_cast<VertexIndex>(contours.positions.size());
    const auto n = static_cast<VertexIndex>(contour.points.size());
    contours.positions.insert(contours.positions.end(), contour.points.begin(),
                              contour.points.end());
    for (VertexIndex i = 0; i < n; ++i)
      contours.segments.push_back({first + i, first + (i + 1) % n});
  }

  // Arcs run from node to node through the centroids of their contours.
  formats::LineSet& arcs = scene.lines.emplace_back();
  arcs.name = "graph arcs";
  arcs.color = {1, 0.85f, 0.2f, 1};
  for (const Arc& arc : graph.arcs) {
    VertexIndex previous = static_cast<VertexIndex>(arcs.positions.size());
    arcs.positions.push_back(graph.nodes[arc.lower_node].representative);
    for (std::uint32_t c : arc.contours) {
      arcs.positions.push_back(centroid(graph.contours[c].points));
      arcs.segments.push_back({previous, previous + 1});
      ++previous;
    }
    arcs.positions.push_back(graph.nodes[arc.upper_node].representative);
    arcs.segments.push_back({previous, previous + 1});
  }

  for (NodeType type : {NodeType::kMinimum, NodeType::kMaximum, NodeType::kSaddle,
                        NodeType::kDegenerate, NodeType::kHandleLike, NodeType::kMacro}) {
    formats::PointSet points;
    points.name = std::string("nodes: ") + node_type_name(type);
    points.color = type_rgba(type);
    for (const Node& node : graph.nodes) {
      if (node.type == type) points.positions.push_back(node.representative);
    }
    if (!points.positions.empty()) scene.points.push_back(std::move(points));
  }
  return formats::write_glb(scene);
}

}  // namespace ergc::graph_export
