// Smooth-shading normals for a decoded surface, so a page can draw it
// without computing them in JavaScript.
#pragma once

#include <vector>

#include "ergc/mesh.h"

namespace ergc::web {

//! Area-weighted vertex normals: per vertex, the sum of its triangles'
//! (counter-clockwise) cross products, which weighs each by its area,
//! normalized. A vertex whose triangles have no area gets (0, 0, 0).
//! Returns x, y, z per vertex, in the order of mesh.positions.
std::vector<float> area_weighted_vertex_normals(const Mesh& mesh);

}  // namespace ergc::web
