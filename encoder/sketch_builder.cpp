#include "encoder/sketch_builder.h"

#include <algorithm>
#include <map>

#include "core/plane_frame.h"
#include "encoder/section_selection.h"

namespace ergc::encoder {

ArcSections chosen_sections(const ReebGraph& graph, const TopologyReport& topology,
                            const SectionSettings& options) {
  ArcSections sections;
  sections.reserve(graph.arcs.size());
  for (const Arc& arc : graph.arcs) {
    sections.push_back(options.tolerance > 0
                           ? shape_sections(graph, arc.contours,
                                            options.tolerance * topology.bounding_box.diagonal())
                           : even_sections(arc.contours.size(), options.sections_per_arc));
  }
  return sections;
}

Sketch build_sketch(const ReebGraph& graph, const TopologyReport& topology,
                    const SectionSettings& options) {
  return build_sketch_with(graph, topology, chosen_sections(graph, topology, options));
}

Sketch build_sketch_with(const ReebGraph& graph, const TopologyReport& topology,
                         const ArcSections& sections) {
  Sketch sketch;
  sketch.direction = graph.direction;
  sketch.original.vertices = topology.vertices;
  sketch.original.faces = topology.faces;
  sketch.original.euler = topology.euler;
  sketch.original.bounding_box = topology.bounding_box;
  for (const ComponentTopology& c : topology.components) {
    sketch.original.genus_per_component.push_back(static_cast<std::int32_t>(c.genus.value_or(0)));
  }

  // Which graph contours are kept, in a stable order: first use wins.
  std::map<std::uint32_t, std::uint32_t> kept;  // graph contour -> sketch contour
  std::vector<std::uint32_t> order;
  const auto keep = [&](std::uint32_t c) {
    auto [it, inserted] = kept.try_emplace(c, static_cast<std::uint32_t>(order.size()));
    if (inserted) order.push_back(c);
    return it->second;
  };
  for (const Node& node : graph.nodes) {
    SketchNode out;
    out.type = node.type;
    out.extremum = node.extremum;
    out.representative = node.representative;
    out.component = node.component;
    for (std::uint32_t c : node.contours) out.contours.push_back(keep(c));
    sketch.nodes.push_back(std::move(out));
  }
  for (std::size_t a = 0; a < graph.arcs.size(); ++a) {
    const Arc& arc = graph.arcs[a];
    SketchArc out;
    out.lower_node = arc.lower_node;
    out.upper_node = arc.upper_node;
    const std::size_t n = arc.contours.size();
    out.contours.push_back(keep(arc.contours.front()));
    if (a < sections.size()) {
      for (std::size_t i : sections[a]) {
        if (i > 0 && i + 1 < n) out.contours.push_back(keep(arc.contours[i]));
      }
    }
    if (n > 1) out.contours.push_back(keep(arc.contours.back()));
    out.contours.erase(std::unique(out.contours.begin(), out.contours.end()), out.contours.end());
    sketch.arcs.push_back(std::move(out));
  }

  // Only the levels that kept contours lie on, renumbered ascending.
  std::map<std::uint32_t, std::uint32_t> level_index;
  for (std::uint32_t c : order) level_index[graph.contours[c].level] = 0;
  for (auto& [graph_level, index] : level_index) {
    index = static_cast<std::uint32_t>(sketch.levels.size());
    sketch.levels.push_back(graph.levels[graph_level]);
  }
  const PlaneFrame frame = PlaneFrame::from_direction(graph.direction);
  for (std::uint32_t c : order) {
    const Contour& contour = graph.contours[c];
    SketchContour out;
    out.level = level_index[contour.level];
    out.points.reserve(contour.points.size());
    for (const Vec3& p : contour.points) out.points.push_back({frame.to_u(p), frame.to_v(p)});
    // A component of zero volume (two triangles back to back, any sheet whose
    // sides lie on each other) is a closed surface whose contours run out and
    // back over two points. A polygon needs three: the middle of the segment
    // is added, a flat contour the decoder closes like any collapsed one.
    if (out.points.size() == 2) {
      const std::array<double, 2> a = out.points[0], b = out.points[1];
      out.points.insert(out.points.begin() + 1, {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])});
    }
    sketch.contours.push_back(std::move(out));
  }
  return sketch;
}

}  // namespace ergc::encoder
