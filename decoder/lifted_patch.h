// The first node patch tried (DESIGN "Reconstruction": caps, annuli,
// branchings whose loops nest in projection): the plane region a node's
// loops bound, triangulated (decoder/planar_patch.h) and lifted.
#pragma once

#include <vector>

#include "core/sketch.h"
#include "decoder/patch_context.h"
#include "ergc/mesh.h"

namespace ergc::decoder {

//! Appends to `tris` the constrained Delaunay triangulation of the plane
//! region `loops` bound, its interior points added to the surface (movable)
//! and lifted: toward the node's representative point when all loops lie
//! on one level (caps, annuli), rising as a quarter circle with the
//! distance from the loops; else blended between the loops' levels by
//! inverse squared distance. A chord the surface already has is split (a
//! thin plate's second side). Wound so the first loop runs the way
//! patch_boundary says. False when the loops touch or cross in the plane or
//! the triangulation fails; whether the patch has the node's topology is
//! for the caller to check (decoder/patch_acceptance.h). Counted as a
//! planar patch (DecodeStats::planar_patches).
bool lifted_patch(const PatchContext& context, const SketchNode& node,
                  const std::vector<NodeLoop>& loops, std::vector<Triangle>& tris);

}  // namespace ergc::decoder
