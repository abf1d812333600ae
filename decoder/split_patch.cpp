#include "decoder/split_patch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "decoder/corridors.h"
#include "decoder/loop_cuts.h"
#include "decoder/patch_crossing.h"
#include "decoder/tiling.h"

namespace ergc::decoder {
namespace {

//! Up to this many partners of a split loop, every way of grouping them in
//! two is tried; beyond, only the grouping along their centroids' axis.
constexpr std::size_t kMaxGroupedPartners = 4;

}  // namespace

SplitPatches::SplitPatches(const PatchContext& context, BandChoice& bands, DecodeStats& stats)
    : context_(context), bands_(bands), stats_(stats) {}

bool SplitPatches::split_patch(const SketchNode& node, const std::vector<NodeLoop>& loops,
                               std::size_t choice, const SplitMode& mode,
                               std::vector<Triangle>& tris) {
  if (loops.size() < 3) return false;
  std::size_t above = 0;
  for (const NodeLoop& l : loops) above += l.node_above ? 1 : 0;
  const bool single_is_lower = above == 1;  // the node lies above exactly one loop
  if (above != 1 && above != loops.size() - 1) return false;
  const NodeLoop* single = nullptr;
  std::vector<NodeLoop> partners;
  for (const NodeLoop& l : loops) {
    if (l.node_above == single_is_lower) {
      single = &l;
    } else {
      partners.push_back(l);
    }
  }
  const Ring& ring = context_.rings[single->contour];
  const PlaneFrame& frame = context_.frame;
  const Point2 saddle{frame.to_u(node.representative), frame.to_v(node.representative)};
  return split(ring.vertices, ring.uv, partners, single_is_lower, &saddle, node.representative,
               choice, mode, tris);
}

bool SplitPatches::merge_patch(const SketchNode& node, const std::vector<NodeLoop>& loops,
                               bool merge_lower, std::size_t choice, const SplitMode& mode,
                               std::vector<Triangle>& tris) {
  std::vector<NodeLoop> merged, partners;
  for (const NodeLoop& l : loops) (l.node_above == merge_lower ? merged : partners).push_back(l);
  if (merged.size() < 2 || partners.empty()) return false;
  const JoinedRing ring = join_by_corridors(context_, merged, tris);
  const PlaneFrame& frame = context_.frame;
  const Point2 saddle{frame.to_u(node.representative), frame.to_v(node.representative)};
  return split(ring.vertices, ring.uv, partners, merge_lower, &saddle, node.representative, choice,
               mode, tris);
}

Point2 SplitPatches::centroid(const NodeLoop& l) const {
  const std::vector<Point2>& uv = context_.rings[l.contour].uv;
  Point2 c{0, 0};
  for (const Point2& q : uv) c[0] += q[0], c[1] += q[1];
  const double n = static_cast<double>(uv.size());
  return {c[0] / n, c[1] / n};
}

std::vector<SplitPatches::RankedCut> SplitPatches::rank_cuts(
    const std::vector<VertexIndex>& vertices, const std::vector<Point2>& uv,
    const std::vector<NodeLoop>& partners, const Point2* through, const Vec3& rep) const {
  const std::vector<Vec3>& positions = context_.surface.positions();
  const PlaneFrame& frame = context_.frame;
  // Which partners go to which half: every grouping when there are few,
  // else the partners ordered along the axis of their two farthest
  // centroids, cut at the widest gap.
  const std::size_t k = partners.size();
  std::vector<std::uint32_t> groupings;  // bit i set: partner i is in `high`
  if (k <= kMaxGroupedPartners) {
    for (std::uint32_t mask = 1; mask < (1u << (k - 1)); ++mask) groupings.push_back(mask);
    if (k == 2) groupings = {1};
  } else {
    std::vector<Point2> centroids;
    for (const NodeLoop& l : partners) centroids.push_back(centroid(l));
    groupings.push_back(axis_grouping(centroids));
  }
  const std::size_t n = vertices.size();
  const double edge = std::max(loop_length(uv) / static_cast<double>(n), 1e-300);
  const double height = dot(rep, frame.d);
  std::vector<std::size_t> loop_order(n);  // each loop point's index, to cut like uv
  for (std::size_t v = 0; v < n; ++v) loop_order[v] = v;
  // The candidate cuts ranked by how close their halves and groups lie to
  // each other (both ways, so neither group is left a sliver of the loop).
  std::vector<RankedCut> ranked;
  for (const std::uint32_t mask : groupings) {
    std::vector<NodeLoop> group_low, group_high;
    for (std::size_t i = 0; i < k; ++i)
      (mask >> i & 1 ? group_high : group_low).push_back(partners[i]);
    const std::vector<Point2> low_uv = group_points(group_low), high_uv = group_points(group_high);
    // Every cut's halves are runs of the loop plus its bridge: the loop
    // points' distances to each group are found once per grouping, and each
    // half's index serves both groups. The sums add the same terms in the
    // same order as nearest_sum would.
    const PointsByU low_index(low_uv), high_index(high_uv);
    std::vector<double> to_low(uv.size()), to_high(uv.size());
    for (std::size_t v = 0; v < uv.size(); ++v) {
      to_low[v] = std::sqrt(low_index.nearest_squared(uv[v]));
      to_high[v] = std::sqrt(high_index.nearest_squared(uv[v]));
    }
    // The bridge should cross where the surface pinches: at the saddle
    // point when the sketch gives it, else halfway between the groups'
    // nearest points.
    const Point2 pinch = through && k == 2 ? *through : midway(low_uv, high_uv);
    std::vector<std::pair<std::size_t, std::size_t>> cuts = cut_candidates(uv, low_uv, high_uv);
    cuts.push_back(closest_approach(uv, pinch));
    for (const auto& [i, j] : cuts) {
      if (i == j) continue;
      std::vector<Vec3> path =
          bridge_path(positions[vertices[i]], positions[vertices[j]], pinch, height, edge);
      std::vector<Point2> path_uv;
      for (const Vec3& x : path) path_uv.push_back({frame.to_u(x), frame.to_v(x)});
      const std::vector<std::size_t> bridge_marks(path_uv.size(), n);  // not a loop point
      const auto [u1, u2] = halves(uv, path_uv, i, j);
      const auto [v1, v2] = halves(loop_order, bridge_marks, i, j);
      // The sum over a half of its points' distances to a group.
      const auto half_sum = [&](const std::vector<std::size_t>& half,
                                const std::vector<Point2>& points, const std::vector<double>& to,
                                const PointsByU& index) {
        double sum = 0;
        for (std::size_t t = 0; t < half.size(); ++t)
          sum += half[t] < n ? to[half[t]] : std::sqrt(index.nearest_squared(points[t]));
        return sum;
      };
      const PointsByU index1(u1), index2(u2);
      const double kept = half_sum(v1, u1, to_low, low_index) + nearest_sum(low_uv, index1) +
                          half_sum(v2, u2, to_high, high_index) + nearest_sum(high_uv, index2);
      const double exchanged = half_sum(v1, u1, to_high, high_index) +
                               nearest_sum(high_uv, index1) + half_sum(v2, u2, to_low, low_index) +
                               nearest_sum(low_uv, index2);
      if (kept <= exchanged) {
        ranked.push_back({kept, i, j, std::move(path), group_low, group_high});
      } else {
        ranked.push_back({exchanged, i, j, std::move(path), group_high, group_low});
      }
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const RankedCut& x, const RankedCut& y) { return x.cost < y.cost; });
  return ranked;
}

// A half with one partner left is tiled to it.
void SplitPatches::tile_to_partner(const std::vector<VertexIndex>& lower,
                                   const std::vector<VertexIndex>& upper, const SplitMode& mode,
                                   std::vector<Triangle>& tris) {
  if (mode.untangle) {
    const std::vector<Triangle> so_far = tris;
    bands_.tile_untangled(lower, upper, so_far, tris);
    return;
  }
  const std::vector<Vec3>& positions = context_.surface.positions();
  std::vector<Triangle> band;
  tile_band(positions, lower, upper, band);
  // Any band will do here, but not one that folds a thin finger of a ring
  // over itself when closing the finger does not cross; beside crossing
  // contours, where every band may cross, when closing it keeps the
  // crossings nearer them.
  if (patch_crosses(positions, band, {})) {
    if (auto zipped = bands_.zipped_band(lower, upper, tris);
        zipped && (mode.beside_crossings
                       ? bands_.reach_of_crossings(*zipped) < bands_.reach_of_crossings(band)
                       : !patch_crosses(positions, *zipped, {}))) {
      band = std::move(*zipped);
      ++stats_.closed_fingers;
    }
  }
  tris.insert(tris.end(), band.begin(), band.end());
}

bool SplitPatches::split(const std::vector<VertexIndex>& vertices, const std::vector<Point2>& uv,
                         const std::vector<NodeLoop>& partners, bool single_is_lower,
                         const Point2* through, const Vec3& rep, std::size_t choice,
                         const SplitMode& mode, std::vector<Triangle>& tris) {
  if (partners.size() == 1) {
    if (choice > 0) return false;
    const std::vector<VertexIndex>& other = context_.rings[partners[0].contour].vertices;
    tile_to_partner(single_is_lower ? vertices : other, single_is_lower ? other : vertices, mode,
                    tris);
    return true;
  }
  // The first cut of a node's patch is ranked once for all its choices.
  std::vector<RankedCut> local;
  const std::vector<RankedCut>* ranked = &local;
  if (through != nullptr) {
    // Two saddles can split the same loop, for different partners.
    std::vector<std::size_t> key{vertices.size(), vertices.front(), vertices.back()};
    for (const NodeLoop& l : partners) key.push_back(l.contour);
    if (key != top_cuts_key_) {
      top_cuts_ = rank_cuts(vertices, uv, partners, through, rep);
      top_cuts_key_ = key;
    }
    ranked = &top_cuts_;
  } else {
    local = rank_cuts(vertices, uv, partners, through, rep);
  }
  // A worse cut is worth trying only while it fits nearly as well: past
  // that, avoiding a crossing costs more shape than it saves (unless no cut
  // within it would be clean once blended: the patch search then allows any).
  if (choice >= ranked->size() || (*ranked)[choice].cost > mode.cut_slack * ranked->front().cost)
    return false;
  const RankedCut& cut = (*ranked)[choice];
  const std::size_t p = cut.p, q = cut.q;
  std::vector<VertexIndex> bridge;  // from p's end to q's end
  std::vector<Point2> bridge_uv;
  for (const Vec3& x : cut.bridge) {
    bridge.push_back(context_.surface.add_vertex(x, true));
    bridge_uv.push_back({context_.frame.to_u(x), context_.frame.to_v(x)});
  }
  const auto [r1, r2] = halves(vertices, bridge, p, q);
  const auto [u1, u2] = halves(uv, bridge_uv, p, q);
  return split(r1, u1, cut.low, single_is_lower, nullptr, rep, 0, mode, tris) &&
         split(r2, u2, cut.high, single_is_lower, nullptr, rep, 0, mode, tris);
}

std::vector<Vec3> SplitPatches::bridge_path(const Vec3& from, const Vec3& to, const Point2& pinch,
                                            double height, double edge) const {
  const PlaneFrame& frame = context_.frame;
  const Point2 a{frame.to_u(from), frame.to_v(from)}, b{frame.to_u(to), frame.to_v(to)};
  const double direct = plane_length(b[0] - a[0], b[1] - a[1]);
  const double detour = plane_length(pinch[0] - a[0], pinch[1] - a[1]) +
                        plane_length(b[0] - pinch[0], b[1] - pinch[1]);
  const Point2 via =
      detour <= 1.5 * direct ? pinch : Point2{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
  const Vec3 mid = frame.lift(via[0], via[1], height);
  const double first = norm(mid - from), length = first + norm(to - mid);
  const int count = std::clamp(static_cast<int>(std::lround(length / edge)) - 1, 1, 64);
  std::vector<Vec3> path;
  for (int k = 1; k <= count; ++k) {
    const double t = static_cast<double>(k) / (count + 1) * length;
    path.push_back(t <= first
                       ? from + (mid - from) * (first > 0 ? t / first : 0.0)
                       : mid + (to - mid) * ((t - first) / std::max(length - first, 1e-300)));
  }
  return path;
}

std::vector<Point2> SplitPatches::group_points(const std::vector<NodeLoop>& group) const {
  std::vector<Point2> points;
  for (const NodeLoop& l : group) {
    const std::vector<Point2>& uv = context_.rings[l.contour].uv;
    points.insert(points.end(), uv.begin(), uv.end());
  }
  return points;
}

}  // namespace ergc::decoder
