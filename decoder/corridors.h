// The first half of a macro-node's branching (DESIGN "Reconstruction"): its
// loops on one side joined into one ring by corridors, which
// decoder/split_patch.h then splits for the loops on the other side.
#pragma once

#include <vector>

#include "decoder/patch_context.h"
#include "decoder/planar_patch.h"
#include "ergc/mesh.h"

namespace ergc::decoder {

//! A ring made of several rings and the rails of the corridors between them.
struct JoinedRing {
  std::vector<VertexIndex> vertices;
  std::vector<Point2> uv;
};

//! Joins `loops` (at least one, the node on the same side of each) into one
//! ring: starting from the first, the nearest loop not yet joined (by
//! their nearest points) is joined to the ring so far by a corridor, a
//! narrow strip that replaces one edge of each by two rails of new
//! (movable) vertices, about a loop edge apart, with a ladder of triangles
//! between them. Every vertex of the joined ring is distinct, so its tiling
//! stays manifold. The ladders are appended to `tris`, wound so the edges
//! they take out of the loops run as patch_boundary says; the joined ring
//! runs the way the loops do.
JoinedRing join_by_corridors(const PatchContext& context, const std::vector<NodeLoop>& loops,
                             std::vector<Triangle>& tris);

}  // namespace ergc::decoder
