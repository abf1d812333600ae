#include "decoder/reconstruction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/plane_frame.h"
#include "core/sketch_validation.h"
#include "decoder/loop_cuts.h"
#include "decoder/patch_crossing.h"
#include "decoder/planar_patch.h"
#include "decoder/smoothing.h"
#include "decoder/tiling.h"
#include "decoder/untangle.h"

namespace ergc::decoder {
namespace {

constexpr double kPi = 3.14159265358979323846;
//! Up to this many partners of a split loop, every way of grouping them in
//! two is tried; beyond, only the grouping along their centroids' axis.
constexpr std::size_t kMaxGroupedPartners = 4;
//! How many of a split's ranked first cuts are tried before falling back to
//! a patch that crosses the surface around it.
constexpr std::size_t kCutChoices = 8;
//! ... of which only those whose cost is within this factor of the best.
constexpr double kCutSlack = 1.5;
//! How many ranked cuts, at any cost, are smoothed on their own for a node
//! whose every patch crossed the surface around it ...
constexpr std::size_t kFallbackChoices = 16;
//! ... how many of those that cross least are then untangled ...
constexpr std::size_t kFallbackUntangled = 3;
//! ... with how many edits.
constexpr std::size_t kFallbackUntangleBudget = 400;
//! Other tilings tried for one band, or for all bands of all candidate
//! patches of one node together: where crossings cannot be avoided (an
//! original that crosses itself), trying every one for every candidate
//! would dominate decoding. (32 left fixed_top crossing at 128 slices.)
constexpr std::size_t kRetileBudget = 96;
//! How far a point that touches another contour's moves, in its shorter edges.
constexpr double kTouchSeparation = 0.01;
//! Rounds of putting back smoothed vertices whose triangles came to cross.
constexpr int kUndoRounds = 8;
//! Edits untangle_crossings may try on a decoded surface.
constexpr std::size_t kUntangleBudget = 4000;

//! A decoded contour: its vertices in the output and their plane coordinates.
struct Ring {
  std::vector<VertexIndex> vertices;
  std::vector<Point2> uv;
  double height = 0;
};

//! One boundary loop of a node, and whether the node lies above it.
struct NodeLoop {
  std::uint32_t contour = 0;
  bool node_above = false;
};

// Blending's smoothing: the hub vertices first, since they start far from
// where they belong, then every free vertex by Taubin's lambda|mu.
void smooth_blend(Mesh& mesh, const std::vector<std::uint8_t>& hub,
                  const std::vector<std::uint8_t>& movable, int iterations) {
  if (iterations <= 0) return;
  smooth_free_vertices(mesh, hub, 4 * iterations, 0.5);
  smooth_free_vertices(mesh, movable, iterations, 0.5, -0.53);
}

// ---------------------------------------------------------------- structure

// The sketch's structure is checked in core (validate_sketch); this lists,
// per node, the arc ends that are its loops.
std::vector<std::vector<NodeLoop>> node_loops_of(const Sketch& s) {
  std::vector<std::vector<NodeLoop>> node_loops(s.nodes.size());
  for (const SketchArc& arc : s.arcs) {
    node_loops[arc.lower_node].push_back({arc.contours.front(), false});
    node_loops[arc.upper_node].push_back({arc.contours.back(), true});
  }
  return node_loops;
}

// -------------------------------------------------------------------- rings

double loop_length(const std::vector<Point2>& p) {
  double length = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& a = p[i];
    const Point2& b = p[(i + 1) % p.size()];
    length += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  return length;
}

// Removes the tips of zero-width spikes, where the loop runs out and back
// along the same segment (a thin contour quantized flat): the vertex and
// the repeat after it. Such a spike bounds no area and gives any surface
// through it two triangles folded onto each other.
void remove_spikes(std::vector<Point2>& p) {
  for (bool changed = true; changed && p.size() >= 3;) {
    changed = false;
    for (std::size_t i = 0; i < p.size() && p.size() >= 3; ++i) {
      const std::size_t before = (i + p.size() - 1) % p.size(), after = (i + 1) % p.size();
      if (p[before] != p[after]) continue;
      // Erase the later index first so the earlier one stays valid.
      const std::size_t first = std::min(i, after), second = std::max(i, after);
      p.erase(p.begin() + static_cast<std::ptrdiff_t>(second));
      p.erase(p.begin() + static_cast<std::ptrdiff_t>(first));
      changed = true;
    }
  }
}

// The contour's points without repeats and spikes, resampled by arc length when it
// holds more than its length needs, and never fewer than three distinct points.
std::vector<Point2> ring_points(const std::vector<Point2>& input, double spacing, int max_points) {
  std::vector<Point2> p;
  for (const Point2& q : input) {
    if (p.empty() || q != p.back()) p.push_back(q);
  }
  while (p.size() > 1 && p.back() == p.front()) p.pop_back();
  remove_spikes(p);
  const double length = loop_length(p);
  std::size_t wanted = static_cast<std::size_t>(std::ceil(length / std::max(spacing, 1e-300)));
  wanted = std::clamp<std::size_t>(wanted, 8, static_cast<std::size_t>(std::max(max_points, 8)));
  if (p.size() >= 3 && p.size() > wanted && length > 0) {
    std::vector<Point2> out;
    const double step = length / static_cast<double>(wanted);
    double walked = 0, next = 0;
    for (std::size_t i = 0; i < p.size() && out.size() < wanted; ++i) {
      const Point2& a = p[i];
      const Point2& b = p[(i + 1) % p.size()];
      const double seg = std::hypot(b[0] - a[0], b[1] - a[1]);
      while (next <= walked + seg && out.size() < wanted) {
        const double t = seg > 0 ? (next - walked) / seg : 0.0;
        out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
        next += step;
      }
      walked += seg;
    }
    p.clear();
    for (const Point2& q : out) {
      if (p.empty() || q != p.back()) p.push_back(q);
    }
    while (p.size() > 1 && p.back() == p.front()) p.pop_back();
  }
  // Long edges (a coarse original) are split so the tiling can pair points
  // that face each other; a band between two long edges folds at corners.
  const double longest = std::max(4 * spacing, 4 * length / std::max(max_points, 8));
  if (p.size() >= 3 && length > 0) {
    std::vector<Point2> out;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Point2& a = p[i];
      const Point2& b = p[(i + 1) % p.size()];
      const int pieces =
          static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / longest));
      for (int k = 0; k < std::max(pieces, 1); ++k) {
        const double t = static_cast<double>(k) / std::max(pieces, 1);
        out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
      }
    }
    p = std::move(out);
  }
  if (p.size() < 3) {
    // A contour collapsed by quantization: a tiny triangle around it.
    Point2 c{0, 0};
    for (const Point2& q : p)
      c[0] += q[0] / static_cast<double>(p.size()), c[1] += q[1] / static_cast<double>(p.size());
    const double r = std::max({length, std::abs(c[0]) * 1e-9, std::abs(c[1]) * 1e-9, 1e-12});
    p.clear();
    for (int k = 0; k < 3; ++k) {
      const double angle = 2 * kPi * k / 3.0;
      p.push_back({c[0] + r * std::cos(angle), c[1] + r * std::sin(angle)});
    }
  }
  return p;
}

