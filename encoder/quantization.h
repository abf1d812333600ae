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
//! 3 points; records `bits` as Sketch::bits. Returns the number of points
//! removed.
std::size_t snap_to_grid(Sketch& sketch, int bits);

//! Like snap_to_grid, but level by level onto the coarser grid of step
//! 2^shift grid steps (same origin; a sub-grid of the codec's, which stores
//! such contours in fewer bits): a level whose snapped contours would lose
//! simplicity, orientation, separation or containment
//! (level_stays_consistent) goes onto the coarsest finer sub-grid that
//! keeps them, or the fine grid when none does. Returns the number of
//! levels left on the fine grid.
std::size_t snap_to_coarse_grid(Sketch& sketch, int bits, int shift);

//! Rounds the sketch's bounding box outward to float32 values, which is how
//! the container (version 2) stores it most briefly, and further to floats
//! with a zero low mantissa byte (stored in three bytes), each only when that
//! grows the box by at most 1e-4 of its diagonal. Otherwise (a shape far from
//! the origin for its size, where a float's spacing is a large part of the
//! shape) the box stays as it is, stored as f64, so that the shape keeps the
//! place and the precision the mesh gives it. The grid is a function of the
//! box, so this is the stored box before anything is snapped onto the grid.
void round_box_to_float(Sketch& sketch);

//! Moves each node's representative onto the sub-grid of 2^shift grid steps
//! along the x, y and z axes (the codec's representative grid), like the
//! contour points, unless that would move it onto or across the level of one
//! of its contours (a cap must stay on its side); such representatives go
//! onto the fine grid. Returns how many stayed on the fine grid.
std::size_t snap_representatives(Sketch& sketch, int bits, int shift);

//! The coarsest shift s (0 <= s < bits) whose grid step, 2^s times the
//! diagonal / (2^bits - 1), stays <= max_step.
int coarse_shift_for(const Sketch& sketch, int bits, double max_step);

}  // namespace ergc::encoder
