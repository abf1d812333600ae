// Level refinement (DESIGN "Refinement"; paper sections 3 and 5, Fig. 5 and 7):
// slices are too far apart where a region hides a handle between two levels
// (genus > 0) or holds a whole component inside one slab (no boundary). Such a
// region gets a level through its middle, and the mesh is sliced again, until
// no region is left that needs one.
#pragma once

#include <vector>

#include "erg/contours.h"
#include "erg/heights.h"
#include "erg/prepared_mesh.h"
#include "erg/regions.h"
#include "ergc/status.h"

namespace ergc::erg {

//! T* at the final levels.
struct RefinedSlicing {
  std::vector<double> levels;  //!< ascending: the initial levels and those added
  ContourSet contours;         //!< the level sets of `levels`
  RegionSet regions;           //!< every one of genus 0 with at least one boundary loop
  int added_levels = 0;        //!< levels.size() minus the initial count
};

//! True for a region that another level must cut: genus > 0 or no boundary.
bool needs_refinement(const Region& region);

//! Slices `input` at `levels` (usable: see place_levels) and grows its
//! regions; while some region needs refinement, adds a level at the middle
//! of its vertex heights (split_level) and slices again. Terminates: every
//! round halves the vertices of each region it splits.
//! Fails with kTopology when such a region has all its vertices at one height
//! (a closed component lying flat in a level plane: no level can cut it) and
//! with kInternal when refinement does not converge.
Expected<RefinedSlicing> slice_and_refine(const PreparedMesh& input, const VertexHeights& heights,
                                          std::vector<double> levels);

}  // namespace ergc::erg
