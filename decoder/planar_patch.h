// The planar part of a node patch: a constrained Delaunay triangulation (CGAL)
// of the region of a level plane bounded by a node's contours, with interior
// points to lift (DESIGN "Reconstruction": caps, annuli, branching).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace ergc::decoder {

using Point2 = std::array<double, 2>;

//! The length of (dx, dy) as the square root of the sum of squares, which
//! IEEE arithmetic rounds the same everywhere: std::hypot's last bit differs
//! between C libraries (glibc here, musl in the WebAssembly build), and the
//! web decoder must make the native decoder's decisions. Plane coordinates
//! are far from the squares' overflow and underflow.
inline double plane_length(double dx, double dy) { return std::sqrt(dx * dx + dy * dy); }

struct PlanarDomain {
  //! Interior points added on a grid, away from the loops, and at the middles
  //! of split chords.
  std::vector<Point2> steiner;
  //! For each interior point, its distance to each loop: row k holds loops.size() values.
  std::vector<double> loop_distance;
  //! Counter-clockwise in the plane. Index i < total loop points names the
  //! i-th point of the loops concatenated in order; larger ones name
  //! steiner[i - total].
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

//! Whether the surface already has an edge between two loop points (indices
//! into the loops concatenated in order), which a patch must then not repeat.
using ChordTaken = std::function<bool(std::uint32_t, std::uint32_t)>;

//! Triangulates the region bounded by `loops` (each a closed polygon, at least
//! 3 points, any orientation): the faces of odd nesting depth, i.e. inside an
//! odd number of loops. Interior points are added on a square grid of
//! `spacing` (coarsened so there are at most `max_steiner`), at least half a
//! spacing from every loop. Returns nullopt when the loops touch or cross
//! (a shared point, a point on another loop's edge, intersecting edges) or
//! CGAL fails; the caller then falls back to a combinatorial patch. Whether
//! the region has the wanted topology (one piece, genus 0, every loop a
//! boundary) is for the caller to check. Every edge between two loop points
//! that `taken` names (other than a loop's own) is split at its middle by
//! one more interior point, so that two patches on the same loops, a thin
//! plate's top and bottom, share no edge but the loops'.
std::optional<PlanarDomain> triangulate_domain(const std::vector<std::vector<Point2>>& loops,
                                               double spacing, std::size_t max_steiner,
                                               const ChordTaken& taken = {});

}  // namespace ergc::decoder
