#include "decoder/untangle.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>

#include "decoder/box_index.h"
#include "decoder/patch_crossing.h"

namespace ergc::decoder {
namespace {

// Rounds of finding the crossing triangles and trying edits on each.
constexpr int kRounds = 8;
// How far off its edge a split vertex is tried, in lengths of the shortest
// side of the edge's quad.
constexpr double kSplitReach = 0.25;

bool has(const Triangle& t, VertexIndex v) { return t[0] == v || t[1] == v || t[2] == v; }

Vec3 unit(const Vec3& v) {
  const double n = norm(v);
  return n > 0 ? v * (1.0 / n) : Vec3{};
}

class Untangler {
 public:
  Untangler(Mesh& mesh, std::vector<std::uint8_t>& movable,
            const std::unordered_set<std::uint64_t>& held, const std::vector<bool>& may_cross,
            std::size_t budget, std::span<const Vec3> unavoidable, bool all_or_nothing,
            bool count_after)
      : mesh_(mesh),
        movable_(movable),
        held_(held),
        may_cross_(may_cross),
        budget_(budget),
        unavoidable_(unavoidable),
        all_or_nothing_(all_or_nothing),
        count_after_(count_after) {}

  UntangleStats run() {
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) boxes_.push_back(box(t));
    index_.build(boxes_);
    const std::vector<std::pair<std::size_t, std::size_t>> pairs =
        crossing_pairs(mesh_.positions, mesh_.triangles, may_cross_);
    std::unordered_set<std::size_t> crossing;
    for (const auto& [i, k] : pairs) crossing.insert({i, k});
    stats_.crossing_before = stats_.crossing_after = crossing.size();
    if (pairs.empty()) return stats_;
    // Each tangle on its own, smallest first: one that cannot be undone
    // (the original crosses itself there) then neither takes back the
    // edits that undid another nor spends the budget before it.
    for (const BoundingBox& tangle : tangles(pairs)) {
      if (budget_ == 0) break;
      const auto holds = [&](const Vec3& p) { return tangle.contains(p); };
      if (std::none_of(unavoidable_.begin(), unavoidable_.end(), holds) && !untangle(tangle) &&
          all_or_nothing_) {
        break;
      }
    }
    if (count_after_) stats_.crossing_after = all_crossing().size();
    return stats_;
  }

 private:
  std::vector<std::size_t> all_crossing() const {
    return crossing_triangles(mesh_.positions, mesh_.triangles, may_cross_);
  }

  // The boxes of the groups of crossing triangles that cross one another or
  // share a corner (every crossing pair is in one group), fewest triangles
  // first. Boxes alone would chain far-apart crossings along a long thin
  // part into one tangle, which one unavoidable crossing then spoils.
  std::vector<BoundingBox> tangles(
      const std::vector<std::pair<std::size_t, std::size_t>>& pairs) const {
    std::unordered_map<std::size_t, std::size_t> parent;
    const auto root = [&](std::size_t t) {
      parent.try_emplace(t, t);
      while (parent[t] != t) t = parent[t] = parent[parent[t]];
      return t;
    };
    const auto join = [&](std::size_t a, std::size_t b) { parent[root(a)] = root(b); };
    std::unordered_map<VertexIndex, std::size_t> at_corner;
    for (const auto& [i, k] : pairs) {
      join(i, k);
      for (const std::size_t t : {i, k}) {
        for (const VertexIndex v : mesh_.triangles[t]) {
          const auto [it, fresh] = at_corner.try_emplace(v, t);
          if (!fresh) join(it->second, t);
        }
      }
    }
    std::map<std::size_t, std::pair<std::size_t, BoundingBox>> groups;  // root: size, box
    for (const auto& entry : parent) {
      auto& [size, box] = groups[root(entry.first)];
      ++size;
      box.cover(boxes_[entry.first]);
    }
    std::vector<std::pair<std::size_t, BoundingBox>> order;
    for (const auto& entry : groups) order.push_back(entry.second);
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<BoundingBox> out;
    for (const auto& entry : order) out.push_back(entry.second);
    return out;
  }

