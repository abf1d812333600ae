// Blending (DESIGN "Reconstruction"): relaxing the decoded surface's free
// vertices while the contour vertices stay where the sketch put them.
#pragma once

#include <cstdint>
#include <vector>

#include "ergc/mesh.h"

namespace ergc::decoder {

//! Umbrella-operator smoothing of the vertices whose `movable` entry is
//! non-zero; all others (the contours) are held. Each of the `iterations`
//! passes moves every movable vertex by lambda * (mean of its neighbours - p);
//! when `mu` is non-zero a second pass with factor `mu` (negative) follows,
//! which is Taubin's lambda|mu smoothing and keeps volume where plain
//! Laplacian smoothing would shrink it. Connectivity is never changed, so the
//! topology is kept. `movable` has one entry per vertex.
void smooth_free_vertices(Mesh& mesh, const std::vector<std::uint8_t>& movable, int iterations,
                          double lambda, double mu = 0.0);

}  // namespace ergc::decoder
