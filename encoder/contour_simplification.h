// Contour simplification that cannot change the topology: all contours of one
// level are simplified together inside a constrained triangulation (CGAL's
// Polyline_simplification_2), which only removes a vertex when the shortened
// polygon still crosses no other contour and itself nowhere. Containment
// between the contours of a level, simplicity and orientation are kept.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "core/sketch.h"

namespace ergc::encoder {

struct SimplificationReport {
  std::size_t points_before = 0;
  std::size_t points_after = 0;
  std::size_t levels_left_as_is = 0;  //!< levels whose contours CGAL could not take (they touch)
};

//! Removes contour vertices of `sketch` while every removed vertex stays
//! within `tolerance` (a length in the level plane) of the simplified polygon.
//! Per level, the greedy reach (reach_simplify) when it keeps fewer vertices
//! and the level's topology holds, else CGAL's least-cost removal.
//! Every contour keeps at least 3 points, its orientation and its simplicity;
//! no two contours of a level come to cross. Vertices are only removed, never
//! moved, so points already on the quantization grid stay on it.
//! A tolerance <= 0 leaves the sketch unchanged.
SimplificationReport simplify_contours(Sketch& sketch, double tolerance);

//! True when `after` (new point lists for the contours `before` of one level,
//! in the same order) keeps what the topology depends on: every polygon has at
//! least 3 points, is simple and keeps its orientation, no two polygons meet
//! (not even touching), and which contour lies inside which is unchanged.
bool level_stays_consistent(const std::vector<const SketchContour*>& before,
                            const std::vector<std::vector<std::array<double, 2>>>& after);

//! level_stays_consistent for two contours of a level, each already known to
//! keep its own simplicity and orientation in `a` and `b`: they share no
//! point, no side of one meets a side of the other, and neither comes to
//! lie inside or outside the other. Segment tests on the pairs of sides
//! whose boxes meet instead of a constrained triangulation of both.
bool pair_stays_apart(const SketchContour& a_before, const SketchContour& b_before,
                      const std::vector<std::array<double, 2>>& a,
                      const std::vector<std::array<double, 2>>& b);

}  // namespace ergc::encoder
