// The contour section of the .erg container (docs/FORMAT.md, "Contours"):
// each contour's level, point count and grid shift, then its points on the
// quantization grid, predicted (container/point_prediction.h) and range
// coded, or all contours' points as one Draco point cloud.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "container/framing.h"
#include "container/header_section.h"
#include "container/point_prediction.h"
#include "core/quantization_grid.h"
#include "core/sketch.h"
#include "ergc/status.h"

namespace ergc::container {

//! A contour section's payload; ContainerInfo reports its point stream apart.
struct ContourPayload {
  std::string bytes;
  std::size_t point_stream_bytes = 0;
};

//! The version 2 contour section of `contours` (grid values on `grid` of
//! `bits` bits), the points range coded or, with `draco_points`, a Draco
//! point cloud. kInternal when Draco fails.
Expected<ContourPayload> write_contours(
    const std::vector<point_prediction::QuantizedContour>& contours, const QuantizationGrid& grid,
    int bits, bool draco_points);

//! What a contour section holds.
struct DecodedContours {
  std::vector<SketchContour> contours;
  //! Every contour's full-grid values (x0 y0 x1 y1 ...), from which the graph
  //! section predicts representatives and implies arcs.
  std::vector<std::vector<std::int32_t>> grid_values;
  std::size_t points = 0;
  std::size_t point_stream_bytes = 0;
};

//! Reads a version 1 contour section against the header already read into
//! `sketch` (bits, box, direction, levels). Counts are bounded by the bytes
//! they are coded in before anything is reserved; every level, count, grid
//! shift and grid value is range-checked; else kBadInput through `fail`.
Expected<DecodedContours> read_contours_v1(const Section& section, const Sketch& sketch,
                                           const Header& header, const FailAt& fail);
//! The same for version 2: the meta values share the point stream unless
//! Draco holds the points, streams may omit trailing zero bytes, contours
//! may be predicted from an earlier one and residuals are in edge frames.
Expected<DecodedContours> read_contours_v2(const Section& section, const Sketch& sketch,
                                           const Header& header, const FailAt& fail);

}  // namespace ergc::container
