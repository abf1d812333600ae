// Choosing each node's patch (DESIGN "Reconstruction"): the patch kinds
// and ranked cuts are tried in order, each candidate built into the
// surface, checked, and committed or rolled back, so that the patch
// committed crosses nothing around it where the sketch allows that.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_set>
#include <vector>

#include "core/sketch.h"
#include "decoder/band_choice.h"
#include "decoder/patch_context.h"
#include "decoder/split_patch.h"
#include "ergc/decode.h"
#include "ergc/mesh.h"

namespace ergc::decoder {

//! Builds and commits one patch per node into `context.surface`, whose
//! rings and bands are laid.
class PatchSearch {
 public:
  //! `contour_edges`: the rings' edges (edge_key, decoder/untangle.h);
  //! `contour_crossings`: where contours of one level cross
  //! (decoder/rings.h); `smoothing_iterations` as blending will smooth. The
  //! referenced objects must outlive this one. `stats` counts the patches.
  PatchSearch(const PatchContext& context, BandChoice& bands,
              const std::unordered_set<std::uint64_t>& contour_edges,
              std::span<const Vec3> contour_crossings, int smoothing_iterations,
              DecodeStats& stats);

  //! Commits a genus-0 patch with exactly `loops` (node_loops_of) as its
  //! boundary (decoder/patch_acceptance.h): the first of the lifted, split
  //! and merged (lower side, then upper) patches, each for its first few
  //! ranked cuts within kCutSlack of the best, that crosses nothing
  //! around the node (it is then marked checked when it stays where a patch
  //! of the node can reach); else, unless contours of one level cross
  //! there, the first of many more, at any cost, that crosses nothing once
  //! blended and untangled on its own (decoder/blending.h); else the first
  //! acceptable patch built the default way; else the fan cap or the hub
  //! patch (decoder/fallback_patches.h), which always fit.
  void build_node(const SketchNode& node, const std::vector<NodeLoop>& loops);

 private:
  enum class PatchKind { kLifted, kSplit, kMergeLower, kMergeUpper };

  // Builds the kind's patch for the `choice`-th ranked first cut into the
  // cleared `tris`; false when there is no such patch (a lifted patch has
  // only choice 0).
  bool build_patch(PatchKind kind, std::size_t choice, const SketchNode& node,
                   const std::vector<NodeLoop>& loops, const SplitMode& mode,
                   std::vector<Triangle>& tris);
  void commit_patch(PatchKind kind, const std::vector<Triangle>& tris);
  bool commit_first_patch(const SketchNode& node, const std::vector<NodeLoop>& loops,
                          const std::vector<Triangle>* around, bool beside_crossings);
  bool commit_clean_after_blending(const SketchNode& node, const std::vector<NodeLoop>& loops,
                                   const std::vector<Triangle>& around);
  BoundingBox node_reach(const SketchNode& node, const std::vector<NodeLoop>& loops) const;
  bool near_contour_crossing(const BoundingBox& box) const;

  PatchContext context_;
  BandChoice& bands_;
  SplitPatches splits_;
  const std::unordered_set<std::uint64_t>& contour_edges_;
  std::span<const Vec3> contour_crossings_;
  int smoothing_iterations_ = 0;
  DecodeStats& stats_;
};

}  // namespace ergc::decoder
