// The height function (DESIGN "Height"): h(v) = dot(p(v), d) per vertex, in
// double precision, and its range over the surface.
#pragma once

#include <cmath>
#include <vector>

#include "ergc/mesh.h"

namespace ergc::erg {

struct VertexHeights {
  std::vector<double> heights;   //!< h(v) for every vertex, used or not
  std::vector<char> referenced;  //!< 1 for the vertices of some triangle
  //! The range of h over the referenced vertices; empty (min > max) when no
  //! triangle is left.
  double min = HUGE_VAL, max = -HUGE_VAL;
};

//! The heights of `mesh`'s vertices along the unit vector `direction`.
VertexHeights measure_heights(const Mesh& mesh, const Vec3& direction);

}  // namespace ergc::erg
