#include "decoder/decimation.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
// QuadricT.hh uses vector_traits without including it: after the mesh.
#include <OpenMesh/Core/Geometry/QuadricT.hh>
#include <OpenMesh/Tools/Decimater/CollapseInfoT.hh>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <span>
#include <string>
#include <vector>

#include "decoder/box_index.h"

namespace ergc::decoder {
namespace {

// Double precision points: the decoded surface keeps the input's precision
// at any offset (DESIGN "Bad input and safety").
struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using HalfEdgeMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;
using CollapseInfo = OpenMesh::Decimater::CollapseInfoT<HalfEdgeMesh>;

// Aspect ratio (longest edge over the opposite height, roughly) no collapse
// may make worse than this, so that the smooth normals of the output stay
// well defined on the triangles that remain.
constexpr double kMinAspectRatio = 10.0;
// No collapse may turn a face's normal by 90 degrees or more
// (ModNormalFlippingT's default): cos 90 degrees.
constexpr double kMinNormalCosine = 6.123233995736766e-17;
// Each retry after a missed bound shrinks the vertex tolerance by this.
constexpr double kToleranceBackoff = 0.8;
constexpr int kMaxAttempts = 6;
// A face of the undecimated surface is sampled on a barycentric grid of at
// most this many subdivisions per edge (45 points), fine enough that its
// interior, not only its corners, is held within the tolerance.
constexpr int kMaxSampleSubdivisions = 8;
// A result is accepted when the meter finds it within this share of the
// bound: the meter samples, and the margin covers what lies between samples
// (tests check the bound with CGAL's bounded-error Hausdorff distance).
constexpr double kSampledMargin = 0.9;
// The share of the bound the first decimation holds its samples to.
constexpr double kFirstTolerance = 0.8;

using Point = HalfEdgeMesh::Point;

// The squared distance from `p` to the triangle (a, b, c), degenerate ones
// included (Ericson, Real-Time Collision Detection, 5.1.5).
double squared_distance_to_triangle(const Point& p, const Point& a, const Point& b,
                                    const Point& c) {
  const Point ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab | ap, d2 = ac | ap;
  if (d1 <= 0 && d2 <= 0) return ap.sqrnorm();
  const Point bp = p - b;
  const double d3 = ab | bp, d4 = ac | bp;
  if (d3 >= 0 && d4 <= d3) return bp.sqrnorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return (p - (a + ab * v)).sqrnorm();
  }
  const Point cp = p - c;
  const double d5 = ab | cp, d6 = ac | cp;
  if (d6 >= 0 && d5 <= d6) return cp.sqrnorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return (p - (a + ac * w)).sqrnorm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (p - (b + (c - b) * w)).sqrnorm();
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) return std::min({ap.sqrnorm(), bp.sqrnorm(), cp.sqrnorm()});
  const double v = vb / sum, w = vc / sum;
  return (p - (a + ab * v + ac * w)).sqrnorm();
}

// The surface decimation starts from, for asking whether a point lies within
// a distance of it: a grid over its triangles' boxes.
class UndecimatedSurface {
 public:
  explicit UndecimatedSurface(const Mesh& surface) : surface_(surface) {
    boxes_.reserve(surface.triangles.size());
    for (std::size_t t = 0; t < surface.triangles.size(); ++t)
      boxes_.push_back(bounding_box(surface.positions, std::span(&surface.triangles[t], 1)));
    index_.build(boxes_);
  }

  //! Whether every point of `points` lies within `distance` of the
  //! surface; the points lie within `distance` of the box `near`.
  bool holds(const std::vector<Point>& points, const BoundingBox& near, double distance) {
    candidates_ = index_.meeting(near.grown({distance, distance, distance}), boxes_);
    std::size_t last = 0;  // consecutive points are close: the last one's triangle first
    for (const Point& p : points) {
      const auto within = [&](std::size_t k) {
        const Triangle& tri = surface_.triangles[candidates_[k]];
        return squared_distance_to_triangle(p, point(tri[0]), point(tri[1]), point(tri[2])) <=
               distance * distance;
      };
      if (last < candidates_.size() && within(last)) continue;
      bool held = false;
      for (std::size_t k = 0; k < candidates_.size() && !held; ++k)
        if (k != last && within(k)) held = true, last = k;
      if (!held) return false;
    }
    return true;
  }

 private:
  Point point(VertexIndex v) const {
    const Vec3& q = surface_.positions[v];
    return {q.x, q.y, q.z};
  }

  const Mesh& surface_;
  std::vector<BoundingBox> boxes_;
  BoxIndex index_;
  std::vector<std::size_t> candidates_;  // scratch: the triangles near the points asked
};

