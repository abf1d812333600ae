// Smooth shading: one normal per vertex from the triangles around it, for
// the GLB writers (formats/) and the WebAssembly decoder (web/).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "ergc/mesh.h"

namespace ergc {

//! The unit normal of each vertex of `mesh`: the sum of its triangles'
//! normals weighted by their areas (the unnormalized cross products), so
//! slivers count for little. A vertex in no triangle of non-zero area gets
//! (0, 0, 1), a valid unit vector for glTF.
std::vector<Vec3> area_weighted_vertex_normals(const Mesh& mesh);

//! `n` (unit) as glTF's normalized signed bytes: round(127 * c) per
//! component, the fourth byte 0 (vertex attributes are 4-byte aligned).
std::array<std::int8_t, 4> normal_as_bytes(const Vec3& n);

}  // namespace ergc
