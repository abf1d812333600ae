#include "graph_export/graph_export.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "core/atomic_file.h"
#include "erg/retiled_mesh.h"
#include "ergc/version.h"
#include "graph_export/graph_glb.h"

namespace ergc::graph_export {
namespace {

nlohmann::json point(const Vec3& p) { return nlohmann::json::array({p.x, p.y, p.z}); }

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return {};
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

const char* type_colour(NodeType type) {
  switch (type) {
    case NodeType::kMinimum:
      return "#3b6fd4";
    case NodeType::kMaximum:
      return "#d43b3b";
    case NodeType::kSaddle:
      return "#3bb85a";
    case NodeType::kDegenerate:
      return "#9b59b6";
    case NodeType::kHandleLike:
      return "#e69b22";
    case NodeType::kMacro:
      return "#17a2b8";
  }
  return "#888888";
}

}  // namespace

nlohmann::json graph_summary(const ReebGraph& graph) {
  const NodeCounts n = graph.node_counts();
  nlohmann::json components = nlohmann::json::array();
  for (const GraphComponent& c : graph.components) {
    components.push_back({{"nodes", c.nodes},
                          {"arcs", c.arcs},
                          {"loops", c.loops},
                          {"euler", c.euler},
                          {"genus", c.genus},
                          {"morse_ok", c.morse_ok()}});
  }
  return {{"slices", graph.requested_levels},
          {"levels", graph.levels.size()},
          {"nudged_levels", graph.nudged_levels},
          {"refinements", graph.refinements},
          {"direction", point(graph.direction)},
          {"nodes",
           {{"total", n.total},
            {"min", n.min},
            {"max", n.max},
            {"saddle", n.saddle},
            {"degenerate", n.degenerate},
            {"handle_like", n.handle_like},
            {"macro", n.macro}}},
          {"arcs", graph.arcs.size()},
          {"contours", graph.contours.size()},
          {"loops", graph.loops()},
          {"euler", graph.euler()},
          {"genus", graph.genus()},
          {"morse_ok", graph.morse_ok()},
          {"components", components}};
}

nlohmann::json graph_document(const ReebGraph& graph) {
  nlohmann::json nodes = nlohmann::json::array();
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    const Node& node = graph.nodes[i];
    const char* extremum = node.extremum == ExtremumKind::kMinimum   ? "min"
                           : node.extremum == ExtremumKind::kMaximum ? "max"
                                                                     : nullptr;
    nodes.push_back({{"id", i},
                     {"type", node_type_name(node.type)},
                     {"extremum", extremum ? nlohmann::json(extremum) : nlohmann::json()},
                     {"height_min", node.height_min},
                     {"height_max", node.height_max},
                     {"contours", node.contours},
                     {"representative", point(node.representative)},
                     {"component", node.component}});
  }
  nlohmann::json arcs = nlohmann::json::array();
  for (std::size_t i = 0; i < graph.arcs.size(); ++i) {
    const Arc& arc = graph.arcs[i];
    arcs.push_back({{"id", i},
                    {"lower", arc.lower_node},
                    {"upper", arc.upper_node},
                    {"contours", arc.contours}});
  }
  nlohmann::json contours = nlohmann::json::array();
  for (std::size_t i = 0; i < graph.contours.size(); ++i) {
    const Contour& contour = graph.contours[i];
    nlohmann::json points = nlohmann::json::array();
    for (const Vec3& p : contour.points) points.push_back(point(p));
    contours.push_back({{"id", i},
                        {"level", contour.level},
                        {"height", contour.height},
                        {"arc", contour.arc},
                        {"points", std::move(points)}});
  }
  return {{"format", "ergc-graph"},         {"version", 1},
          {"stats", graph_summary(graph)},  {"levels", graph.levels},
          {"nodes", std::move(nodes)},      {"arcs", std::move(arcs)},
          {"contours", std::move(contours)}};
}

std::string graph_dot(const ReebGraph& graph) {
  std::ostringstream out;
  out << "// Extended Reeb graph written by ergc " << ERGC_VERSION_STRING
      << "; render with: dot -Tsvg\n";
  out << "graph erg {\n  rankdir=BT;\n  node [style=filled, fontcolor=white, shape=circle];\n";
  std::map<double, std::vector<std::size_t>> by_height;
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    const Node& node = graph.nodes[i];
    out << "  n" << i << " [label=\"" << node_type_name(node.type) << "\\n"
        << i << "\", fillcolor=\"" << type_colour(node.type) << "\", tooltip=\"h "
        << node.height_min << " .. " << node.height_max << ", degree " << node.contours.size()
        << "\"];\n";
    by_height[0.5 * (node.height_min + node.height_max)].push_back(i);
  }
  // One rank per distinct height, chained by invisible edges so dot keeps the
  // order of heights even between nodes no arc connects.
  std::size_t rank = 0;
  for (const auto& [height, ids] : by_height) {
    out << "  { rank=same; r" << rank << " [style=invis, shape=point, label=\"\"];";
    for (std::size_t id : ids) out << " n" << id << ';';
    out << " }\n";
    if (rank > 0) out << "  r" << rank - 1 << " -- r" << rank << " [style=invis];\n";
    ++rank;
  }
  for (std::size_t i = 0; i < graph.arcs.size(); ++i) {
    const Arc& arc = graph.arcs[i];
    out << "  n" << arc.lower_node << " -- n" << arc.upper_node << " [label=\""
        << arc.contours.size() << "\"];\n";
  }
  out << "}\n";
  return out.str();
}

Status write_graph(const std::string& path, const ReebGraph& graph, const erg::PreparedMesh& mesh,
                   const erg::ErgTrace& trace) {
  const std::string ext = lower_extension(path);
  if (ext == ".json") return write_file_atomically(path, graph_document(graph).dump() + "\n");
  if (ext == ".dot" || ext == ".gv") return write_file_atomically(path, graph_dot(graph));
  if (ext == ".glb") {
    const erg::RetiledMesh retiled = erg::retile(mesh.mesh, mesh.edges, trace);
    auto bytes = graph_glb(graph, retiled, trace);
    if (!bytes) return bytes.status();
    return write_file_atomically(path, *bytes);
  }
  return usage_error(path + ": unknown graph output extension (use .json, .dot or .glb)");
}

}  // namespace ergc::graph_export
