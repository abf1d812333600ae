// Sketch -> closed surface (paper section 6, Fig. 12; DESIGN "Reconstruction"):
// a tube per arc segment, a genus-0 patch per node, blending, and the check
// that the result has the original's topology.
#pragma once

#include <cstddef>
#include <string>

#include "core/mesh.h"
#include "core/sketch.h"
#include "core/status.h"
#include "core/topology.h"

namespace ergc::decoder {

struct DecodeOptions {
  //! Contours are resampled by arc length to this spacing when they hold more
  //! points than it needs, and their edges longer than four spacings are
  //! split; 0 means the original bounding box diagonal / 500.
  double ring_spacing = 0;
  //! Upper bound on the points of one decoded contour.
  int max_ring_points = 512;
  //! Taubin lambda|mu passes over the free (non-contour) vertices; 0 disables blending.
  int smoothing_iterations = 10;
};

//! How the node patches were built, for reports and tests.
struct DecodeStats {
  std::size_t tubes = 0;           //!< bands between consecutive sections of an arc
  std::size_t retiled_bands = 0;   //!< of those, tiled otherwise because the default crossed
  std::size_t closed_fingers = 0;  //!< bands (of arcs, or of patches tried) tiled after a ring's
                                   //!< thin fingers were closed
  std::size_t planar_patches = 0;  //!< constrained Delaunay patches (caps, annuli, branchings)
  std::size_t split_patches = 0;  //!< saddles whose single loop is cut by a bridge for two partners
  std::size_t merged_patches =
      0;                     //!< macro-nodes: the loops of one side joined by corridors, then split
  std::size_t fan_caps = 0;  //!< fallback caps: a fan to the representative point
  std::size_t hub_patches = 0;          //!< fallback: every loop joined by a short tube to a hub
  std::size_t unsmoothed_vertices = 0;  //!< put back after smoothing made their triangles cross
  std::size_t untangle_edits = 0;       //!< flips, splits and moves that took out crossings left
  std::size_t blended_choices = 0;   //!< patches chosen because they crossed nothing once blended
  std::size_t crossing_levels = 0;   //!< levels whose contours cross: no clean surface exists
  std::size_t unsearched_nodes = 0;  //!< nodes all of whose patches crossed, with contours
                                     //!< crossing near them: no clean patch was searched for
};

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
Expected<Mesh> reconstruct_surface(const Sketch& sketch, const DecodeOptions& options = {},
                                   DecodeStats* stats = nullptr);

//! The decoder's proof: its output measured and compared with the original.
struct TopologyCheck {
  TopologyReport report;
  bool ok = false;  //!< closed, manifold, consistently oriented, same genus per component
  std::string
      message;  //!< when not ok: both values, e.g. "genus 3 in 1 component, original 4 in 1"
};

//! Measures `mesh` and compares it with `original`: components and genus per
//! component as multisets (component order differs between meshes).
TopologyCheck check_topology(const Mesh& mesh, const OriginalStats& original);

//! reconstruct_surface, then check_topology: kTopology naming both values when
//! the check fails. `check` (optional) receives the measurement either way.
Expected<Mesh> decode_surface(const Sketch& sketch, const DecodeOptions& options = {},
                              DecodeStats* stats = nullptr, TopologyCheck* check = nullptr);

}  // namespace ergc::decoder
