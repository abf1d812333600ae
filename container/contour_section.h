// The contour section of the .erg container (docs/FORMAT.md, "Contours"):
// each contour's level, point count and grid shift, then its points on the
// quantization grid, predicted (container/point_prediction.h) and range
// coded, or all contours' points as one Draco point cloud.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "container/entropy_coder.h"
#include "container/framing.h"
#include "container/header_section.h"
#include "container/point_prediction.h"
#include "core/quantization_grid.h"
#include "core/sketch.h"
#include "ergc/status.h"

namespace ergc::container {

//! The adaptive models of a contour stream.
struct ContourModels {
  IntegerModel level, count, shift, first[2], residual[2];
  // Version 4's refinement chunks: the arc each contour refines.
  IntegerModel arc;
  // Version 2's reference prediction.
  IntegerModel reference, start, advance;
  std::array<Probability, point_prediction::kReferenceModes> reference_mode{};
  //! Version 1 reads predictor[1] as one bit; version 2 a 2-bit tree.
  std::array<Probability, point_prediction::kPredictorsV2> predictor{};
  ContourModels() {
    predictor.fill(kProbabilityHalf);
    reference_mode.fill(kProbabilityHalf);
  }
};

//! What a contour's values are coded against: those of the contour before.
struct PreviousContour {
  std::int64_t level = 0;
  std::int64_t extra_points = 0;  //!< its point count - 3
  std::int64_t shift = 0;
  std::int64_t back = 0;  //!< v2: its reference (0: none)
  //! Its first grid point (full grid); before the first contour, the middle.
  std::array<std::int64_t, 2> first;
  explicit PreviousContour(const QuantizationGrid& grid) : first{grid.max_q / 2, grid.max_q / 2} {}
};

//! What a contour stream carries from one contour to the next: its models
//! and the previous contour's values. Version 4 carries it on from chunk 0's
//! contour section into each refinement chunk in turn (a reader of chunk k
//! has read every chunk before it), so chunks cost no relearning.
struct ContourCoderState {
  ContourModels models;
  PreviousContour previous;
  explicit ContourCoderState(const QuantizationGrid& grid) : previous(grid) {}
};

//! A contour section's payload; ContainerInfo reports its point stream apart.
struct ContourPayload {
  std::string bytes;
  std::size_t point_stream_bytes = 0;
};

//! The version 2 contour section of `contours` (grid values on `grid` of
//! `bits` bits), the points range coded or, with `draco_points`, a Draco
//! point cloud. kInternal when Draco fails.
//! `state`, when given, is the coder state to start from and is left as the
//! last contour leaves it (v4: chunk 1 goes on from there); else fresh.
Expected<ContourPayload> write_contours(
    const std::vector<point_prediction::QuantizedContour>& contours, const QuantizationGrid& grid,
    int bits, bool draco_points, ContourCoderState* state = nullptr);

//! Version 4: a refinement chunk of contours first..end-1 of `contours` (in
//! file order; each may be predicted from any contour before it, of this
//! chunk or an earlier one), `arcs[k - first]` the arc contour k refines,
//! coded from `state` as the chunk before left it.
//! Each contour's meta values start with its arc, as an advance from the
//! previous one's (the chunk's contours are sorted by arc).
Expected<ContourPayload> write_refinement(
    const std::vector<point_prediction::QuantizedContour>& contours, std::size_t first,
    std::size_t end, const std::vector<std::uint32_t>& arcs, int bits, bool draco_points,
    ContourCoderState& state);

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
//! The same from `state` (fresh for a file's contour section), which it
//! leaves as the last contour leaves it, for the chunks of version 4.
Expected<DecodedContours> read_contours_v2(const Section& section, const Sketch& sketch,
                                           const Header& header, const FailAt& fail,
                                           ContourCoderState& state);
//! Reads a version 4 refinement chunk onto the end of `contours` (those of
//! the chunks before, which it may reference) and each contour's arc onto
//! `arcs`, checked to be below sketch.arcs.size() (the arcs of chunk 0);
//! `contours->points` grows by the chunk's points, point_stream_bytes stays.
//! An empty chunk is refused.
Status read_refinement_v4(const Section& section, const Sketch& sketch, const Header& header,
                          const FailAt& fail, ContourCoderState& state, DecodedContours* contours,
                          std::vector<std::uint32_t>* arcs);

}  // namespace ergc::container
