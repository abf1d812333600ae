// The graph section of the .erg container (docs/FORMAT.md, "Graph"): per
// node its type, component, boundary contours and representative point, then
// the arcs, in version 2 implied by the nodes where they can be
// (container/implied_arcs.h). One range-coded stream.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "container/framing.h"
#include "container/point_prediction.h"
#include "core/quantization_grid.h"
#include "core/sketch.h"
#include "ergc/status.h"

namespace ergc::container {

//! The version 2 graph section of `sketch` (on `grid` already), whose
//! contours have the grid values `quantized`.
std::string write_graph(const Sketch& sketch, const QuantizationGrid& grid,
                        const std::vector<point_prediction::QuantizedContour>& quantized);

//! Reads a version 1 graph section into sketch->nodes and arcs, against the
//! header and contours already read into `sketch`; `grid_values` are the
//! contours' full-grid values. Counts are bounded by the stream's size, and
//! every type, component, index, grid shift and grid value is range-checked;
//! else kBadInput through `fail`.
Status read_graph_v1(const Section& section,
                     const std::vector<std::vector<std::int32_t>>& grid_values, const FailAt& fail,
                     Sketch* sketch);
//! The same for version 2: an extremum tree per node type, representatives
//! on a grid shift with a context by node side, and implied arcs.
Status read_graph_v2(const Section& section,
                     const std::vector<std::vector<std::int32_t>>& grid_values, const FailAt& fail,
                     Sketch* sketch);

}  // namespace ergc::container