// The distance guard: holds the undecimated surface near the result both
// ways. Each face starts with points sampled over it, every collapse must
// leave each point of the faces it changes within the tolerance of one of
// them, and the points go to the nearest face afterwards; and the faces a
// collapse makes must lie within the tolerance of the undecimated surface.
// (OpenMesh's ModHausdorffT holds only removed vertices, so the large flat
// triangles of the decoded caps could move far away, and its distance
// counts a degenerate triangle as near every point.)
class SurfaceGuard {
 public:
  SurfaceGuard(HalfEdgeMesh& mesh, const Mesh& surface, double tolerance)
      : mesh_(mesh), original_(surface), tolerance_(tolerance) {
    mesh.add_property(samples_);
    for (const auto f : mesh.faces()) grid_of(f, true, mesh.property(samples_, f));
  }
  ~SurfaceGuard() { mesh_.remove_property(samples_); }
  SurfaceGuard(const SurfaceGuard&) = delete;
  SurfaceGuard& operator=(const SurfaceGuard&) = delete;

  //! Whether the collapse keeps both directions within the tolerance.
  bool allows(const CollapseInfo& ci) {
    after_.clear();
    for (const auto f : mesh_.vf_range(ci.v0)) {
      if (f != ci.fl && f != ci.fr) after_.push_back(f);
    }
    mesh_.set_point(ci.v0, ci.p1);  // the collapse, simulated
    const double limit = tolerance_ * tolerance_;
    // A point is held when some face after the collapse is near it. Most
    // points stay near the face they were sampled on, so that face is tried
    // first: the answer is the same, found after one test instead of half.
    const auto held = [&](const Point& p, HalfEdgeMesh::FaceHandle own) {
      if (own.is_valid() && squared_distance_to(p, own) <= limit) return true;
      for (const auto f : after_) {
        if (f != own && squared_distance_to(p, f) <= limit) return true;
      }
      return false;
    };
    bool ok = true;
    for (const auto f : mesh_.vf_range(ci.v0)) {
      const bool kept = f != ci.fl && f != ci.fr;
      for (const Point& p : mesh_.property(samples_, f)) {
        if (!held(p, kept ? HalfEdgeMesh::FaceHandle(f) : HalfEdgeMesh::FaceHandle())) {
          ok = false;
          break;
        }
      }
      if (!ok) break;
    }
    for (std::size_t k = 0; ok && k < after_.size(); ++k) ok = near_original(after_[k]);
    mesh_.set_point(ci.v0, ci.p0);
    return ok;
  }

  //! Before the collapse: takes the points of the faces it changes (those
  //! around v0), each with its face if the collapse keeps that face. The
  //! faces around v1 keep theirs: they do not move.
  void collapsing(const CollapseInfo& ci) {
    taken_.clear();
    for (const auto f : mesh_.vf_range(ci.v0)) {
      const bool kept = f != ci.fl && f != ci.fr;
      std::vector<Point>& own = mesh_.property(samples_, f);
      for (const Point& p : own)
        taken_.push_back({p, kept ? HalfEdgeMesh::FaceHandle(f) : HalfEdgeMesh::FaceHandle()});
      own.clear();
    }
  }

  //! After the collapse: a point taken stays on its face while that is
  //! still within the tolerance, else goes to the nearest face around v1.
  //! Every point thus lies within the tolerance of its face, which is why
  //! allows() need only test the points of the faces a collapse moves.
  void collapsed(const CollapseInfo& ci) {
    around_.clear();
    for (const auto f : mesh_.vf_range(ci.v1)) around_.push_back(f);
    if (around_.empty()) return;
    for (const auto& [p, own] : taken_) {
      if (own.is_valid() && squared_distance_to(p, own) <= tolerance_ * tolerance_) {
        mesh_.property(samples_, own).push_back(p);
        continue;
      }
      HalfEdgeMesh::FaceHandle nearest = around_.front();
      double best = HUGE_VAL;
      for (const auto f : around_) {
        const double d = squared_distance_to(p, f);
        if (d < best) best = d, nearest = f;
      }
      mesh_.property(samples_, nearest).push_back(p);
    }
  }

