// Sketch -> closed surface (paper section 6, Fig. 12; DESIGN "Reconstruction"):
// a tube per arc segment, a genus-0 patch per node, blending, and the check
// that the result has the original's topology. Each step has its file:
// decoder/rings.h (the contours as rings), decoder/band_choice.h (a band's
// tiling), decoder/patch_search.h (each node's patch: lifted_patch.h,
// split_patch.h with corridors.h, fallback_patches.h, each checked by
// patch_acceptance.h, built into surface_under_construction.h),
// decoder/blending.h, and decoder/topology_check.h (TopologyCheck,
// check_topology, declared there and available through this header).
#pragma once

#include <cstddef>
#include <string>

#include "core/sketch.h"
#include "core/topology.h"
#include "decoder/topology_check.h"
#include "ergc/decode.h"
#include "ergc/mesh.h"
#include "ergc/status.h"

namespace ergc::decoder {

//! Rebuilds a closed surface from `sketch` alone. Every arc segment becomes a
//! band tiled between consecutive sections (decoder/tiling.h); every node a
//! genus-0 patch with exactly its boundary loops: the constrained Delaunay
//! triangulation of the plane region its loops bound, lifted toward the
//! representative point (caps of extrema, annuli of degenerate nodes,
//! branchings of saddles whose loops nest in projection), else for a saddle
//! with one loop against two a branching by a bridge through the saddle
//! point that cuts the one loop into two halves tiled to the two, and
//! otherwise the combinatorial fallback that always works: each loop joined through a short
//! tube to a planar hub with one hole per further loop (a fan for a single
//! loop). Each patch is checked on its own (one piece, manifold, genus 0, its
//! boundary exactly its loops in the right direction, no edge shared with
//! another patch) before it is accepted, so the glued surface is closed,
//! manifold and consistently oriented by construction, with Euler
//! characteristic sum(2 - b) over the nodes. Then the free vertices are
//! smoothed with the contours held (decoder/smoothing.h).
//!
//! Self-intersections are avoided where the sketch allows: a band whose
//! default tiling crosses itself or the surface built near it is tiled by
//! another criterion or alignment, or with a ring's thin fingers closed
//! (decoder/tiling.h; also a band in a patch that crosses itself, when
//! closing them does not cross, or beside crossing contours keeps the
//! crossings nearer them), a node takes the first
//! patch kind and ranked cut that crosses nothing around it, else one that
//! crosses nothing once smoothed and untangled on its own (unless contours
//! of one level cross near it, when none can), a smoothed vertex whose
//! triangles come to cross goes back where it was built, and what still crosses is
//! flipped, split or moved apart where that can be done with the contours
//! held (decoder/untangle.h). The test is CGAL's (decoder/patch_crossing.h),
//! so what it accepts `ergc compare` does not report.
//!
//! The surface is oriented as the contours are: outward when the original was.
//! Fails with kBadInput when the sketch's structure is inconsistent (an index
//! out of range, a contour not bounding exactly one patch above and one
//! below, a node whose loops do not match its arcs' ends, a non-finite value).
Expected<Mesh> reconstruct_surface(const Sketch& sketch, const DecodeSettings& options = {},
                                   DecodeStats* stats = nullptr);

//! reconstruct_surface, then check_topology: kTopology naming both values when
//! the check fails. `check` (optional) receives the measurement either way.
Expected<Mesh> decode_surface(const Sketch& sketch, const DecodeSettings& options = {},
                              DecodeStats* stats = nullptr, TopologyCheck* check = nullptr);

}  // namespace ergc::decoder
