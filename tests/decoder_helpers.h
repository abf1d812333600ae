// What the decoder's unit tests share: crossings counted over a whole mesh.
#pragma once

#include <cstddef>
#include <vector>

#include "ergc/mesh.h"

namespace ergc::test {

//! One true entry per triangle of `mesh`.
std::vector<bool> everywhere(const Mesh& mesh);

//! How many triangles of `mesh` cross another or are degenerate
//! (decoder/patch_crossing.h).
std::size_t crossing_count(const Mesh& mesh);

}  // namespace ergc::test
