// Whether a candidate node patch passes through the surface already built
// around it (DESIGN "Reconstruction"): a patch whose interior is lifted
// between two levels, or split across thin contours, can cut the bands that
// leave its own loops even though its connectivity is sound.
#pragma once

#include <span>
#include <vector>

#include "core/mesh.h"

namespace ergc::decoder {

//! True when some triangle of `patch` intersects another triangle of `patch`
//! or one of `around` (both vertex index triples into `positions`). Pairs that share a vertex are
//! skipped: they touch there by construction, and a crossing beside a shared
//! vertex shows up on a neighbouring pair. Degenerate triangles are ignored.
//! A sweep over bounding boxes; quadratic only when they all overlap.
bool patch_crosses(const std::vector<Vec3>& positions, std::span<const Triangle> patch,
                   std::span<const Triangle> around);

}  // namespace ergc::decoder