  // The triangles that cross in `tangle` (pairs with a triangle that may
  // cross), and how many cross near it: within half its size around.
  struct Crossing {
    std::vector<std::size_t> inside;
    std::size_t near = 0;
  };
  Crossing crossing_in(const BoundingBox& tangle) const {
    const BoundingBox near = tangle.grown((tangle.max - tangle.min) * 0.5);
    const std::vector<std::size_t> index = index_.meeting(near, boxes_);
    std::vector<Triangle> tris;
    std::vector<bool> subject;
    std::vector<BoundingBox> boxes;
    for (const std::size_t t : index) {
      tris.push_back(mesh_.triangles[t]);
      subject.push_back(may_cross_[t]);
      boxes.push_back(boxes_[t]);
    }
    Crossing out;
    for (const std::size_t k : crossing_triangles(mesh_.positions, tris, subject, boxes)) {
      ++out.near;
      if (boxes_[index[k]].overlaps(tangle)) out.inside.push_back(index[k]);
    }
    return out;
  }

  // Rounds of edits on the triangles crossing in `tangle`, kept only when
  // they take out all of its crossings and make none near it: edits that
  // merely lessen one that cannot be undone (the original crosses itself
  // there) would bend the shape for nothing. Every kept edit lowers the
  // crossing near it, but a split counts its halves as one triangle, so a
  // round can leave more triangles crossing, to be untangled by the next;
  // one that leaves more than the fewest so far ends the rounds. True when
  // the tangle is undone.
  bool untangle(const BoundingBox& tangle) {
    const Crossing before = crossing_in(tangle);
    const Snapshot built = snapshot();
    Crossing now = before;
    std::size_t fewest = now.inside.size();
    for (int round = 0; round < kRounds && !now.inside.empty() && budget_ > 0; ++round) {
      bool edited = false;
      for (const std::size_t t : now.inside) {
        if (budget_ == 0) break;
        if (repair(t)) edited = true;
      }
      if (!edited) break;
      now = crossing_in(tangle);
      if (now.inside.size() > fewest) break;
      fewest = now.inside.size();
    }
    if (!now.inside.empty() || now.near + before.inside.size() > before.near) {
      restore(built);
      return false;
    }
    return true;
  }

  // What a tangle's rounds change, to go back to the surface as built.
  struct Snapshot {
    Mesh mesh;
    std::size_t vertices = 0;
    std::vector<BoundingBox> boxes;
    std::vector<bool> may_cross;
    UntangleStats stats;
  };
  Snapshot snapshot() const { return {mesh_, movable_.size(), boxes_, may_cross_, stats_}; }
  void restore(const Snapshot& s) {
    mesh_ = s.mesh;
    movable_.resize(s.vertices);
    boxes_ = s.boxes;
    may_cross_ = s.may_cross;
    stats_ = s.stats;
  }

  // Kept edits make their triangles ones that may cross.
  bool kept(const std::vector<std::size_t>& edited, std::size_t& counter) {
    for (const std::size_t t : edited) may_cross_[t] = true;
    ++counter;
    return true;
  }

  BoundingBox box(std::size_t t) const {
    return bounding_box(mesh_.positions, std::span<const Triangle>(&mesh_.triangles[t], 1));
  }

  Vec3 normal(const Triangle& t) const {
    const std::vector<Vec3>& p = mesh_.positions;
    return cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
  }

  // The triangles an edit of t can touch or move into: those whose boxes
  // meet the box of t's corner ring (every triangle at a corner of t meets
  // t's box), grown as far as a vertex splitting one of t's edges moves.
  void gather(std::size_t t) {
    const Triangle& tri = mesh_.triangles[t];
    BoundingBox around = boxes_[t];
    for (const std::size_t s : index_.meeting(boxes_[t], boxes_)) {
      const Triangle& other = mesh_.triangles[s];
      if (has(other, tri[0]) || has(other, tri[1]) || has(other, tri[2])) {
        around.cover(boxes_[s]);
      }
    }
    double longest = 0;
    for (int i = 0; i < 3; ++i)
      longest =
          std::max(longest, norm(mesh_.positions[tri[(i + 1) % 3]] - mesh_.positions[tri[i]]));
    const double reach = kSplitReach * longest;
    local_ = index_.meeting(around.grown({reach, reach, reach}), boxes_);
  }

  // How much of the neighbourhood crosses, counting only crossings with an
  // `affected` triangle: the other triangles that cross one count 1 each,
  // the affected ones that cross count `weight` each (less after a split,
  // whose halves stand for one triangle). Counting stops once it reaches
  // `enough`: every caller only compares the count with a bound.
  double measure(const std::vector<std::size_t>& affected, double weight,
                 double enough = std::numeric_limits<double>::infinity()) {
    std::vector<Triangle> tris;
    std::vector<bool> subject;
    std::vector<BoundingBox> boxes;  // fresh: every edit refreshes those it changes
    for (const std::size_t s : local_) {
      tris.push_back(mesh_.triangles[s]);
      subject.push_back(std::find(affected.begin(), affected.end(), s) != affected.end());
      boxes.push_back(boxes_[s]);
    }
    std::vector<bool> counted(tris.size(), false);
    double m = 0;
    find_crossing_pair(
        mesh_.positions, tris, subject,
        [&](std::size_t i, std::size_t k) {
          for (const std::size_t x : {i, k}) {
            if (counted[x]) continue;
            counted[x] = true;
            m += subject[x] ? weight : 1.0;
          }
          return m >= enough;
        },
        boxes);
    return m;
  }

