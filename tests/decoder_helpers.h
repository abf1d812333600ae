// What the decoder's unit tests share: crossings counted over a whole mesh,
// and points round a circle.
#pragma once

#include <cstddef>
#include <vector>

#include "decoder/planar_patch.h"
#include "ergc/mesh.h"

namespace ergc::test {

//! One true entry per triangle of `mesh`.
std::vector<bool> everywhere(const Mesh& mesh);

//! How many triangles of `mesh` cross another or are degenerate
//! (decoder/patch_crossing.h).
std::size_t crossing_count(const Mesh& mesh);

//! `count` points evenly round the circle of `radius` about `center`,
//! counter-clockwise from angle `start` (radians).
std::vector<decoder::Point2> circle(decoder::Point2 center, double radius, int count,
                                    double start = 0);

}  // namespace ergc::test