// Quantization can put points of two contours of one level (or two passes
// of one contour) on the same grid point, and the surfaces on either side
// would then touch there. Each such point moves a hair (a hundredth of its
// shorter edge, far below the grid step the contour was stored with) away
// from the others' sides, toward its own: from the middle of the other
// points' neighbours to the middle of its own.
void separate_touching_points(std::vector<Ring>& rings) {
  std::map<std::tuple<double, double, double>, std::vector<std::pair<std::size_t, std::size_t>>> at;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    for (std::size_t i = 0; i < rings[r].uv.size(); ++i)
      at[{rings[r].height, rings[r].uv[i][0], rings[r].uv[i][1]}].push_back({r, i});
  }
  const auto neighbour_middle = [&](std::size_t r, std::size_t i) {
    const std::vector<Point2>& uv = rings[r].uv;
    const Point2& a = uv[(i + uv.size() - 1) % uv.size()];
    const Point2& b = uv[(i + 1) % uv.size()];
    return Point2{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
  };
  for (const auto& [key, points] : at) {
    if (points.size() < 2) continue;
    std::vector<Point2> middles;
    for (const auto& [r, i] : points) middles.push_back(neighbour_middle(r, i));
    for (std::size_t k = 0; k < points.size(); ++k) {
      const auto [r, i] = points[k];
      Point2 others{0, 0};
      for (std::size_t o = 0; o < points.size(); ++o) {
        if (o == k) continue;
        others[0] += middles[o][0] / static_cast<double>(points.size() - 1);
        others[1] += middles[o][1] / static_cast<double>(points.size() - 1);
      }
      const double dx = middles[k][0] - others[0], dy = middles[k][1] - others[1];
      const double length = std::hypot(dx, dy);
      std::vector<Point2>& uv = rings[r].uv;
      const Point2 p = uv[i];
      const double shorter =
          std::sqrt(std::min(squared_distance(p, uv[(i + 1) % uv.size()]),
                             squared_distance(p, uv[(i + uv.size() - 1) % uv.size()])));
      if (!(length > 0) || !(shorter > 0)) continue;
      const double step = kTouchSeparation * shorter / length;
      uv[i] = {p[0] + dx * step, p[1] + dy * step};
    }
  }
}

// ------------------------------------------------------------------ patches

class Builder {
 public:
  Builder(const Sketch& sketch, const DecodeSettings& options, DecodeStats& stats)
      : sketch_(sketch),
        options_(options),
        stats_(stats),
        frame_(PlaneFrame::from_direction(sketch.direction)) {}

  Mesh build(const std::vector<std::vector<NodeLoop>>& node_loops) {
    double spacing = options_.ring_spacing;
    if (spacing <= 0) spacing = sketch_.original.bounding_box.diagonal() / 500.0;
    if (!(spacing > 0)) spacing = 1e-3;
    spacing_ = spacing;
    for (const SketchContour& c : sketch_.contours) {
      Ring ring;
      ring.height = sketch_.levels[c.level];
      ring.uv = ring_points(c.points, spacing, options_.max_ring_points);
      rings_.push_back(std::move(ring));
    }
    separate_touching_points(rings_);
    find_contour_crossings();
    for (Ring& ring : rings_) {
      for (const Point2& p : ring.uv)
        ring.vertices.push_back(add_vertex(frame_.lift(p[0], p[1], ring.height), false));
      for (std::size_t i = 0; i < ring.vertices.size(); ++i)
        contour_edges_.insert(
            edge_key(ring.vertices[i], ring.vertices[(i + 1) % ring.vertices.size()]));
    }
    for (const SketchArc& arc : sketch_.arcs) {
      for (std::size_t k = 0; k + 1 < arc.contours.size(); ++k) {
        const std::size_t first = mesh_.triangles.size();
        build_band(rings_[arc.contours[k]], rings_[arc.contours[k + 1]]);
        record_edges(first);
        ++stats_.tubes;
      }
    }
    for (std::size_t n = 0; n < sketch_.nodes.size(); ++n)
      build_node(sketch_.nodes[n], node_loops[n]);
    const std::vector<Vec3> unsmoothed = mesh_.positions;
    if (options_.smoothing_iterations > 0) {
      smooth_blend(mesh_, hub_, movable_, options_.smoothing_iterations);
      undo_crossing_moves(unsmoothed);
    }
    untangle(unsmoothed);
    return std::move(mesh_);
  }