 private:
  // Appends to `out` the points of face f on a barycentric grid of at most
  // kMaxSampleSubdivisions steps an edge, each step no longer than the
  // tolerance where that allows; its corners too when `corners`.
  void grid_of(HalfEdgeMesh::FaceHandle f, bool corners, std::vector<Point>& out) const {
    auto v = mesh_.cfv_iter(f);
    const Point a = mesh_.point(*v), b = mesh_.point(*++v), c = mesh_.point(*++v);
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n =
        std::clamp(static_cast<int>(std::ceil(longest / tolerance_)), 1, kMaxSampleSubdivisions);
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        if (!corners && ((i == 0 && j == 0) || i == n || j == n)) continue;
        const double u = double(i) / n, w = double(j) / n;
        out.push_back(a + (b - a) * u + (c - a) * w);
      }
    }
  }

  double squared_distance_to(const Point& p, HalfEdgeMesh::FaceHandle f) const {
    auto v = mesh_.cfv_iter(f);
    const Point& a = mesh_.point(*v);
    const Point& b = mesh_.point(*++v);
    const Point& c = mesh_.point(*++v);
    return squared_distance_to_triangle(p, a, b, c);
  }

  // Whether the points of face f on a grid as fine as the samples' (corners
  // aside: they are vertices of the undecimated surface, which collapses
  // keep) lie within the tolerance of the undecimated surface. The samples
  // hold only the other direction, so without this a face could bridge a
  // concave fold far from every sample it does not need to hold.
  bool near_original(HalfEdgeMesh::FaceHandle f) {
    inner_.clear();
    grid_of(f, false, inner_);
    if (inner_.empty()) return true;
    BoundingBox box;
    for (const auto v : mesh_.fv_range(f)) {
      const Point& p = mesh_.point(v);
      box.extend({p[0], p[1], p[2]});
    }
    return original_.holds(inner_, box, tolerance_);
  }

  HalfEdgeMesh& mesh_;
  UndecimatedSurface original_;
  double tolerance_;
  OpenMesh::FPropHandleT<std::vector<Point>> samples_;
  std::vector<std::pair<Point, HalfEdgeMesh::FaceHandle>> taken_;  // scratch: collapsing()'s
  std::vector<HalfEdgeMesh::FaceHandle> after_;   // scratch: the faces a collapse keeps
  std::vector<HalfEdgeMesh::FaceHandle> around_;  // scratch: the faces around v1
  std::vector<Point> inner_;                      // scratch: points of a face near_original tests
};

Expected<HalfEdgeMesh> to_half_edges(const Mesh& surface) {
  HalfEdgeMesh mesh;
  std::vector<HalfEdgeMesh::VertexHandle> handles;
  handles.reserve(surface.positions.size());
  for (const Vec3& p : surface.positions) handles.push_back(mesh.add_vertex({p.x, p.y, p.z}));
  for (std::size_t f = 0; f < surface.triangles.size(); ++f) {
    const Triangle& t = surface.triangles[f];
    if (!mesh.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid()) {
      return internal_error("decimation: triangle " + std::to_string(f) +
                            " does not fit an oriented 2-manifold");
    }
  }
  return mesh;
}

Mesh to_flat(HalfEdgeMesh& mesh) {
  mesh.garbage_collection();
  Mesh out;
  out.positions.reserve(mesh.n_vertices());
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    out.positions.push_back({p[0], p[1], p[2]});
  }
  out.triangles.reserve(mesh.n_faces());
  for (const auto f : mesh.faces()) {
    Triangle t{};
    int corner = 0;
    for (const auto v : mesh.fv_range(f)) t[corner++] = static_cast<VertexIndex>(v.idx());
    out.triangles.push_back(t);
  }
  return out;
}

struct Guards {
  bool aspect_ratio = true;
  bool normal_flips = true;
  double tolerance = 0;  // SurfaceGuard's; 0: no distance guard
};

// 1 / (longest edge over its height): 1 for the best triangles, 0 for flat ones.
double inverse_aspect_ratio(const Point& a, const Point& b, const Point& c) {
  const double longest = std::max({(b - a).sqrnorm(), (c - b).sqrnorm(), (a - c).sqrnorm()});
  const double area2 = ((a - b) % (c - a)).norm();
  return longest > 0 ? area2 / longest : 0;
}

