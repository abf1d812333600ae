#include "encoder/sketch_encoder.h"

#include "encoder/quantization.h"

namespace ergc::encoder {

Sketch encode_graph(const erg::ReebGraph& graph, const TopologyReport& topology,
                    const EncodeOptions& options, EncodeReport* report) {
  Sketch sketch = build_sketch(graph, topology, options.sections);
  EncodeReport local;
  local.snapped_duplicates = snap_to_grid(sketch, options.bits);
  const double diagonal = topology.bounding_box.diagonal();
  if (options.simplify >= 0) {
    local.tolerance = options.simplify * diagonal;
  } else if (graph.levels.size() >= 2) {
    // The spacing the user asked for: refinement levels squeezed in between
    // would otherwise shrink it.
    const std::size_t asked = graph.requested_levels >= 2
                                  ? static_cast<std::size_t>(graph.requested_levels)
                                  : graph.levels.size();
    const double spacing =
        (graph.levels.back() - graph.levels.front()) / static_cast<double>(asked - 1);
    local.tolerance = kDefaultSimplifyFraction * spacing;
  } else {
    local.tolerance = kDefaultSimplifyFraction * diagonal / 32;
  }
  local.simplification = simplify_contours(sketch, local.tolerance);
  if (report != nullptr) *report = local;
  return sketch;
}

}  // namespace ergc::encoder
