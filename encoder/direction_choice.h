// The height directions `--direction auto` tries: z and the mesh's principal
// axes, each snapped to the directions the container stores in four bytes.
#pragma once

#include <array>
#include <vector>

#include "ergc/mesh.h"

namespace ergc::encoder {

//! The principal axes of the surface of `mesh` (eigenvectors of the
//! covariance of its area, Eigen's SelfAdjointEigenSolver), largest spread
//! first, each turned so that its largest component is positive.
std::array<Vec3, 3> principal_axes(const Mesh& mesh);

//! +z, then each principal axis snapped to the octahedral grid
//! (core/octahedral.h), leaving out any within about 2 degrees of one
//! already listed (a direction and its opposite count as one).
std::vector<Vec3> candidate_directions(const Mesh& mesh);

}  // namespace ergc::encoder
