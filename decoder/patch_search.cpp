#include "decoder/patch_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "decoder/blending.h"
#include "decoder/fallback_patches.h"
#include "decoder/lifted_patch.h"
#include "decoder/patch_acceptance.h"
#include "decoder/patch_crossing.h"

namespace ergc::decoder {
namespace {

//! How many of a split's ranked first cuts are tried before falling back to
//! a patch that crosses the surface around it (of which only those whose
//! cost is within kCutSlack of the best).
constexpr std::size_t kCutChoices = 8;
//! How many ranked cuts, at any cost, are smoothed and untangled on their
//! own for a node whose every patch crossed the surface around it ...
constexpr std::size_t kFallbackChoices = 16;
//! ... with how many edits each.
constexpr std::size_t kFallbackUntangleBudget = 400;

}  // namespace

PatchSearch::PatchSearch(const PatchContext& context, BandChoice& bands,
                         const std::unordered_set<std::uint64_t>& contour_edges,
                         std::span<const Vec3> contour_crossings, int smoothing_iterations,
                         DecodeStats& stats)
    : context_(context),
      bands_(bands),
      splits_(context, bands, stats),
      contour_edges_(contour_edges),
      contour_crossings_(contour_crossings),
      smoothing_iterations_(smoothing_iterations),
      stats_(stats) {}

void PatchSearch::build_node(const SketchNode& node, const std::vector<NodeLoop>& loops) {
  bands_.renew_budget();
  // A patch that cuts its own bands makes the surface self-intersect; a later
  // kind that does not is preferred, and failing that the first acceptable.
  const BoundingBox reach = node_reach(node, loops);
  const std::vector<Triangle> around = context_.surface.triangles_near(reach);
  if (commit_first_patch(node, loops, &around, false)) {
    // It crosses nothing it can reach; it was tested against everything
    // built there only if it stays inside.
    if (reach.contains(context_.surface.last_piece_box()))
      context_.surface.mark_last_piece_checked();
    return;
  }
  const bool hopeless = near_contour_crossing(reach);
  stats_.unsearched_nodes += hopeless ? 1 : 0;
  if (!hopeless && commit_clean_after_blending(node, loops, around)) return;
  // Beside crossing contours, bands are judged by where they cross.
  if (commit_first_patch(node, loops, nullptr, hopeless)) return;
  std::vector<Triangle> tris;
  if (loops.size() == 1) {
    fan_cap(context_, node, loops[0], tris);
    ++stats_.fan_caps;
  } else {
    hub_patch(context_, node, loops, tris);
    ++stats_.hub_patches;
  }
  // Both fallbacks are correct by construction; acceptable_patch would only
  // fail on a bug, which the final topology check then reports.
  context_.surface.commit(tris);
}

bool PatchSearch::build_patch(PatchKind kind, std::size_t choice, const SketchNode& node,
                              const std::vector<NodeLoop>& loops, const SplitMode& mode,
                              std::vector<Triangle>& tris) {
  tris.clear();
  switch (kind) {
    case PatchKind::kLifted:
      return choice == 0 && lifted_patch(context_, node, loops, tris);
    case PatchKind::kSplit:
      return splits_.split_patch(node, loops, choice, mode, tris);
    default:
      return splits_.merge_patch(node, loops, kind == PatchKind::kMergeLower, choice, mode, tris);
  }
}

void PatchSearch::commit_patch(PatchKind kind, const std::vector<Triangle>& tris) {
  context_.surface.commit(tris);
  ++(kind == PatchKind::kLifted  ? stats_.planar_patches
     : kind == PatchKind::kSplit ? stats_.split_patches
                                 : stats_.merged_patches);
}

// Tries the lifted, split and merged patches in that order and commits the
// first acceptable one; with `around`, only one that does not cross those
// triangles.
bool PatchSearch::commit_first_patch(const SketchNode& node, const std::vector<NodeLoop>& loops,
                                     const std::vector<Triangle>* around, bool beside_crossings) {
  const VertexIndex first_new = context_.surface.vertex_count();
  // Without `around` any patch will do: its bands are tiled the default way.
  const SplitMode mode{around != nullptr, beside_crossings, kCutSlack};
  // The cuts in order of rank: without `around` only the best (any cut gives
  // the right topology; the others are there to avoid crossings).
  const std::size_t choices = around ? kCutChoices : 1;
  std::vector<Triangle> tris;
  // Candidates after the first are tested against `around` prepared once.
  std::optional<SurfaceAround> prepared;
  bool tested = false;
  const auto crosses_around = [&] {
    if (!tested) {
      tested = true;
      return patch_crosses(context_.surface.positions(), tris, *around);
    }
    if (!prepared) prepared.emplace(context_.surface.positions(), *around);
    return prepared->crossed_by(tris);
  };
  for (const PatchKind kind :
       {PatchKind::kLifted, PatchKind::kSplit, PatchKind::kMergeLower, PatchKind::kMergeUpper}) {
    for (std::size_t choice = 0; choice < choices; ++choice) {
      const bool built = build_patch(kind, choice, node, loops, mode, tris);
      if (built && acceptable_patch(context_.surface, context_.rings, tris, loops, first_new) &&
          !(around && crosses_around())) {
        commit_patch(kind, tris);
        return true;
      }
      context_.surface.rollback(first_new);
      if (!built) break;
    }
  }
  return false;
}

// For a node whose every patch crossed the surface around it before
// blending, which undoes many such crossings, and untangling more. The
// candidates (the lifted patch, and the first kFallbackChoices ranked cuts
// at any cost of the split and of the merges from either side), in that
// order, are each smoothed with `around` alone and untangled, and the first
// that crosses nothing then is committed. When none does, nothing is: the
// best-ranked patch keeps the shape. (Untangling every one in rank order
// finds a clean patch sooner than smoothing them all first and untangling
// those that cross least: bull.off's sketch, 2.7 G instructions against 3.2 G.)
bool PatchSearch::commit_clean_after_blending(const SketchNode& node,
                                              const std::vector<NodeLoop>& loops,
                                              const std::vector<Triangle>& around) {
  const VertexIndex first_new = context_.surface.vertex_count();
  std::vector<Triangle> tris;
  // Bands tiled the default way; any cut will do, however much costlier.
  const SplitMode mode{false, false, HUGE_VAL};
  for (const PatchKind kind :
       {PatchKind::kLifted, PatchKind::kSplit, PatchKind::kMergeLower, PatchKind::kMergeUpper}) {
    for (std::size_t choice = 0; choice < kFallbackChoices; ++choice) {
      const bool built = build_patch(kind, choice, node, loops, mode, tris);
      if (built && acceptable_patch(context_.surface, context_.rings, tris, loops, first_new) &&
          blend_candidate(context_.surface, tris, first_new, around, contour_edges_,
                          smoothing_iterations_, kFallbackUntangleBudget)
                  .untangled == 0) {
        commit_patch(kind, tris);
        ++stats_.blended_choices;
        return true;
      }
      context_.surface.rollback(first_new);
      if (!built) break;
    }
  }
  return false;
}

// Where a patch of this node can reach: the box of its loops and its
// representative point, grown by a tenth of its size on every side
// (bridges and lifted interiors stay inside; smoothing moves them little).
BoundingBox PatchSearch::node_reach(const SketchNode& node,
                                    const std::vector<NodeLoop>& loops) const {
  BoundingBox box;
  box.extend(node.representative);
  for (const NodeLoop& l : loops)
    for (const VertexIndex v : context_.rings[l.contour].vertices)
      box.extend(context_.surface.positions()[v]);
  return box.grown((box.max - box.min) * 0.1);
}

// Contours of one level that cross (the original crosses itself there)
// make every surface through them cross itself, so near where they do no
// search for a patch that crosses nothing is worth its time.
bool PatchSearch::near_contour_crossing(const BoundingBox& box) const {
  return std::any_of(contour_crossings_.begin(), contour_crossings_.end(),
                     [&](const Vec3& p) { return box.contains(p); });
}

}  // namespace ergc::decoder
