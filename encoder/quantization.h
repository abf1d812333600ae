// Snapping a sketch onto the .erg quantization grid before simplification, so
// that the simplifier sees (and checks) exactly the points the file will hold.
// The grid is the one docs/FORMAT.md defines: step = diagonal / (2^bits - 1),
// origin at the smallest in-plane coordinate of the bounding box's corners.
#pragma once

#include <cstddef>

#include "core/sketch.h"

namespace ergc::encoder {

//! Moves every contour point onto the grid of `bits` bits and removes points
//! that then repeat their predecessor (cyclically), never leaving fewer than
//! 3 points. Returns the number of points removed.
std::size_t snap_to_grid(Sketch& sketch, int bits);

}  // namespace ergc::encoder