// Halfedge collapses v0 -> v1 in the order of OpenMesh's ModQuadricT (the
// summed face-plane quadrics of v0 and v1 at v1), each made only when
// OpenMesh's collapse test holds (the link condition: genus and components
// cannot change) and the guards do: no face normal turns by more than 90
// degrees (ModNormalFlippingT's test), no triangle gets an inverse aspect
// ratio below 1/kMinAspectRatio unless the worst one improves
// (ModAspectRatioT's), and the SurfaceGuard. OpenMesh's Decimater evaluates
// every guard for every halfedge around each vertex a collapse changes;
// here a candidate is checked only when it is the cheapest left, and checked
// again only after its neighbourhood changes. With the distance guard that
// is a fifth of the work (fertility's decoded surface: 5.8G instructions
// with the Decimater, 1.1G here).
class Collapses {
 public:
  Collapses(HalfEdgeMesh& mesh, const Mesh& surface, const Guards& guards)
      : mesh_(mesh), guards_(guards) {
    mesh.add_property(quadric_);
    for (const auto v : mesh.vertices()) mesh.property(quadric_, v).clear();
    for (const auto f : mesh.faces()) {
      auto fv = mesh.cfv_iter(f);
      const auto v0 = *fv, v1 = *++fv, v2 = *++fv;
      OpenMesh::Vec3d n = (mesh.point(v1) - mesh.point(v0)) % (mesh.point(v2) - mesh.point(v0));
      double area = n.norm();
      if (area > FLT_MIN) n /= area, area *= 0.5;
      OpenMesh::Geometry::Quadricd q(n[0], n[1], n[2], -(mesh.point(v0) | n));
      q *= area;
      for (const auto v : {v0, v1, v2}) mesh.property(quadric_, v) += q;
    }
    version_.assign(mesh.n_vertices(), 0);
    pushed_.assign(mesh.n_halfedges(), 0);
    if (guards.tolerance > 0) samples_.emplace(mesh, surface, guards.tolerance);
  }
  ~Collapses() { mesh_.remove_property(quadric_); }
  Collapses(const Collapses&) = delete;
  Collapses& operator=(const Collapses&) = delete;

  //! Collapses until no candidate is left or at most max_faces faces remain
  //! (0: no such bound).
  void run(std::size_t max_faces) {
    std::size_t faces = mesh_.n_faces();
    ++round_;
    for (const auto h : mesh_.halfedges()) push(h);
    while (!heap_.empty() && (max_faces == 0 || faces > max_faces)) {
      const Candidate top = heap_.top();
      heap_.pop();
      const HalfEdgeMesh::HalfedgeHandle h(top.halfedge);
      if (mesh_.status(h).deleted()) continue;
      const auto v0 = mesh_.from_vertex_handle(h), v1 = mesh_.to_vertex_handle(h);
      if (top.v0_version != version_[v0.idx()] || top.v1_version != version_[v1.idx()]) continue;
      const CollapseInfo ci(mesh_, h);
      if (!allowed(ci)) continue;
      mesh_.property(quadric_, v1) += mesh_.property(quadric_, v0);
      if (samples_) samples_->collapsing(ci);
      mesh_.collapse(h);
      faces -= (ci.fl.is_valid() ? 1 : 0) + (ci.fr.is_valid() ? 1 : 0);
      for (const auto f : mesh_.vf_range(v1)) mesh_.set_normal(f, mesh_.calc_face_normal(f));
      if (samples_) samples_->collapsed(ci);
      // Every candidate with an end at v1 or next to it has a changed cost
      // or neighbourhood: the old entries go stale, fresh ones are queued.
      ++round_;
      changed_.assign(1, v1);
      for (const auto w : mesh_.vv_range(v1)) changed_.push_back(w);
      for (const auto w : changed_) ++version_[w.idx()];
      for (const auto w : changed_) {
        for (const auto out : mesh_.voh_range(w)) {
          push(out);
          push(mesh_.opposite_halfedge_handle(out));
        }
      }
    }
  }

 private:
  struct Candidate {
    double cost;
    int halfedge;
    std::uint32_t v0_version, v1_version;
    // The cheapest first; ties by halfedge, so the order is the same everywhere.
    bool operator>(const Candidate& o) const {
      return cost != o.cost ? cost > o.cost : halfedge > o.halfedge;
    }
  };

  void push(HalfEdgeMesh::HalfedgeHandle h) {
    if (mesh_.status(h).deleted() || pushed_[h.idx()] == round_) return;
    pushed_[h.idx()] = round_;
    const auto v0 = mesh_.from_vertex_handle(h), v1 = mesh_.to_vertex_handle(h);
    OpenMesh::Geometry::Quadricd q = mesh_.property(quadric_, v0);
    q += mesh_.property(quadric_, v1);
    heap_.push({q(mesh_.point(v1)), h.idx(), version_[v0.idx()], version_[v1.idx()]});
  }

  bool allowed(const CollapseInfo& ci) {
    // OpenMesh's BaseDecimaterT::is_collapse_legal, for a closed surface.
    if (!mesh_.is_collapse_ok(ci.v0v1)) return false;
    if (ci.vl.is_valid() && ci.vr.is_valid() && mesh_.find_halfedge(ci.vl, ci.vr).is_valid() &&
        mesh_.valence(ci.vl) == 3 && mesh_.valence(ci.vr) == 3)
      return false;
    if ((guards_.normal_flips || guards_.aspect_ratio) && !shape_kept(ci)) return false;
    return !samples_ || samples_->allows(ci);
  }