  void refresh(const std::vector<std::size_t>& triangles) {
    for (const std::size_t t : triangles) {
      boxes_[t] = box(t);
      index_.changed(t);
    }
  }

  bool repair(std::size_t t) {
    gather(t);
    if (measure({t}, 1.0, 1.0) == 0) return false;  // untangled by an earlier edit
    // A free corner first: moving it keeps the connectivity blending chose.
    const Triangle corners = mesh_.triangles[t];
    for (const VertexIndex v : corners)
      if (movable_[v] && try_move(v)) return true;
    quad_crossing_.fill(-1);
    for (int i = 0; i < 3; ++i)
      if (try_flip(t, i)) return true;
    for (int i = 0; i < 3; ++i)
      if (try_split(t, i)) return true;
    return false;
  }

  // measure({t, t2}) for the quad of edge i of the triangle being repaired,
  // before it is edited: a flip and then a split of the same edge both need
  // it, and an edit that is not kept leaves the surface as it was.
  double quad_crossing(std::size_t t, int i, std::size_t t2) {
    double& m = quad_crossing_[static_cast<std::size_t>(i)];
    if (m < 0) m = measure({t, t2}, 1.0);
    return m;
  }

  // The two triangles of edge i of t: t = (a, b, c) with that edge a-b,
  // and t2 = (b, a, d) across it, as they are now.
  struct Quad {
    std::size_t t2 = 0;
    VertexIndex a = 0, b = 0, c = 0, d = 0;
    Triangle old1{}, old2{};
  };

  // The quad of edge i of t, when the budget allows an edit and the edge is
  // an ordinary manifold edge that may be edited.
  std::optional<Quad> quad(std::size_t t, int i) const {
    if (budget_ == 0) return std::nullopt;
    const Triangle& tri = mesh_.triangles[t];
    Quad q;
    q.a = tri[i], q.b = tri[(i + 1) % 3], q.c = tri[(i + 2) % 3];
    if (held_.count(edge_key(q.a, q.b))) return std::nullopt;
    int found = 0;
    for (const std::size_t s : local_) {
      if (s == t) continue;
      const Triangle& o = mesh_.triangles[s];
      if (!has(o, q.a) || !has(o, q.b)) continue;
      ++found;
      q.t2 = s;
      for (const VertexIndex v : o)
        if (v != q.a && v != q.b) q.d = v;
    }
    if (found != 1) return std::nullopt;
    q.old1 = tri;
    q.old2 = mesh_.triangles[q.t2];
    return q;
  }

  bool try_flip(std::size_t t, int i) {
    const std::optional<Quad> q = quad(t, i);
    if (!q) return false;
    const auto [t2, a, b, c, d, old1, old2] = *q;
    if (c == d) return false;
    for (const std::size_t s : local_)
      if (has(mesh_.triangles[s], c) && has(mesh_.triangles[s], d)) return false;
    // The quad a, d, b, c keeps its boundary and orientation with diagonal c-d.
    const Triangle new1{a, d, c}, new2{d, b, c};
    const Vec3 up = unit(normal(old1)) + unit(normal(old2));
    if (dot(normal(new1), up) <= 0 || dot(normal(new2), up) <= 0) return false;
    --budget_;
    const std::vector<std::size_t> affected{t, t2};
    const double before = quad_crossing(t, i, t2);
    mesh_.triangles[t] = new1;
    mesh_.triangles[t2] = new2;
    refresh(affected);
    if (measure(affected, 1.0, before) < before) return kept(affected, stats_.flips);
    mesh_.triangles[t] = old1;
    mesh_.triangles[t2] = old2;
    refresh(affected);
    return false;
  }

