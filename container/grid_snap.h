// The .erg container's grids applied to a sketch (docs/FORMAT.md, "Grids"):
// the writer stores every coordinate as a grid value, so it first moves the
// sketch onto the grids and writes what a reader will see.
#pragma once

#include <cstdint>
#include <vector>

#include "container/point_prediction.h"
#include "core/quantization_grid.h"
#include "core/sketch.h"

namespace ergc::container {

//! Levels are counted in 2^kLevelBits steps of the box's extent along the
//! direction.
inline constexpr int kLevelBits = 24;
inline constexpr std::int64_t kTopLevel = std::int64_t{1} << kLevelBits;

//! The height of one step of the level grid.
double level_step(const QuantizationGrid& grid);

//! The levels as grid values when they stay distinct on the grid (the
//! header then stores them gap coded), else empty (stored as f64).
std::vector<std::int64_t> quantized_levels(const std::vector<double>& levels,
                                           const QuantizationGrid& grid);

//! The sketch with every coordinate moved onto the grid (what a reader
//! sees): levels onto the level grid when `levels_on_grid` holds them,
//! contour points and representatives onto the point grid. `quantized`
//! receives the contours' grid values.
Sketch snap_to_grid(const Sketch& sketch, const QuantizationGrid& grid,
                    const std::vector<std::int64_t>& levels_on_grid,
                    std::vector<point_prediction::QuantizedContour>* quantized);

}  // namespace ergc::container
