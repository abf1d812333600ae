#include "decoder/blending.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "decoder/patch_crossing.h"
#include "decoder/smoothing.h"
#include "decoder/untangle.h"

namespace ergc::decoder {
namespace {

//! Rounds of putting back smoothed vertices whose triangles came to cross.
constexpr int kUndoRounds = 8;
//! Edits untangle_crossings may try on a decoded surface.
constexpr std::size_t kUntangleBudget = 4000;

// Smoothing moves free vertices after every patch was checked, and can
// push one through a neighbour: the vertices of a moved triangle that now
// crosses, and did not before, go back where they were built, until none
// does. (Smoothing also undoes some crossings; those moves are kept.)
void undo_crossing_moves(BuiltSurface& surface, const std::vector<Vec3>& unsmoothed,
                         DecodeStats& stats) {
  Mesh& mesh = surface.mesh;
  const std::size_t n = mesh.triangles.size();
  std::vector<bool> may_move(n, false);
  for (std::size_t t = 0; t < n; ++t) {
    for (const VertexIndex v : mesh.triangles[t])
      if (surface.movable[v] || surface.hub[v]) may_move[t] = true;
  }
  // Whether a triangle crossed, before smoothing, another one with one of
  // them able to move (-1: not asked yet). Only the few that cross after
  // smoothing are asked, with the pairs that hold them: what a sweep of
  // every triangle that may move would say of them.
  std::vector<std::int8_t> crossed_before(n, -1);
  const auto ask_before = [&](const std::vector<std::size_t>& crossing) {
    std::vector<bool> asked(n, false);
    bool any = false;
    for (const std::size_t t : crossing)
      if (crossed_before[t] < 0) asked[t] = any = true, crossed_before[t] = 0;
    if (!any) return;
    for (const auto& [i, k] : crossing_pairs(unsmoothed, mesh.triangles, asked)) {
      if (!(may_move[i] || may_move[k])) continue;
      if (asked[i]) crossed_before[i] = 1;
      if (asked[k]) crossed_before[k] = 1;
    }
  };
  for (int round = 0; round < kUndoRounds; ++round) {
    std::vector<bool> moved(n, false);
    for (std::size_t t = 0; t < n; ++t) {
      for (const VertexIndex v : mesh.triangles[t])
        if (mesh.positions[v] != unsmoothed[v]) moved[t] = true;
    }
    std::size_t undone = 0;
    const std::vector<std::size_t> crossing =
        crossing_triangles(mesh.positions, mesh.triangles, moved);
    ask_before(crossing);
    for (const std::size_t t : crossing) {
      if (crossed_before[t] == 1) continue;
      for (const VertexIndex v : mesh.triangles[t]) {
        if (mesh.positions[v] != unsmoothed[v]) mesh.positions[v] = unsmoothed[v], ++undone;
      }
    }
    stats.unsmoothed_vertices += undone;
    if (undone == 0) break;
  }
}

// The crossings left go to untangle_crossings, with the contours held. Two
// triangles can cross only if one of them moved in smoothing or belongs to
// a piece committed unchecked: a checked piece crossed nothing built near
// it before, nor anything checked after it.
void untangle_left(BuiltSurface& surface, const std::vector<Vec3>& unsmoothed,
                   const std::unordered_set<std::uint64_t>& contour_edges,
                   std::span<const Vec3> contour_crossings, DecodeStats& stats) {
  Mesh& mesh = surface.mesh;
  std::vector<bool> may_cross = surface.unchecked;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const VertexIndex v : mesh.triangles[t])
      if (mesh.positions[v] != unsmoothed[v]) may_cross[t] = true;
  }
  // Only the edits are counted: what crosses after is not asked.
  const UntangleStats untangled =
      untangle_crossings(mesh, surface.movable, contour_edges, may_cross, kUntangleBudget,
                         contour_crossings, false, false);
  stats.untangle_edits += untangled.flips + untangled.splits + untangled.moves;
}

}  // namespace

void smooth_blend(Mesh& mesh, const std::vector<std::uint8_t>& hub,
                  const std::vector<std::uint8_t>& movable, int iterations) {
  if (iterations <= 0) return;
  smooth_free_vertices(mesh, hub, 4 * iterations, 0.5);
  smooth_free_vertices(mesh, movable, iterations, 0.5, -0.53);
}

Mesh blend_surface(BuiltSurface surface, const std::unordered_set<std::uint64_t>& contour_edges,
                   std::span<const Vec3> contour_crossings, int smoothing_iterations,
                   DecodeStats& stats) {
  const std::vector<Vec3> unsmoothed = surface.mesh.positions;
  if (smoothing_iterations > 0) {
    smooth_blend(surface.mesh, surface.hub, surface.movable, smoothing_iterations);
    undo_crossing_moves(surface, unsmoothed, stats);
  }
  untangle_left(surface, unsmoothed, contour_edges, contour_crossings, stats);
  return std::move(surface.mesh);
}

CandidateCrossings blend_candidate(const SurfaceUnderConstruction& surface,
                                   std::span<const Triangle> patch, VertexIndex first_new,
                                   std::span<const Triangle> around,
                                   const std::unordered_set<std::uint64_t>& contour_edges,
                                   int smoothing_iterations, std::size_t untangle_budget) {
  Mesh local;
  std::vector<std::uint8_t> movable, hub;
  std::unordered_map<VertexIndex, VertexIndex> local_of;
  std::vector<VertexIndex> global_of;
  const auto add = [&](const Triangle& t) {
    Triangle mapped{};
    for (int i = 0; i < 3; ++i) {
      auto [it, inserted] = local_of.try_emplace(t[i], static_cast<VertexIndex>(global_of.size()));
      if (inserted) {
        global_of.push_back(t[i]);
        local.positions.push_back(surface.positions()[t[i]]);
        const bool own = t[i] >= first_new;
        movable.push_back(own && surface.movable(t[i]) ? 1 : 0);
        hub.push_back(own && surface.hub(t[i]) ? 1 : 0);
      }
      mapped[i] = it->second;
    }
    local.triangles.push_back(mapped);
  };
  for (const Triangle& t : patch) add(t);
  for (const Triangle& t : around) add(t);
  smooth_blend(local, hub, movable, smoothing_iterations);
  std::vector<bool> own(local.triangles.size(), false);
  std::fill_n(own.begin(), static_cast<std::ptrdiff_t>(patch.size()), true);
  if (untangle_budget == 0) {
    const std::size_t crossing = crossing_triangles(local.positions, local.triangles, own).size();
    return {crossing, crossing};
  }
  std::unordered_set<std::uint64_t> held;
  for (const Triangle& t : local.triangles) {
    for (int i = 0; i < 3; ++i) {
      const VertexIndex a = t[i], b = t[(i + 1) % 3];
      if (contour_edges.count(edge_key(global_of[a], global_of[b]))) held.insert(edge_key(a, b));
    }
  }
  const UntangleStats untangled =
      untangle_crossings(local, movable, held, own, untangle_budget, {}, true);
  return {untangled.crossing_before, untangled.crossing_after};
}

}  // namespace ergc::decoder
