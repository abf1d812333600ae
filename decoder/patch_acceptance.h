// The check every candidate node patch passes before it is committed
// (DESIGN "Reconstruction"): what makes the glued surface closed, manifold
// and consistently oriented by construction.
#pragma once

#include <span>
#include <vector>

#include "decoder/rings.h"
#include "decoder/surface_under_construction.h"
#include "ergc/mesh.h"

namespace ergc::decoder {

//! True when `patch` (triangles on vertices of `surface`, its own new ones
//! from `first_new` on) is one manifold, consistently oriented piece of
//! genus 0 whose boundary is exactly the rings of `loops`, each run the way
//! patch_boundary says, and shares no edge with the committed surface other
//! than those rings' edges.
bool acceptable_patch(const SurfaceUnderConstruction& surface, const std::vector<Ring>& rings,
                      std::span<const Triangle> patch, const std::vector<NodeLoop>& loops,
                      VertexIndex first_new);

}  // namespace ergc::decoder
