#include "encoder/sketch_encoder.h"

#include "encoder/quantization.h"

namespace ergc::encoder {

double requested_level_spacing(const ReebGraph& graph) {
  if (graph.levels.size() < 2) return 0;
  const std::size_t asked = graph.requested_levels >= 2
                                ? static_cast<std::size_t>(graph.requested_levels)
                                : graph.levels.size();
  return (graph.levels.back() - graph.levels.front()) / static_cast<double>(asked - 1);
}

Sketch encode_graph(const ReebGraph& graph, const TopologyReport& topology,
                    const EncodeSettings& options, SketchReport* report) {
  return encode_graph(graph, topology, chosen_sections(graph, topology, options.sections), options,
                      report);
}

Sketch encode_graph(const ReebGraph& graph, const TopologyReport& topology,
                    const ArcSections& sections, const EncodeSettings& options,
                    SketchReport* report) {
  Sketch sketch = build_sketch_with(graph, topology, sections);
  SketchReport local;
  const double diagonal = topology.bounding_box.diagonal();
  if (options.simplify >= 0) {
    local.tolerance = options.simplify * diagonal;
  } else if (graph.levels.size() >= 2) {
    local.tolerance = kDefaultSimplifyFraction * requested_level_spacing(graph);
  } else {
    local.tolerance = kDefaultSimplifyFraction * diagonal / 32;
  }
  round_box_to_float(sketch);
  local.snapped_duplicates = snap_to_grid(sketch, options.bits);
  local.simplification = simplify_contours(sketch, local.tolerance);
  // The simplified vertices, moved onto the coarse grid level by level.
  local.grid_shift =
      options.grid_fraction > 0 && local.tolerance > 0
          ? coarse_shift_for(sketch, options.bits, options.grid_fraction * local.tolerance)
          : 0;
  if (local.grid_shift > 0) {
    local.fine_levels = snap_to_coarse_grid(sketch, options.bits, local.grid_shift);
    local.fine_representatives = snap_representatives(sketch, options.bits, local.grid_shift);
  }
  if (report != nullptr) *report = local;
  return sketch;
}

}  // namespace ergc::encoder
