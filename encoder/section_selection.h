// Which contours of an arc's chain become intermediate sections (paper
// section 6: "augmented with more sections along the arcs").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "erg/reeb_graph.h"

namespace ergc::encoder {

//! Positions (indices into `chain`, ascending, excluding both ends) of `count`
//! contours spread evenly along the chain.
std::vector<std::size_t> even_sections(std::size_t chain_length, int count);

//! Positions of the contours where the shape changes most: starting from the
//! two ends, repeatedly keeps the contour that deviates most from the
//! interpolation of its nearest kept neighbours (by height), until no contour
//! deviates by more than `tolerance` (a length). The deviation of a contour
//! combines the distance of its centroid from the interpolated centroid and
//! the difference of its mean radius (sqrt(area / pi)) from the interpolated
//! one. Returns ascending positions excluding both ends.
std::vector<std::size_t> shape_sections(const ReebGraph& graph,
                                        const std::vector<std::uint32_t>& chain, double tolerance);

}  // namespace ergc::encoder
