// Nesting of the contours of one level, in their plane (paper section 3:
// degenerate versus handle-like critical areas).
#pragma once

#include <cstdint>
#include <vector>

#include "core/plane_frame.h"
#include "ergc/mesh.h"
#include "ergc/reeb_graph.h"

namespace ergc::erg {

//! True when loop `outer` contains loop `inner`. Both are simple, disjoint,
//! closed polygons in planes orthogonal to the frame's normal; they are
//! projected to the frame and one vertex of `inner` is located against
//! `outer` with exact predicates (CGAL).
bool loop_contains(const std::vector<Vec3>& outer, const std::vector<Vec3>& inner,
                   const PlaneFrame& frame);

//! True when one of the loops `loops` (indices into `contours`; at least
//! one) contains all the others: the loops of a degenerate critical area
//! rather than a handle-like one (paper section 3, Fig. 4). The loops lie at
//! one level and are simple and disjoint, as loop_contains requires.
bool one_loop_contains_the_others(const std::vector<Contour>& contours,
                                  const std::vector<std::uint32_t>& loops, const PlaneFrame& frame);

}  // namespace ergc::erg
