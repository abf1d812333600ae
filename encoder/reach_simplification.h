// Greedy reach simplification of one closed polygon (the Imai-Iri idea
// with a greedy walk): from each kept vertex, the shortcut grows vertex by
// vertex while it passes within the tolerance of every vertex it skips. On smooth contours this
// keeps evenly spaced vertices, about a quarter fewer than removing vertices one at a time by least
// cost (contour_simplification's CGAL pass), at the same tolerance. It knows nothing of other
// contours: the caller checks the level's topology.
#pragma once

#include <array>
#include <vector>

namespace ergc::encoder {

//! Vertices of the closed polygon `polygon` (in order, not repeating the
//! first) such that every dropped vertex lies within `tolerance` of the
//! shortcut that replaced it; the output starts at the earliest kept one. Vertices are kept, never
//! moved; the order and orientation are those of the input. A shortcut skips at most kMaxReach - 1
//! vertices (so the work is linear). Of a few evenly spread start vertices, the one giving the
//! fewest vertices wins (ties: the earliest). Returns the input when it has fewer than 4 vertices.
std::vector<std::array<double, 2>> reach_simplify(const std::vector<std::array<double, 2>>& polygon,
                                                  double tolerance);

inline constexpr std::size_t kMaxReach = 64;

}  // namespace ergc::encoder
