// Nesting of the contours of one level, in their plane (paper section 3:
// degenerate versus handle-like critical areas).
#pragma once

#include <vector>

#include "core/plane_frame.h"
#include "ergc/mesh.h"

namespace ergc::erg {

//! True when loop `outer` contains loop `inner`. Both are simple, disjoint,
//! closed polygons in planes orthogonal to the frame's normal; they are
//! projected to the frame and one vertex of `inner` is located against
//! `outer` with exact predicates (CGAL).
bool loop_contains(const std::vector<Vec3>& outer, const std::vector<Vec3>& inner,
                   const PlaneFrame& frame);

}  // namespace ergc::erg