  bool try_move(VertexIndex v) {
    std::vector<std::size_t> ring;
    Vec3 sum{};
    std::size_t count = 0;
    std::vector<VertexIndex> seen;
    for (const std::size_t s : local_) {
      if (!has(mesh_.triangles[s], v)) continue;
      ring.push_back(s);
      for (const VertexIndex u : mesh_.triangles[s]) {
        if (u == v || std::find(seen.begin(), seen.end(), u) != seen.end()) continue;
        seen.push_back(u);
        sum = sum + mesh_.positions[u];
        ++count;
      }
    }
    if (count == 0) return false;
    const Vec3 start = mesh_.positions[v], mean = sum * (1.0 / static_cast<double>(count));
    const double before = measure(ring, 1.0);
    for (const double step : {1.0, 0.5}) {
      if (budget_ == 0) break;
      --budget_;
      mesh_.positions[v] = start + (mean - start) * step;
      refresh(ring);
      if (measure(ring, 1.0, before) < before) return kept(ring, stats_.moves);
    }
    mesh_.positions[v] = start;
    refresh(ring);
    return false;
  }

  bool try_split(std::size_t t, int i) {
    const std::optional<Quad> q = quad(t, i);
    if (!q) return false;
    const auto [t2, a, b, c, d, old1, old2] = *q;
    const std::vector<Vec3>& p = mesh_.positions;
    const Vec3 mid = (p[a] + p[b]) * 0.5, apexes = (p[c] + p[d]) * 0.5;
    const Vec3 up = unit(unit(normal(old1)) + unit(normal(old2)));
    // Off the edge by a quarter of the quad's shortest side: a long edge
    // of a flat cap would otherwise raise a tent far outside the shape.
    const double reach =
        kSplitReach * std::min({norm(p[b] - p[a]), norm(p[c] - p[a]), norm(p[c] - p[b]),
                                norm(p[d] - p[a]), norm(p[d] - p[b])});
    const std::array<Vec3, 4> places{mid + up * reach, mid - up * reach, mid + (apexes - mid) * 0.5,
                                     mid};
    const double before = quad_crossing(t, i, t2);

    // Both triangles of edge a-b become two with the new corner m between
    // a and b, each keeping its orientation.
    const auto m = static_cast<VertexIndex>(mesh_.positions.size());
    mesh_.positions.push_back(mid);
    movable_.push_back(1);
    mesh_.triangles[t] = {a, m, c};
    mesh_.triangles[t2] = {b, m, d};
    const std::size_t t3 = mesh_.triangles.size(), t4 = t3 + 1;
    mesh_.triangles.push_back({m, b, c});
    mesh_.triangles.push_back({m, a, d});
    boxes_.resize(mesh_.triangles.size());
    may_cross_.resize(mesh_.triangles.size(), true);
    local_.push_back(t3);
    local_.push_back(t4);
    const std::vector<std::size_t> affected{t, t2, t3, t4};
    for (const Vec3& place : places) {
      if (budget_ == 0) break;
      --budget_;
      mesh_.positions[m] = place;
      refresh(affected);
      if (measure(affected, 0.5, before) < before) return kept(affected, stats_.splits);
    }
    local_.resize(local_.size() - 2);
    mesh_.triangles.resize(t3);
    boxes_.resize(t3);
    may_cross_.resize(t3);
    mesh_.triangles[t] = old1;
    mesh_.triangles[t2] = old2;
    refresh({t, t2});
    mesh_.positions.pop_back();
    movable_.pop_back();
    return false;
  }

  Mesh& mesh_;
  std::vector<std::uint8_t>& movable_;
  const std::unordered_set<std::uint64_t>& held_;
  std::vector<bool> may_cross_;  //!< one per triangle of mesh_: whether it may cross another
  std::size_t budget_;
  std::span<const Vec3> unavoidable_;
  bool all_or_nothing_;
  bool count_after_;
  UntangleStats stats_;
  std::vector<BoundingBox> boxes_;         //!< one per triangle of mesh_
  BoxIndex index_;                         //!< over boxes_, told of every box that changes
  std::vector<std::size_t> local_;         //!< the triangles near the one being repaired
  std::array<double, 3> quad_crossing_{};  //!< per edge of it, -1 until measured
};

}  // namespace

UntangleStats untangle_crossings(Mesh& mesh, std::vector<std::uint8_t>& movable,
                                 const std::unordered_set<std::uint64_t>& held,
                                 const std::vector<bool>& may_cross, std::size_t budget,
                                 std::span<const Vec3> unavoidable, bool all_or_nothing,
                                 bool count_after) {
  return Untangler(mesh, movable, held, may_cross, budget, unavoidable, all_or_nothing, count_after)
      .run();
}

}  // namespace ergc::decoder