  // The normal-flip and aspect-ratio guards, on the faces around v0 that
  // the collapse keeps, with v0 moved to v1.
  bool shape_kept(const CollapseInfo& ci) {
    double before = 1, after = 1;
    bool flips = false;
    for (const auto f : mesh_.vf_range(ci.v0)) {
      auto fv = mesh_.cfv_iter(f);
      const auto a = *fv, b = *++fv, c = *++fv;
      const auto at = [&](HalfEdgeMesh::VertexHandle v) {
        return v == ci.v0 ? ci.p1 : mesh_.point(v);
      };
      before =
          std::min(before, inverse_aspect_ratio(mesh_.point(a), mesh_.point(b), mesh_.point(c)));
      if (f == ci.fl || f == ci.fr) continue;
      const Point pa = at(a), pb = at(b), pc = at(c);
      after = std::min(after, inverse_aspect_ratio(pa, pb, pc));
      Point n = (pb - pa) % (pc - pa);
      const double length = n.norm();
      if (length > 0) n /= length;
      if ((mesh_.normal(f) | n) < kMinNormalCosine) flips = true;
    }
    if (guards_.normal_flips && flips) return false;
    return !guards_.aspect_ratio || after > before || after > 1.0 / kMinAspectRatio;
  }

  HalfEdgeMesh& mesh_;
  Guards guards_;
  std::optional<SurfaceGuard> samples_;
  OpenMesh::VPropHandleT<OpenMesh::Geometry::Quadricd> quadric_;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> heap_;
  std::vector<std::uint32_t> version_;  //!< per vertex: bumped when its neighbourhood changes
  std::vector<std::uint32_t> pushed_;   //!< per halfedge: the round it was last queued in
  std::uint32_t round_ = 0;
  std::vector<HalfEdgeMesh::VertexHandle> changed_;  // scratch
};

// One decimation of a fresh copy of `surface`.
Expected<Mesh> decimate_once(const Mesh& surface, const Guards& guards, std::size_t max_triangles) {
  auto mesh = to_half_edges(surface);
  if (!mesh) return mesh.status();
  mesh->request_vertex_status();
  mesh->request_edge_status();
  mesh->request_halfedge_status();
  mesh->request_face_status();
  mesh->request_face_normals();
  mesh->update_face_normals();
  Collapses(*mesh, surface, guards).run(max_triangles);
  return to_flat(*mesh);
}

}  // namespace

Expected<Mesh> decimate_surface(const Mesh& surface, const DecimationBudget& budget,
                                const DistanceMeter& meter, DecimationReport* report) {
  DecimationReport local;
  local.triangles_before = surface.triangles.size();
  const auto finish = [&](Mesh mesh) {
    if (report != nullptr) *report = local;
    return mesh;
  };

  if (budget.max_triangles > 0) {
    if (surface.triangles.size() <= budget.max_triangles) return finish(surface);
    std::size_t least = surface.triangles.size();
    for (const Guards guards : {Guards{true, true}, Guards{false, true}, Guards{false, false}}) {
      ++local.attempts;
      auto mesh = decimate_once(surface, guards, budget.max_triangles);
      if (!mesh) return mesh.status();
      if (mesh->triangles.size() <= budget.max_triangles) {
        auto distance = meter(*mesh);
        if (!distance) return distance.status();
        local.distance = *distance;
        return finish(std::move(*mesh));
      }
      least = std::min(least, mesh->triangles.size());
    }
    return usage_error("cannot decimate to " + std::to_string(budget.max_triangles) +
                       " triangles without changing the topology (the least reached: " +
                       std::to_string(least) + ")");
  }

  if (!(budget.max_distance > 0)) return finish(surface);
  // The meter accepts 90 % of the bound and sees a little more than the
  // samples the guard holds, so the first tolerance leaves it that room.
  double tolerance = kFirstTolerance * budget.max_distance;
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt, tolerance *= kToleranceBackoff) {
    ++local.attempts;
    auto mesh = decimate_once(surface, Guards{true, true, tolerance}, 0);
    if (!mesh) return mesh.status();
    if (mesh->triangles.size() == surface.triangles.size()) return finish(surface);
    auto distance = meter(*mesh);
    if (!distance) return distance.status();
    if (*distance <= kSampledMargin * budget.max_distance) {
      local.distance = *distance;
      return finish(std::move(*mesh));
    }
  }
  return finish(surface);
}

}  // namespace ergc::decoder
