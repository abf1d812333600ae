// Blending (DESIGN "Reconstruction"): the built surface's free vertices
// smoothed with the contours held (decoder/smoothing.h), smoothed vertices
// whose triangles came to cross put back, and the crossings left untangled
// (decoder/untangle.h); and the same on one candidate patch alone, for the
// patch search to judge it by.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_set>
#include <vector>

#include "decoder/surface_under_construction.h"
#include "ergc/decode.h"
#include "ergc/mesh.h"

namespace ergc::decoder {

//! Blending's smoothing of `mesh`: the `hub` vertices first (4 x iterations
//! umbrella passes), since they start far from where they belong, then
//! every `movable` one by Taubin's lambda|mu (`iterations` passes). Nothing
//! when iterations <= 0.
void smooth_blend(Mesh& mesh, const std::vector<std::uint8_t>& hub,
                  const std::vector<std::uint8_t>& movable, int iterations);

//! Blends `surface`: smooth_blend with `smoothing_iterations` (when
//! positive), then, for a few rounds, the moved vertices of each triangle
//! that crosses after smoothing and did not before go back where they were
//! built; then untangle_crossings with the `contour_edges` held (edge_key,
//! decoder/untangle.h), searching first the triangles that moved or are
//! `unchecked`, leaving the tangles at `contour_crossings` untried. Counts
//! unsmoothed_vertices and untangle_edits in `stats`. Returns the mesh.
Mesh blend_surface(BuiltSurface surface, const std::unordered_set<std::uint64_t>& contour_edges,
                   std::span<const Vec3> contour_crossings, int smoothing_iterations,
                   DecodeStats& stats);

//! How many triangles of a candidate patch and the surface around it cross.
struct CandidateCrossings {
  std::size_t smoothed = 0;   //!< once smoothed
  std::size_t untangled = 0;  //!< once smoothed and untangled
};

//! Blends the candidate `patch` (its own vertices from `first_new` on, the
//! only ones that move) and the committed triangles `around` alone, as
//! blend_surface would the whole surface, and counts the crossings: after
//! smooth_blend, and after untangle_crossings with `untangle_budget` edits
//! (the same count when the budget is 0) holding the `contour_edges`, all
//! or nothing: the untangling stops at the first tangle it cannot undo, so
//! the second count is 0 exactly when every crossing could go. Its
//! free vertices have no neighbours outside it, so only the surface around
//! moves differently in the end. `surface` is not changed.
CandidateCrossings blend_candidate(const SurfaceUnderConstruction& surface,
                                   std::span<const Triangle> patch, VertexIndex first_new,
                                   std::span<const Triangle> around,
                                   const std::unordered_set<std::uint64_t>& contour_edges,
                                   int smoothing_iterations, std::size_t untangle_budget);

}  // namespace ergc::decoder