 private:
  // The crossings left go to untangle_crossings, with the contours held. Two
  // triangles can cross only if one of them moved in smoothing or belongs
  // to a piece committed unchecked: a checked piece crossed nothing built
  // near it before, nor anything checked after it.
  void untangle(const std::vector<Vec3>& unsmoothed) {
    std::vector<bool> may_cross(mesh_.triangles.size(), false);
    for (const Piece& piece : pieces_) {
      if (piece.checked) continue;
      std::fill_n(may_cross.begin() + static_cast<std::ptrdiff_t>(piece.first), piece.count, true);
    }
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
      for (const VertexIndex v : mesh_.triangles[t])
        if (mesh_.positions[v] != unsmoothed[v]) may_cross[t] = true;
    }
    const UntangleStats untangled = untangle_crossings(mesh_, movable_, contour_edges_, may_cross,
                                                       kUntangleBudget, contour_crossings_);
    stats_.untangle_edits += untangled.flips + untangled.splits + untangled.moves;
  }

  // Smoothing moves free vertices after every patch was checked, and can
  // push one through a neighbour: the vertices of a moved triangle that now
  // crosses, and did not before, go back where they were built, until none
  // does. (Smoothing also undoes some crossings; those moves are kept.)
  void undo_crossing_moves(const std::vector<Vec3>& unsmoothed) {
    const std::size_t n = mesh_.triangles.size();
    std::vector<bool> may_move(n, false), crossed_before(n, false);
    for (std::size_t t = 0; t < n; ++t) {
      for (const VertexIndex v : mesh_.triangles[t])
        if (movable_[v] || hub_[v]) may_move[t] = true;
    }
    for (const std::size_t t : crossing_triangles(unsmoothed, mesh_.triangles, may_move))
      crossed_before[t] = true;
    for (int round = 0; round < kUndoRounds; ++round) {
      std::vector<bool> moved(n, false);
      for (std::size_t t = 0; t < n; ++t) {
        for (const VertexIndex v : mesh_.triangles[t])
          if (mesh_.positions[v] != unsmoothed[v]) moved[t] = true;
      }
      std::size_t undone = 0;
      for (const std::size_t t : crossing_triangles(mesh_.positions, mesh_.triangles, moved)) {
        if (crossed_before[t]) continue;
        for (const VertexIndex v : mesh_.triangles[t]) {
          if (mesh_.positions[v] != unsmoothed[v]) mesh_.positions[v] = unsmoothed[v], ++undone;
        }
      }
      stats_.unsmoothed_vertices += undone;
      if (undone == 0) break;
    }
  }

  VertexIndex add_vertex(const Vec3& p, bool movable, bool hub = false) {
    mesh_.positions.push_back(p);
    movable_.push_back(movable ? 1 : 0);
    hub_.push_back(hub ? 1 : 0);
    return static_cast<VertexIndex>(mesh_.positions.size() - 1);
  }

  // The band between two consecutive sections of an arc.
  void build_band(const Ring& lower, const Ring& upper) {
    retile_budget_ = kRetileBudget;
    std::vector<Triangle> band;
    const bool clean = tile_untangled(lower.vertices, upper.vertices, {}, band);
    add_piece(band, clean);
  }

  // Appends the band tile_band builds between rings a and b to `out`: the
  // default tiling unless it crosses itself, `out` or the surface built so
  // far near it, then the first of the other criteria and alignments that
  // does not. When none avoids them all (the surface around crosses this
  // arc where the original crosses itself) the default stays, unless it
  // crosses itself and another tiling does not: that crossing is the
  // tiling's own. True when the band appended crosses none of those.
  bool tile_untangled(const std::vector<VertexIndex>& a, const std::vector<VertexIndex>& b,
                      std::span<const Triangle> also_around, std::vector<Triangle>& out) {
    std::vector<Triangle> band;
    tile_band(mesh_.positions, a, b, band);
    std::vector<Triangle> around = triangles_near(bounding_box(mesh_.positions, band));
    around.insert(around.end(), also_around.begin(), also_around.end());
    bool clean = !patch_crosses(mesh_.positions, band, around);
    if (!clean) {
      const bool self_crossing = patch_crosses(mesh_.positions, band, {});
      if (auto other = untangled_band(a, b, around, self_crossing)) {
        band = std::move(other->band);
        ++stats_.retiled_bands;
        stats_.closed_fingers += other->closed_fingers ? 1 : 0;
        clean = other->clean;
      }
    }
    out.insert(out.end(), band.begin(), band.end());
    return clean;
  }

  // The first other tiling that crosses neither itself nor `around` (clean),
  // else with `self_clean_will_do` the first that does not cross itself.
  struct Retiled {
    std::vector<Triangle> band;
    bool clean = false;
    bool closed_fingers = false;  //!< the default tiling after zip_fingers
  };
  std::optional<Retiled> untangled_band(const std::vector<VertexIndex>& a,
                                        const std::vector<VertexIndex>& b,
                                        const std::vector<Triangle>& around,
                                        bool self_clean_will_do) {
    std::optional<Retiled> chosen;
    // Keeps `band` if it is clean (then the answer: true) or the first that
    // does not cross itself, when that will do.
    const auto consider = [&](std::vector<Triangle>& band, bool closed_fingers) {
      const bool clean = !patch_crosses(mesh_.positions, band, around);
      if (clean || (self_clean_will_do && !chosen && !patch_crosses(mesh_.positions, band, {})))
        chosen = Retiled{std::move(band), clean, closed_fingers};
      return clean;
    };
    const std::size_t m = a.size();
    for (const BandCriterion criterion :
         {BandCriterion::kArea, BandCriterion::kParameter, BandCriterion::kLength}) {
      // The alignment starts at a's first vertex, or a quarter, a half or
      // three quarters of the way round.
      for (std::size_t quarter = 0; quarter < 4; ++quarter) {
        if (criterion == BandCriterion::kArea && quarter == 0) continue;  // the default
        if (retile_budget_ == 0) return chosen;
        --retile_budget_;
        std::vector<VertexIndex> rotated = a;
        std::rotate(rotated.begin(), rotated.begin() + static_cast<std::ptrdiff_t>(quarter * m / 4),
                    rotated.end());
        std::vector<Triangle> band;
        tile_band(mesh_.positions, rotated, b, band, criterion);
        if (consider(band, false)) return chosen;
      }
    }
    // Last, the default tiling with the rings' thin fingers closed.
    if (retile_budget_ == 0) return chosen;
    if (auto zipped = zipped_band(a, b, around)) {
      --retile_budget_;
      consider(*zipped, true);
    }
    return chosen;
  }

  // How far from every point where contours cross the band's crossings
  // reach: the largest distance from one of its crossing points to the
  // nearest of those (0 for a clean band; infinite for one that crosses
  // when no contours do).
  double reach_of_crossings(const std::vector<Triangle>& band) const {
    double reach = 0;
    for (const Vec3& p : crossing_points(mesh_.positions, band)) {
      double nearest = HUGE_VAL;
      for (const Vec3& q : contour_crossings_) nearest = std::min(nearest, norm(p - q));
      reach = std::max(reach, nearest);
    }
    return reach;
  }

  // The default band between rings a and b after closing the thin fingers
  // of either (zip_fingers): those narrower than twice the rings' distance
  // apart, which a band between them can only fan (a rung also spans the
  // sides' offset along the finger). Nullopt when neither ring has one, or
  // when a rung is an edge the surface (or `beside`, built with the band)
  // already has.
  std::optional<std::vector<Triangle>> zipped_band(const std::vector<VertexIndex>& a,
                                                   const std::vector<VertexIndex>& b,
                                                   std::span<const Triangle> beside) {
    const double width = 2 * std::abs(median_height(a) - median_height(b));
    const std::optional<ZippedRing> za = zip_fingers(mesh_.positions, a, width);
    const std::vector<VertexIndex> b_back(b.rbegin(), b.rend());
    const std::optional<ZippedRing> zb = zip_fingers(mesh_.positions, b_back, width);
    if (!za && !zb) return std::nullopt;
    std::vector<Triangle> band;
    if (za) band = za->ladder;
    if (zb) band.insert(band.end(), zb->ladder.begin(), zb->ladder.end());
    // The ladders' rungs are new edges; the rings' own are shared anyway.
    std::unordered_set<std::uint64_t> own, near;
    for (const std::vector<VertexIndex>* ring : {&a, &b})
      for (std::size_t i = 0; i < ring->size(); ++i)
        own.insert(edge_key((*ring)[i], (*ring)[(i + 1) % ring->size()]));
    for (const Triangle& t : beside)
      for (int i = 0; i < 3; ++i) near.insert(edge_key(t[i], t[(i + 1) % 3]));
    for (const Triangle& t : band) {
      for (int i = 0; i < 3; ++i) {
        const std::uint64_t key = edge_key(t[i], t[(i + 1) % 3]);
        if (!own.count(key) && (edges_.count(key) || near.count(key))) return std::nullopt;
      }
    }
    std::vector<VertexIndex> upper = zb ? zb->ring : b_back;
    std::reverse(upper.begin(), upper.end());
    tile_band(mesh_.positions, za ? za->ring : a, upper, band);
    return band;
  }

  double median_height(const std::vector<VertexIndex>& ring) const {
    std::vector<double> h;
    h.reserve(ring.size());
    for (const VertexIndex v : ring) h.push_back(dot(mesh_.positions[v], frame_.d));
    std::nth_element(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(h.size() / 2), h.end());
    return h[h.size() / 2];
  }

  // Appends committed triangles and remembers their box, for triangles_near.
  // `checked`: they were found to cross nothing built near them.
  void add_piece(std::span<const Triangle> tris, bool checked = false) {
    pieces_.push_back(
        {mesh_.triangles.size(), tris.size(), bounding_box(mesh_.positions, tris), checked});
    mesh_.triangles.insert(mesh_.triangles.end(), tris.begin(), tris.end());
  }

  // The committed triangles whose boxes meet `box`: the surface a new piece
  // there could pass through. Pieces are skipped by their boxes first.
  std::vector<Triangle> triangles_near(const BoundingBox& box) const {
    std::vector<Triangle> near;
    const std::span<const Triangle> all(mesh_.triangles);
    for (const Piece& piece : pieces_) {
      if (!piece.box.overlaps(box)) continue;
      for (std::size_t t = piece.first; t < piece.first + piece.count; ++t) {
        if (bounding_box(mesh_.positions, all.subspan(t, 1)).overlaps(box)) near.push_back(all[t]);
      }
    }
    return near;
  }

  void record_edges(std::size_t first) {
    for (std::size_t t = first; t < mesh_.triangles.size(); ++t) {
      const Triangle& tri = mesh_.triangles[t];
      for (int i = 0; i < 3; ++i) edges_.insert(edge_key(tri[i], tri[(i + 1) % 3]));
    }
  }

  // The directed boundary a node patch must have along loop l: along the
  // contour when the node lies above it (the surface above is on the left).
  std::vector<VertexIndex> patch_boundary(const NodeLoop& l) const {
    std::vector<VertexIndex> v = rings_[l.contour].vertices;
    if (!l.node_above) std::reverse(v.begin(), v.end());
    return v;
  }

  // A candidate patch is accepted when it is one manifold piece of genus 0
  // whose boundary is exactly its loops, each run the way `patch_boundary`
  // says, and it shares no edge with the patches already built.
  bool acceptable(const std::vector<Triangle>& tris, const std::vector<NodeLoop>& loops,
                  VertexIndex first_new) const {
    std::unordered_map<VertexIndex, VertexIndex> local;
    Mesh patch;
    for (const Triangle& t : tris) {
      Triangle out{};
      for (int i = 0; i < 3; ++i) {
        auto [it, inserted] =
            local.try_emplace(t[i], static_cast<VertexIndex>(patch.positions.size()));
        if (inserted) patch.positions.push_back(mesh_.positions[t[i]]);
        out[i] = it->second;
      }
      patch.triangles.push_back(out);
    }
    const TopologyReport r = measure_topology(patch);
    std::size_t loop_edges = 0;
    for (const NodeLoop& l : loops) loop_edges += rings_[l.contour].vertices.size();
    if (!r.manifold || !r.consistently_oriented || r.components.size() != 1 ||
        r.boundary_loops != loops.size() || r.boundary_edges != loop_edges ||
        r.components[0].genus.value_or(-1) != 0) {
      return false;
    }
    std::unordered_set<std::uint64_t> directed;
    for (const Triangle& t : tris) {
      for (int i = 0; i < 3; ++i) {
        directed.insert((static_cast<std::uint64_t>(t[i]) << 32) | t[(i + 1) % 3]);
      }
    }
    std::unordered_set<std::uint64_t> boundary;
    for (const NodeLoop& l : loops) {
      const std::vector<VertexIndex> b = patch_boundary(l);
      for (std::size_t i = 0; i < b.size(); ++i) {
        const VertexIndex u = b[i], v = b[(i + 1) % b.size()];
        if (!directed.count((static_cast<std::uint64_t>(u) << 32) | v)) return false;
        boundary.insert(edge_key(u, v));
      }
    }
    for (const Triangle& t : tris) {
      for (int i = 0; i < 3; ++i) {
        const VertexIndex u = t[i], v = t[(i + 1) % 3];
        if (u >= first_new || v >= first_new) continue;
        const std::uint64_t key = edge_key(u, v);
        if (!boundary.count(key) && edges_.count(key)) return false;
      }
    }
    return true;
  }

  void commit(std::vector<Triangle>& tris) {
    const std::size_t first = mesh_.triangles.size();
    add_piece(tris);
    record_edges(first);
  }

  void rollback(std::size_t vertex_count) {
    mesh_.positions.resize(vertex_count);
    movable_.resize(vertex_count);
    hub_.resize(vertex_count);
  }

  // Where a patch of this node can reach: the box of its loops and its
  // representative point, grown by a tenth of its size on every side
  // (bridges and lifted interiors stay inside; smoothing moves them little).
  BoundingBox node_reach(const SketchNode& node, const std::vector<NodeLoop>& loops) const {
    BoundingBox box;
    box.extend(node.representative);
    for (const NodeLoop& l : loops)
      for (const VertexIndex v : rings_[l.contour].vertices) box.extend(mesh_.positions[v]);
    return box.grown((box.max - box.min) * 0.1);
  }

  // Tries the planar, split and merged patches in that order and commits the
  // first acceptable one; with `around`, only one that does not cross those
  // triangles.
  bool commit_first_patch(const SketchNode& node, const std::vector<NodeLoop>& loops,
                          const std::vector<Triangle>* around) {
    const VertexIndex first_new = static_cast<VertexIndex>(mesh_.positions.size());
    std::vector<Triangle> tris;
    // Without `around` any patch will do: its bands are tiled the default way.
    untangle_ = around != nullptr;
    const auto fits = [&] {
      return acceptable(tris, loops, first_new) &&
             !(around && patch_crosses(mesh_.positions, tris, *around));
    };
    if (planar_patch(node, loops, tris) && fits()) {
      commit(tris);
      ++stats_.planar_patches;
      return true;
    }
    rollback(first_new);
    tris.clear();
    // The cuts in order of rank: without `around` only the best (any cut
    // gives the right topology; the others are there to avoid crossings).
    const std::size_t choices = around ? kCutChoices : 1;
    const auto first_ranked = [&](const auto& build, std::size_t& counter) {
      for (std::size_t choice = 0; choice < choices; ++choice) {
        const bool built = build(choice);
        if (built && fits()) {
          commit(tris);
          ++counter;
          return true;
        }
        rollback(first_new);
        tris.clear();
        if (!built) break;
      }
      return false;
    };
    if (first_ranked([&](std::size_t c) { return split_patch(node, loops, c, tris); },
                     stats_.split_patches))
      return true;
    for (const bool lower : {true, false}) {
      if (first_ranked([&](std::size_t c) { return merge_patch(node, loops, lower, c, tris); },
                       stats_.merged_patches))
        return true;
    }
    return false;
  }

  // Contours of one level that cross (the original crosses itself there)
  // make every surface through them cross itself, so near where they do no
  // search for a patch that crosses nothing is worth its time.
  void find_contour_crossings() {
    std::map<std::uint32_t, std::vector<std::vector<Point2>>> by_level;
    for (std::size_t c = 0; c < rings_.size(); ++c)
      by_level[sketch_.contours[c].level].push_back(rings_[c].uv);
    for (const auto& [level, loops] : by_level) {
      const std::vector<Point2> at = loop_crossings(loops);
      for (const Point2& p : at)
        contour_crossings_.push_back(frame_.lift(p[0], p[1], sketch_.levels[level]));
      stats_.crossing_levels += at.empty() ? 0 : 1;
    }
  }

  bool near_contour_crossing(const BoundingBox& box) const {
    return std::any_of(contour_crossings_.begin(), contour_crossings_.end(),
                       [&](const Vec3& p) { return box.contains(p); });
  }

  // For a node whose every patch crossed the surface around it before
  // blending, which undoes many such crossings, and untangling more. The
  // candidates (the planar patch, and the first kFallbackChoices ranked cuts
  // at any cost of the split and of the merges from either side) are each
  // smoothed with `around` alone; the best-ranked, then the
  // kFallbackUntangled others that cross least then, are also untangled,
  // in that order, and the first that crosses nothing is committed. When
  // none does, nothing is: the best-ranked patch keeps the shape.
  bool commit_clean_after_blending(const SketchNode& node, const std::vector<NodeLoop>& loops,
                                   const std::vector<Triangle>& around) {
    const VertexIndex first_new = static_cast<VertexIndex>(mesh_.positions.size());
    std::vector<Triangle> tris;
    enum class Kind { kPlanar, kSplit, kMergeLower, kMergeUpper };
    const auto build = [&](Kind kind, std::size_t choice) {
      tris.clear();
      switch (kind) {
        case Kind::kPlanar:
          return choice == 0 && planar_patch(node, loops, tris);
        case Kind::kSplit:
          return split_patch(node, loops, choice, tris);
        default:
          return merge_patch(node, loops, kind == Kind::kMergeLower, choice, tris);
      }
    };
    const auto commit_candidate = [&](Kind kind) {
      commit(tris);
      ++(kind == Kind::kPlanar  ? stats_.planar_patches
         : kind == Kind::kSplit ? stats_.split_patches
                                : stats_.merged_patches);
      ++stats_.blended_choices;
      cut_slack_ = kCutSlack;
      return true;
    };
    struct Candidate {
      Kind kind = Kind::kPlanar;
      std::size_t choice = 0, crossing = 0;
    };
    std::vector<Candidate> candidates;
    untangle_ = false;
    cut_slack_ = HUGE_VAL;
    for (const Kind kind : {Kind::kPlanar, Kind::kSplit, Kind::kMergeLower, Kind::kMergeUpper}) {
      for (std::size_t choice = 0; choice < kFallbackChoices; ++choice) {
        const bool built = build(kind, choice);
        if (built && acceptable(tris, loops, first_new)) {
          // The best-ranked is untangled at once; after it, one already
          // clean once smoothed is the first that would be committed.
          const bool first = candidates.empty();
          const Blended blended =
              blend_alone(tris, first_new, around, first ? kFallbackUntangleBudget : 0);
          if (blended.untangled == 0) return commit_candidate(kind);
          if (!first) candidates.push_back({kind, choice, blended.smoothed});
        }
        rollback(first_new);
        if (!built) break;
      }
    }
    // The others that cross least once smoothed, untangled in that order.
    std::stable_sort(
        candidates.begin(), candidates.end(),
        [](const Candidate& a, const Candidate& b) { return a.crossing < b.crossing; });
    candidates.resize(std::min(candidates.size(), kFallbackUntangled));
    for (const Candidate& c : candidates) {
      build(c.kind, c.choice);
      if (blend_alone(tris, first_new, around, kFallbackUntangleBudget).untangled == 0)
        return commit_candidate(c.kind);
      rollback(first_new);
    }
    cut_slack_ = kCutSlack;
    return false;
  }

  // How many triangles cross once the candidate patch `tris` (its own
  // vertices from first_new on) and `around` alone are smoothed as the whole
  // surface is (smooth_blend), and then untangled with `budget` edits. Its free vertices have
  // no neighbours outside it, so only the surface around moves differently
  // in the end.
  struct Blended {
    std::size_t smoothed = 0, untangled = 0;
  };
  Blended blend_alone(const std::vector<Triangle>& tris, VertexIndex first_new,
                      const std::vector<Triangle>& around, std::size_t budget) {
    Mesh local;
    std::vector<std::uint8_t> movable, hub;
    std::unordered_map<VertexIndex, VertexIndex> local_of;
    std::vector<VertexIndex> global_of;
    const auto add = [&](const Triangle& t) {
      Triangle mapped{};
      for (int i = 0; i < 3; ++i) {
        auto [it, inserted] =
            local_of.try_emplace(t[i], static_cast<VertexIndex>(global_of.size()));
        if (inserted) {
          global_of.push_back(t[i]);
          local.positions.push_back(mesh_.positions[t[i]]);
          const bool own = t[i] >= first_new;
          movable.push_back(own ? movable_[t[i]] : 0);
          hub.push_back(own ? hub_[t[i]] : 0);
        }
        mapped[i] = it->second;
      }
      local.triangles.push_back(mapped);
    };
    for (const Triangle& t : tris) add(t);
    for (const Triangle& t : around) add(t);
    smooth_blend(local, hub, movable, options_.smoothing_iterations);
    std::vector<bool> own(local.triangles.size(), false);
    std::fill_n(own.begin(), static_cast<std::ptrdiff_t>(tris.size()), true);
    if (budget == 0) {
      const std::size_t crossing = crossing_triangles(local.positions, local.triangles, own).size();
      return {crossing, crossing};
    }
    std::unordered_set<std::uint64_t> held;
    for (const Triangle& t : local.triangles) {
      for (int i = 0; i < 3; ++i) {
        const VertexIndex a = t[i], b = t[(i + 1) % 3];
        if (contour_edges_.count(edge_key(global_of[a], global_of[b]))) held.insert(edge_key(a, b));
      }
    }
    const UntangleStats untangled = untangle_crossings(local, movable, held, own, budget);
    return {untangled.crossing_before, untangled.crossing_after};
  }

  void build_node(const SketchNode& node, const std::vector<NodeLoop>& loops) {
    retile_budget_ = kRetileBudget;
    // A patch that cuts its own bands makes the surface self-intersect; a later
    // kind that does not is preferred, and failing that the first acceptable.
    const BoundingBox reach = node_reach(node, loops);
    const std::vector<Triangle> around = triangles_near(reach);
    if (commit_first_patch(node, loops, &around)) {
      // It crosses nothing it can reach; it was tested against everything
      // built there only if it stays inside.
      Piece& patch = pieces_.back();
      patch.checked = reach.contains(patch.box);
      return;
    }
    const bool hopeless = near_contour_crossing(reach);
    stats_.unsearched_nodes += hopeless ? 1 : 0;
    if (!hopeless && commit_clean_after_blending(node, loops, around)) return;
    // Beside crossing contours, bands are judged by where they cross (split()).
    beside_crossings_ = hopeless;
    const bool committed = commit_first_patch(node, loops, nullptr);
    beside_crossings_ = false;
    if (committed) return;
    std::vector<Triangle> tris;
    if (loops.size() == 1) {
      fan_cap(node, loops[0], tris);
      ++stats_.fan_caps;
    } else {
      hub_patch(node, loops, tris);
      ++stats_.hub_patches;
    }
    // Both fallbacks are correct by construction; acceptable() would only
    // fail on a bug, which the final topology check then reports.
    commit(tris);
  }

  // Constrained Delaunay triangulation of the plane region the loops bound,
  // its interior points lifted: toward the representative point when all
  // loops lie on one level (caps, annuli), else blended between the levels.
  bool planar_patch(const SketchNode& node, const std::vector<NodeLoop>& loops,
                    std::vector<Triangle>& tris) {
    std::vector<std::vector<Point2>> uv;
    std::vector<VertexIndex> index;
    std::size_t total = 0;
    bool one_level = true;
    for (const NodeLoop& l : loops) {
      uv.push_back(rings_[l.contour].uv);
      index.insert(index.end(), rings_[l.contour].vertices.begin(),
                   rings_[l.contour].vertices.end());
      total += uv.back().size();
      one_level = one_level && rings_[l.contour].height == rings_[loops[0].contour].height;
    }
    const std::size_t max_steiner = std::min<std::size_t>(4 * total, 20000);
    // The other side of a thin plate cut by one level has these loops too.
    const auto taken = [&](std::uint32_t a, std::uint32_t b) {
      return edges_.count(edge_key(index[a], index[b])) != 0;
    };
    const auto domain = triangulate_domain(uv, 1.5 * mean_edge(uv), max_steiner, taken);
    if (!domain || domain->triangles.empty()) return false;

    const double rep_height = dot(node.representative, sketch_.direction);
    double clearance_max = 0;
    const std::size_t b = loops.size();
    for (std::size_t k = 0; k < domain->steiner.size(); ++k) {
      double nearest = HUGE_VAL;
      for (std::size_t l = 0; l < b; ++l)
        nearest = std::min(nearest, domain->loop_distance[k * b + l]);
      clearance_max = std::max(clearance_max, nearest);
    }
    for (std::size_t k = 0; k < domain->steiner.size(); ++k) {
      double nearest = HUGE_VAL, weight = 0, blended = 0;
      for (std::size_t l = 0; l < b; ++l) {
        const double d = std::max(domain->loop_distance[k * b + l], 1e-300);
        nearest = std::min(nearest, d);
        weight += 1.0 / (d * d);
        blended += rings_[loops[l].contour].height / (d * d);
      }
      double height = blended / weight;
      if (one_level) {
        const double t = std::min(1.0, nearest / std::max(clearance_max, 1e-300));
        height = rings_[loops[0].contour].height +
                 (rep_height - rings_[loops[0].contour].height) * std::sqrt(1 - (1 - t) * (1 - t));
      }
      const Point2& p = domain->steiner[k];
      index.push_back(add_vertex(frame_.lift(p[0], p[1], height), true));
    }
    bool has_forward = false;
    const VertexIndex r0 = index[0], r1 = index[1];
    for (const auto& t : domain->triangles) {
      Triangle tri{index[t[0]], index[t[1]], index[t[2]]};
      for (int i = 0; i < 3; ++i) has_forward |= tri[i] == r0 && tri[(i + 1) % 3] == r1;
      tris.push_back(tri);
    }
    // Counter-clockwise seen from above runs the first loop forward exactly
    // when the triangle on its left is in the region.
    if (has_forward != loops[0].node_above) {
      for (Triangle& t : tris) std::swap(t[1], t[2]);
    }
    return true;
  }

  // A saddle with one loop S on one side and k >= 2 on the other: S is cut
  // in two by a bridge of new vertices across a line that separates the k
  // partners into two groups, and each half is handled with its group the
  // same way until each half has one partner, to which it is tiled (the
  // branching of DESIGN "Reconstruction": pairs of pants whose seams are the
  // bridges). The first bridge passes through the saddle point.
  bool split_patch(const SketchNode& node, const std::vector<NodeLoop>& loops, std::size_t choice,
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
    const Ring& ring = rings_[single->contour];
    const Point2 saddle{frame_.to_u(node.representative), frame_.to_v(node.representative)};
    return split(ring.vertices, ring.uv, partners, single_is_lower, &saddle, node.representative,
                 choice, tris);
  }

  // A node with several loops on both sides (a macro-node, e.g. a small
  // branch leaving and another joining a tube within one slab): the loops
  // on one side are joined into one ring by corridors (a narrow strip
  // between the nearest points of two loops), which is then split for the
  // loops on the other side as a saddle's single loop is.
  bool merge_patch(const SketchNode& node, const std::vector<NodeLoop>& loops, bool merge_lower,
                   std::size_t choice, std::vector<Triangle>& tris) {
    std::vector<NodeLoop> merged, partners;
    for (const NodeLoop& l : loops) (l.node_above == merge_lower ? merged : partners).push_back(l);
    if (merged.size() < 2 || partners.empty()) return false;
    std::vector<VertexIndex> ring = rings_[merged[0].contour].vertices;
    std::vector<Point2> uv = rings_[merged[0].contour].uv;
    std::vector<bool> joined(merged.size(), false);
    joined[0] = true;
    for (std::size_t round = 1; round < merged.size(); ++round) {
      // The loop nearest the ring so far, and where they are nearest.
      std::size_t next = 0, at_ring = 0, at_loop = 0;
      double nearest = HUGE_VAL;
      for (std::size_t k = 0; k < merged.size(); ++k) {
        if (joined[k]) continue;
        const std::vector<Point2>& other = rings_[merged[k].contour].uv;
        for (std::size_t i = 0; i < uv.size(); ++i) {
          for (std::size_t j = 0; j < other.size(); ++j) {
            const double d = squared_distance(uv[i], other[j]);
            if (d < nearest) nearest = d, next = k, at_ring = i, at_loop = j;
          }
        }
      }
      joined[next] = true;
      // The corridor replaces the ring's edge (i, i + 1) and the loop's edge
      // (j - 1, j): two rails of new vertices, i to j and i + 1 to j - 1,
      // with a ladder of triangles between them, so every vertex of the
      // joined ring is distinct and its tiling stays manifold.
      const Ring& loop = rings_[merged[next].contour];
      const std::size_t m = ring.size(), n = loop.vertices.size();
      const std::size_t i = at_ring, i1 = (at_ring + 1) % m, j = at_loop,
                        j0 = (at_loop + n - 1) % n;
      const double edge = std::max(loop_length(loop.uv) / static_cast<double>(n), 1e-300);
      const Vec3 ri = mesh_.positions[ring[i]], ri1 = mesh_.positions[ring[i1]];
      const Vec3 lj = mesh_.positions[loop.vertices[j]], lj0 = mesh_.positions[loop.vertices[j0]];
      const int count = std::clamp(static_cast<int>(std::lround(norm(lj - ri) / edge)) - 1, 1, 64);
      std::vector<VertexIndex> rail, back;  // ring[i] -> loop[j]; ring[i + 1] -> loop[j - 1]
      std::vector<Point2> rail_uv, back_uv;
      for (int k = 1; k <= count; ++k) {
        const double t = static_cast<double>(k) / (count + 1);
        const Vec3 x = ri + (lj - ri) * t, y = ri1 + (lj0 - ri1) * t;
        rail.push_back(add_vertex(x, true));
        rail_uv.push_back({frame_.to_u(x), frame_.to_v(x)});
        back.push_back(add_vertex(y, true));
        back_uv.push_back({frame_.to_u(y), frame_.to_v(y)});
      }
      std::vector<VertexIndex> left{ring[i]}, right{ring[i1]};
      left.insert(left.end(), rail.begin(), rail.end());
      left.push_back(loop.vertices[j]);
      right.insert(right.end(), back.begin(), back.end());
      right.push_back(loop.vertices[j0]);
      for (std::size_t t = 0; t + 1 < left.size(); ++t) {
        // Wound so the ring's edge runs forward when the node lies above it.
        Triangle first{left[t], right[t], right[t + 1]}, second{left[t], right[t + 1], left[t + 1]};
        if (!merge_lower) std::swap(first[1], first[2]), std::swap(second[1], second[2]);
        tris.push_back(first);
        tris.push_back(second);
      }
      std::vector<VertexIndex> joined_ring;
      std::vector<Point2> joined_uv;
      for (std::size_t t = 0; t < m; ++t) {
        joined_ring.push_back(ring[(i1 + t) % m]);
        joined_uv.push_back(uv[(i1 + t) % m]);
      }
      joined_ring.insert(joined_ring.end(), rail.begin(), rail.end());
      joined_uv.insert(joined_uv.end(), rail_uv.begin(), rail_uv.end());
      for (std::size_t t = 0; t < n; ++t) {
        joined_ring.push_back(loop.vertices[(j + t) % n]);
        joined_uv.push_back(loop.uv[(j + t) % n]);
      }
      joined_ring.insert(joined_ring.end(), back.rbegin(), back.rend());
      joined_uv.insert(joined_uv.end(), back_uv.rbegin(), back_uv.rend());
      ring = std::move(joined_ring);
      uv = std::move(joined_uv);
    }
    const Point2 saddle{frame_.to_u(node.representative), frame_.to_v(node.representative)};
    return split(ring, uv, partners, merge_lower, &saddle, node.representative, choice, tris);
  }

  Point2 centroid(const NodeLoop& l) const {
    Point2 c{0, 0};
    for (const Point2& q : rings_[l.contour].uv) c[0] += q[0], c[1] += q[1];
    const double n = static_cast<double>(rings_[l.contour].uv.size());
    return {c[0] / n, c[1] / n};
  }

  //! A way to cut a loop in two for a split: the bridge from vertex p to q,
  //! and the partners of the halves q..p and p..q.
  struct RankedCut {
    double cost;
    std::size_t p, q;
    std::vector<Vec3> bridge;
    std::vector<NodeLoop> low, high;
  };

  // The candidate cuts of a loop for `partners`, best first.
  std::vector<RankedCut> rank_cuts(const std::vector<VertexIndex>& vertices,
                                   const std::vector<Point2>& uv,
                                   const std::vector<NodeLoop>& partners, const Point2* through,
                                   const Vec3& rep) const {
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
    const double height = dot(rep, frame_.d);
    // The candidate cuts ranked by how close their halves and groups lie to
    // each other (both ways, so neither group is left a sliver of the loop).
    std::vector<RankedCut> ranked;
    for (const std::uint32_t mask : groupings) {
      std::vector<NodeLoop> group_low, group_high;
      for (std::size_t i = 0; i < k; ++i)
        (mask >> i & 1 ? group_high : group_low).push_back(partners[i]);
      const std::vector<Point2> low_uv = group_points(group_low),
                                high_uv = group_points(group_high);
      // The bridge should cross where the surface pinches: at the saddle
      // point when the sketch gives it, else halfway between the groups'
      // nearest points.
      const Point2 pinch = through && k == 2 ? *through : midway(low_uv, high_uv);
      std::vector<std::pair<std::size_t, std::size_t>> cuts = cut_candidates(uv, low_uv, high_uv);
      cuts.push_back(closest_approach(uv, pinch));
      for (const auto& [i, j] : cuts) {
        if (i == j) continue;
        std::vector<Vec3> path = bridge_path(mesh_.positions[vertices[i]],
                                             mesh_.positions[vertices[j]], pinch, height, edge);
        std::vector<Point2> path_uv;
        for (const Vec3& x : path) path_uv.push_back({frame_.to_u(x), frame_.to_v(x)});
        const auto [u1, u2] = halves(uv, path_uv, i, j);
        const double kept = nearest_sum(u1, low_uv) + nearest_sum(low_uv, u1) +
                            nearest_sum(u2, high_uv) + nearest_sum(high_uv, u2);
        const double exchanged = nearest_sum(u1, high_uv) + nearest_sum(high_uv, u1) +
                                 nearest_sum(u2, low_uv) + nearest_sum(low_uv, u2);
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

  // `choice` ranks the first cut: 0 takes the best, k the k-th best, and
  // false is returned when there are not that many.
  bool split(const std::vector<VertexIndex>& vertices, const std::vector<Point2>& uv,
             std::vector<NodeLoop> partners, bool single_is_lower, const Point2* through,
             const Vec3& rep, std::size_t choice, std::vector<Triangle>& tris) {
    if (partners.size() == 1) {
      if (choice > 0) return false;
      const auto& other = rings_[partners[0].contour].vertices;
      const std::vector<VertexIndex>& lower = single_is_lower ? vertices : other;
      const std::vector<VertexIndex>& upper = single_is_lower ? other : vertices;
      if (untangle_) {
        const std::vector<Triangle> so_far = tris;
        tile_untangled(lower, upper, so_far, tris);
      } else {
        std::vector<Triangle> band;
        tile_band(mesh_.positions, lower, upper, band);
        // Any band will do here, but not one that folds a thin finger of a
        // ring over itself when closing the finger does not cross; beside
        // crossing contours, where every band may cross, when closing it
        // keeps the crossings nearer them.
        if (patch_crosses(mesh_.positions, band, {})) {
          if (auto zipped = zipped_band(lower, upper, tris);
              zipped && (beside_crossings_ ? reach_of_crossings(*zipped) < reach_of_crossings(band)
                                           : !patch_crosses(mesh_.positions, *zipped, {}))) {
            band = std::move(*zipped);
            ++stats_.closed_fingers;
          }
        }
        tris.insert(tris.end(), band.begin(), band.end());
      }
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
    // that, avoiding a crossing costs more shape than it saves (unless no
    // cut within it would be clean once blended: commit_clean_after_blending).
    if (choice >= ranked->size() || (*ranked)[choice].cost > cut_slack_ * ranked->front().cost)
      return false;
    const RankedCut& cut = (*ranked)[choice];
    const std::size_t p = cut.p, q = cut.q;
    std::vector<VertexIndex> bridge;  // from p's end to q's end
    std::vector<Point2> bridge_uv;
    for (const Vec3& x : cut.bridge) {
      bridge.push_back(add_vertex(x, true));
      bridge_uv.push_back({frame_.to_u(x), frame_.to_v(x)});
    }
    const auto [r1, r2] = halves(vertices, bridge, p, q);
    const auto [u1, u2] = halves(uv, bridge_uv, p, q);
    return split(r1, u1, cut.low, single_is_lower, nullptr, rep, 0, tris) &&
           split(r2, u2, cut.high, single_is_lower, nullptr, rep, 0, tris);
  }

  // The points of a bridge from `from` to `to` (both excluded), about `edge`
  // apart, rising to `height`: through `pinch` unless that is a detour, else
  // straight across.
  std::vector<Vec3> bridge_path(const Vec3& from, const Vec3& to, const Point2& pinch,
                                double height, double edge) const {
    const Point2 a{frame_.to_u(from), frame_.to_v(from)}, b{frame_.to_u(to), frame_.to_v(to)};
    const double direct = std::hypot(b[0] - a[0], b[1] - a[1]);
    const double detour =
        std::hypot(pinch[0] - a[0], pinch[1] - a[1]) + std::hypot(b[0] - pinch[0], b[1] - pinch[1]);
    const Point2 via =
        detour <= 1.5 * direct ? pinch : Point2{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
    const Vec3 mid = frame_.lift(via[0], via[1], height);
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

  std::vector<Point2> group_points(const std::vector<NodeLoop>& group) const {
    std::vector<Point2> points;
    for (const NodeLoop& l : group) {
      points.insert(points.end(), rings_[l.contour].uv.begin(), rings_[l.contour].uv.end());
    }
    return points;
  }

  static double mean_edge(const std::vector<std::vector<Point2>>& loops) {
    double length = 0;
    std::size_t count = 0;
    for (const auto& l : loops) length += loop_length(l), count += l.size();
    return count ? length / static_cast<double>(count) : 0.0;
  }

  void fan_cap(const SketchNode& node, const NodeLoop& loop, std::vector<Triangle>& tris) {
    const VertexIndex apex = add_vertex(node.representative, false);
    const std::vector<VertexIndex> b = patch_boundary(loop);
    for (std::size_t i = 0; i < b.size(); ++i) tris.push_back({b[i], b[(i + 1) % b.size()], apex});
  }

  // A genus-0 patch with loops.size() boundaries that never fails: a planar
  // grid of 3 x (2h + 1) cells around the representative point with h =
  // b - 1 single-cell holes, whose outer boundary and holes are joined to the
  // loops by tubes. The hub's vertices are smoothed into place afterwards.
  void hub_patch(const SketchNode& node, const std::vector<NodeLoop>& loops,
                 std::vector<Triangle>& tris) {
    const std::size_t h = loops.size() - 1;
    const std::size_t w = 2 * h + 1;  // cells along x; 3 along y
    const Vec3 center = node.representative;
    double radius = 0;
    for (const NodeLoop& l : loops) radius += loop_length(rings_[l.contour].uv) / (2 * kPi);
    radius = std::max(0.25 * radius / static_cast<double>(loops.size()), 1e-12);
    const auto grid = [&](std::size_t x, std::size_t y) {
      return first_grid_ + static_cast<VertexIndex>(y * (w + 1) + x);
    };
    first_grid_ = static_cast<VertexIndex>(mesh_.positions.size());
    for (std::size_t y = 0; y <= 3; ++y) {
      for (std::size_t x = 0; x <= w; ++x) {
        const double a = (static_cast<double>(x) / static_cast<double>(w) - 0.5) * 2 * radius;
        const double b = (static_cast<double>(y) / 3.0 - 0.5) * 2 * radius;
        add_vertex(center + frame_.u * a + frame_.v * b, true, true);
      }
    }
    for (std::size_t y = 0; y < 3; ++y) {
      for (std::size_t x = 0; x < w; ++x) {
        if (y == 1 && x % 2 == 1) continue;  // a hole
        tris.push_back({grid(x, y), grid(x + 1, y), grid(x + 1, y + 1)});
        tris.push_back({grid(x, y), grid(x + 1, y + 1), grid(x, y + 1)});
      }
    }
    // Boundary cycles of the hub, each with the hub on its left.
    std::vector<std::vector<VertexIndex>> cycles;
    std::vector<VertexIndex> outer;
    for (std::size_t x = 0; x < w; ++x) outer.push_back(grid(x, 0));
    for (std::size_t y = 0; y < 3; ++y) outer.push_back(grid(w, y));
    for (std::size_t x = w; x > 0; --x) outer.push_back(grid(x, 3));
    for (std::size_t y = 3; y > 0; --y) outer.push_back(grid(0, y));
    cycles.push_back(outer);
    for (std::size_t t = 0; t < h; ++t) {
      const std::size_t x = 2 * t + 1;
      cycles.push_back({grid(x + 1, 1), grid(x, 1), grid(x, 2), grid(x + 1, 2)});
    }
    // The longest loop takes the outer boundary, the others the holes. Each
    // hub cycle is laid on its loop (evenly by arc length, a tenth of the way
    // to the representative point) so the joining tubes are short; only the
    // grid's interior moves when smoothed. By arc length, not by snapping to
    // every few loop vertices: a loop with fewer vertices than its cycle
    // would put two cycle vertices on one point, and their tube triangles
    // would cross.
    std::vector<std::size_t> order(loops.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    const auto longest =
        std::max_element(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
          return loop_length(rings_[loops[x].contour].uv) <
                 loop_length(rings_[loops[y].contour].uv);
        });
    std::iter_swap(order.begin(), longest);
    for (std::size_t c = 0; c < cycles.size(); ++c) {
      const NodeLoop& loop = loops[order[c]];
      const Ring& ring = rings_[loop.contour];
      std::vector<VertexIndex> cycle = cycles[c];
      const std::size_t count = cycle.size();
      for (std::size_t t = 0; t < count; ++t) {
        // Along the loop when the node is above it, against it otherwise, so
        // the band below runs the way both rings are laid.
        const std::size_t step = loop.node_above ? t : (count - t) % count;
        const Vec3 on_loop =
            point_along(ring.vertices, static_cast<double>(step) / static_cast<double>(count));
        mesh_.positions[cycle[t]] = on_loop + (center - on_loop) * 0.1;
        movable_[cycle[t]] = 0;
        hub_[cycle[t]] = 0;
      }
      if (loop.node_above) {
        tile_band(mesh_.positions, ring.vertices, cycle, tris);
      } else {
        std::reverse(cycle.begin(), cycle.end());
        tile_band(mesh_.positions, cycle, ring.vertices, tris);
      }
    }
  }

  // The point `fraction` (in [0, 1)) of the way round the closed polyline
  // through `loop`'s vertices, by length, from its first vertex.
  Vec3 point_along(const std::vector<VertexIndex>& loop, double fraction) const {
    const std::size_t n = loop.size();
    double length = 0;
    for (std::size_t i = 0; i < n; ++i)
      length += norm(mesh_.positions[loop[(i + 1) % n]] - mesh_.positions[loop[i]]);
    double left = fraction * length;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& a = mesh_.positions[loop[i]];
      const Vec3& b = mesh_.positions[loop[(i + 1) % n]];
      const double edge = norm(b - a);
      if (left < edge) return a + (b - a) * (left / edge);
      left -= edge;
    }
    return mesh_.positions[loop.front()];
  }

  const Sketch& sketch_;
  const DecodeSettings& options_;
  DecodeStats& stats_;
  PlaneFrame frame_;
  double spacing_ = 0;
  Mesh mesh_;
  std::vector<std::uint8_t> movable_, hub_;
  std::vector<Ring> rings_;
  std::unordered_set<std::uint64_t> edges_;
  //! Committed triangle ranges and their boxes (bands, node patches).
  struct Piece {
    std::size_t first = 0, count = 0;
    BoundingBox box;
    bool checked = false;  //!< found to cross nothing that was built near it
  };
  std::vector<Piece> pieces_;
  //! The ranked first cuts of the node patch being built, and what they cut.
  std::vector<RankedCut> top_cuts_;
  std::vector<std::size_t> top_cuts_key_;
  bool untangle_ = true;           //!< whether split patches tile their bands crossing-aware
  bool beside_crossings_ = false;  //!< whether the node is beside crossing contours
  double cut_slack_ = kCutSlack;   //!< how much costlier than the best a first cut may be
  std::unordered_set<std::uint64_t> contour_edges_;  //!< the rings' edges, held in untangling
  std::vector<Vec3> contour_crossings_;              //!< where contours of one level cross, lifted
  std::size_t retile_budget_ = 0;  //!< other tilings the current band or node may still try
  VertexIndex first_grid_ = 0;
};

}  // namespace

Expected<Mesh> reconstruct_surface(const Sketch& sketch, const DecodeSettings& options,
                                   DecodeStats* stats) {
  ERGC_RETURN_IF_ERROR(validate_sketch(sketch));
  DecodeStats local;
  Builder builder(sketch, options, stats ? *stats : local);
  return builder.build(node_loops_of(sketch));
}

Expected<Mesh> decode_surface(const Sketch& sketch, const DecodeSettings& options,
                              DecodeStats* stats, TopologyCheck* check) {
  auto mesh = reconstruct_surface(sketch, options, stats);
  if (!mesh) return mesh.status();
  TopologyCheck local = check_topology(*mesh, sketch.original);
  const bool ok = local.ok;
  std::string message = local.message;
  if (check) *check = std::move(local);
  if (!ok) return topology_error(message);
  return mesh;
}

}  // namespace ergc::decoder
