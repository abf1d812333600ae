// Nesting of the contours of one level, in their plane (paper section 3:
// degenerate versus handle-like critical areas).
#pragma once

#include <vector>

#include "core/mesh.h"

namespace ergc::erg {

//! Orthonormal in-plane axes (u, v) for a unit direction d, with u x v = d.
struct PlaneFrame {
  Vec3 u, v;
};
PlaneFrame plane_frame(const Vec3& direction);

//! True when loop `outer` contains loop `inner`. Both are simple, disjoint,
//! closed polygons in planes orthogonal to the frame's normal; they are
//! projected to the frame and one vertex of `inner` is located against
//! `outer` with exact predicates (CGAL).
bool loop_contains(const std::vector<Vec3>& outer, const std::vector<Vec3>& inner,
                   const PlaneFrame& frame);

}  // namespace ergc::erg
