// The node patches that always work (DESIGN "Reconstruction"), for a node
// none of whose other patches was acceptable: correct by construction,
// though far from the original's shape until blended.
#pragma once

#include <vector>

#include "core/sketch.h"
#include "decoder/patch_context.h"
#include "ergc/mesh.h"

namespace ergc::decoder {

//! A cap for a node with one loop: a fan from the loop (its patch_boundary)
//! to a new, fixed vertex at the representative point. Appends to `tris`.
void fan_cap(const PatchContext& context, const SketchNode& node, const NodeLoop& loop,
             std::vector<Triangle>& tris);

//! A genus-0 patch with loops.size() >= 2 boundaries: a planar grid of
//! 3 x (2h + 1) cells around the representative point, in the level
//! plane's axes, with h = b - 1 single-cell holes, whose outer boundary (for
//! the longest loop) and holes (for the others, in order) are laid on their
//! loops and joined to them by tubes (decoder/tiling.h). The grid's
//! interior vertices are hub vertices, smoothed into place when blended;
//! its boundary cycles' are fixed, a tenth of the way from their loop to
//! the representative point. Appends to `tris`.
void hub_patch(const PatchContext& context, const SketchNode& node,
               const std::vector<NodeLoop>& loops, std::vector<Triangle>& tris);

}  // namespace ergc::decoder
