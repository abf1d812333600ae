// The branching patches (DESIGN "Reconstruction"): a saddle's single loop,
// or a macro-node's loops of one side joined by corridors
// (decoder/corridors.h), cut by bridges (decoder/loop_cuts.h) into halves
// that are tiled to the loops on the other side: pairs of pants whose
// seams are the bridges.
#pragma once

#include <cstddef>
#include <vector>

#include "core/sketch.h"
#include "decoder/band_choice.h"
#include "decoder/patch_context.h"
#include "ergc/decode.h"
#include "ergc/mesh.h"

namespace ergc::decoder {

//! How much costlier than the best a node's first cut may be by default.
inline constexpr double kCutSlack = 1.5;

//! How a split tiles its bands and which of its ranked first cuts it takes.
struct SplitMode {
  //! Tile each half's band crossing-aware (BandChoice::tile_untangled)
  //! rather than the default way.
  bool untangle = true;
  //! The node lies beside crossing contours: a default band that crosses
  //! itself takes its fingers closed when that keeps its crossings nearer
  //! them (else when the closed one does not cross itself).
  bool beside_crossings = false;
  //! A ranked first cut is taken only when it costs at most this many times
  //! the best one.
  double cut_slack = kCutSlack;
};

//! Builds split and merged patches into `context`, ranking a node's first
//! cuts once for all the choices tried for it.
class SplitPatches {
 public:
  //! `bands` tiles the halves' bands; `stats` counts closed_fingers. Both
  //! must outlive this object.
  SplitPatches(const PatchContext& context, BandChoice& bands, DecodeStats& stats);

  //! A saddle with one loop S on one side and k >= 2 on the other: S is cut
  //! in two by a bridge of new (movable) vertices across a line that
  //! separates the k partners into two groups, and each half is handled
  //! with its group the same way until each half has one partner, to which
  //! it is tiled. The first bridge passes through the saddle point. Appends
  //! the patch to `tris`. `choice` ranks the first cut: 0 takes the best, k
  //! the k-th best; false when there are not that many within the mode's
  //! slack, or the node is no such saddle.
  bool split_patch(const SketchNode& node, const std::vector<NodeLoop>& loops, std::size_t choice,
                   const SplitMode& mode, std::vector<Triangle>& tris);

  //! A node with several loops on both sides (a macro-node, e.g. a small
  //! branch leaving and another joining a tube within one slab): the loops
  //! on the lower side (`merge_lower`) or the upper are joined into one ring
  //! by corridors, which is then split for the loops on the other side as a
  //! saddle's single loop is. False when that side has fewer than two loops
  //! or the other none, or as split_patch.
  bool merge_patch(const SketchNode& node, const std::vector<NodeLoop>& loops, bool merge_lower,
                   std::size_t choice, const SplitMode& mode, std::vector<Triangle>& tris);

 private:
  //! A way to cut a loop in two for a split: the bridge from vertex p to q,
  //! and the partners of the halves q..p and p..q.
  struct RankedCut {
    double cost;
    std::size_t p, q;
    std::vector<Vec3> bridge;
    std::vector<NodeLoop> low, high;
  };

  // Splits the loop (`vertices`, `uv`) for `partners`, the first cut
  // through `through` when given (a node's first cut, ranked once for all
  // its choices); `choice` as split_patch's.
  bool split(const std::vector<VertexIndex>& vertices, const std::vector<Point2>& uv,
             const std::vector<NodeLoop>& partners, bool single_is_lower, const Point2* through,
             const Vec3& rep, std::size_t choice, const SplitMode& mode,
             std::vector<Triangle>& tris);
  void tile_to_partner(const std::vector<VertexIndex>& lower, const std::vector<VertexIndex>& upper,
                       const SplitMode& mode, std::vector<Triangle>& tris);
  // The candidate cuts of a loop for `partners`, best first.
  std::vector<RankedCut> rank_cuts(const std::vector<VertexIndex>& vertices,
                                   const std::vector<Point2>& uv,
                                   const std::vector<NodeLoop>& partners, const Point2* through,
                                   const Vec3& rep) const;
  // The points of a bridge from `from` to `to` (both excluded), about `edge`
  // apart, rising to `height`: through `pinch` unless that is a detour, else
  // straight across.
  std::vector<Vec3> bridge_path(const Vec3& from, const Vec3& to, const Point2& pinch,
                                double height, double edge) const;
  std::vector<Point2> group_points(const std::vector<NodeLoop>& group) const;
  Point2 centroid(const NodeLoop& l) const;

  PatchContext context_;
  BandChoice& bands_;
  DecodeStats& stats_;
  //! The ranked first cuts of the node patch being built, and what they cut.
  std::vector<RankedCut> top_cuts_;
  std::vector<std::size_t> top_cuts_key_;
};

}  // namespace ergc::decoder
