#include "decoder/untangle.h"

#include <algorithm>
#include <array>
#include <optional>

#include "decoder/patch_crossing.h"

namespace ergc::decoder {
namespace {

// Rounds of finding the crossing triangles and trying edits on each.
constexpr int kRounds = 8;
// How far off its edge, in edge lengths, a split vertex is tried.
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
            std::size_t budget)
      : mesh_(mesh), movable_(movable), held_(held), may_cross_(may_cross), budget_(budget) {}

  UntangleStats run() {
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) boxes_.push_back(box(t));
    std::vector<std::size_t> crossing = all_crossing();
    stats_.crossing_before = crossing.size();
    if (crossing.empty()) return stats_;
    // Every kept edit lowers the crossing near it, but a split counts its
    // halves as one triangle, so a round can leave more triangles crossing
    // in the whole mesh, to be untangled by the next. A round that leaves
    // more than the fewest so far ends the rounds (the original crosses
    // itself there), and the mesh after the round with the fewest is kept.
    Mesh best = mesh_;
    std::size_t best_vertices = movable_.size(), best_count = crossing.size();
    UntangleStats best_stats = stats_;
    for (int round = 0; round < kRounds && !crossing.empty() && budget_ > 0; ++round) {
      bool edited = false;
      for (const std::size_t t : crossing) {
        if (budget_ == 0) break;
        if (repair(t)) edited = true;
      }
      if (!edited) break;
      crossing = all_crossing();
      if (crossing.size() > best_count) break;
      if (crossing.size() < best_count) {
        best = mesh_;
        best_vertices = movable_.size();
        best_count = crossing.size();
        best_stats = stats_;
      }
    }
    if (best_count < crossing.size()) {
      mesh_ = std::move(best);
      movable_.resize(best_vertices);
      stats_ = best_stats;
    }
    stats_.crossing_after = best_count;
    return stats_;
  }

 private:
  std::vector<std::size_t> all_crossing() const {
    return crossing_triangles(mesh_.positions, mesh_.triangles, may_cross_);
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
    for (std::size_t s = 0; s < mesh_.triangles.size(); ++s) {
      const Triangle& other = mesh_.triangles[s];
      if (boxes_[s].overlaps(boxes_[t]) &&
          (has(other, tri[0]) || has(other, tri[1]) || has(other, tri[2]))) {
        around.extend(boxes_[s].min);
        around.extend(boxes_[s].max);
      }
    }
    double longest = 0;
    for (int i = 0; i < 3; ++i)
      longest =
          std::max(longest, norm(mesh_.positions[tri[(i + 1) % 3]] - mesh_.positions[tri[i]]));
    const double reach = kSplitReach * longest;
    const Vec3 grow{reach, reach, reach};
    around.extend(around.min - grow);
    around.extend(around.max + grow);
    local_.clear();
    for (std::size_t s = 0; s < mesh_.triangles.size(); ++s)
      if (boxes_[s].overlaps(around)) local_.push_back(s);
  }

  // How much of the neighbourhood crosses, counting only crossings with an
  // `affected` triangle: the other triangles that cross one count 1 each,
  // the affected ones that cross count `weight` each (less after a split,
  // whose halves stand for one triangle).
  double measure(const std::vector<std::size_t>& affected, double weight) {
    std::vector<Triangle> tris;
    std::vector<bool> subject, is_affected;
    for (const std::size_t s : local_) {
      tris.push_back(mesh_.triangles[s]);
      const bool a = std::find(affected.begin(), affected.end(), s) != affected.end();
      subject.push_back(a);
      is_affected.push_back(a);
    }
    double m = 0;
    for (const std::size_t k : crossing_triangles(mesh_.positions, tris, subject))
      m += is_affected[k] ? weight : 1.0;
    return m;
  }

  void refresh(const std::vector<std::size_t>& triangles) {
    for (const std::size_t t : triangles) boxes_[t] = box(t);
  }

  bool repair(std::size_t t) {
    gather(t);
    if (measure({t}, 1.0) == 0) return false;  // untangled by an earlier edit
    // A free corner first: moving it keeps the connectivity blending chose.
    const Triangle corners = mesh_.triangles[t];
    for (const VertexIndex v : corners)
      if (movable_[v] && try_move(v)) return true;
    for (int i = 0; i < 3; ++i)
      if (try_flip(t, i)) return true;
    for (int i = 0; i < 3; ++i)
      if (try_split(t, i)) return true;
    return false;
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
    const double before = measure(affected, 1.0);
    mesh_.triangles[t] = new1;
    mesh_.triangles[t2] = new2;
    refresh(affected);
    if (measure(affected, 1.0) < before) return kept(affected, stats_.flips);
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
      if (measure(ring, 1.0) < before) return kept(ring, stats_.moves);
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
    const double reach = kSplitReach * norm(p[b] - p[a]);
    const std::array<Vec3, 4> places{mid + up * reach, mid - up * reach, mid + (apexes - mid) * 0.5,
                                     mid};
    const double before = measure({t, t2}, 1.0);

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
      if (measure(affected, 0.5) < before) return kept(affected, stats_.splits);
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
  UntangleStats stats_;
  std::vector<BoundingBox> boxes_;  //!< one per triangle of mesh_
  std::vector<std::size_t> local_;  //!< the triangles near the one being repaired
};

}  // namespace

UntangleStats untangle_crossings(Mesh& mesh, std::vector<std::uint8_t>& movable,
                                 const std::unordered_set<std::uint64_t>& held,
                                 const std::vector<bool>& may_cross, std::size_t budget) {
  return Untangler(mesh, movable, held, may_cross, budget).run();
}

}  // namespace ergc::decoder
