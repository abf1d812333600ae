#include "decoder/decimation.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace ergc::decoder {
namespace {

// Double precision points: the decoded surface keeps the input's precision
// at any offset (DESIGN "Bad input and safety").
struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using HalfEdgeMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;
using Decimater = OpenMesh::Decimater::DecimaterT<HalfEdgeMesh>;

// Aspect ratio (longest edge over the opposite height, roughly) no collapse
// may make worse than this, so that the smooth normals of the output stay
// well defined on the triangles that remain.
constexpr float kMinAspectRatio = 10.0f;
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

// OpenMesh's ModHausdorffT, made to hold the undecimated surface rather than
// its vertices: each face starts with points sampled over it, every collapse
// must leave each point of the faces it changes within the tolerance of one
// of them, and the points go to the nearest face afterwards. (ModHausdorffT
// holds only removed vertices, so the large flat triangles of the decoded
// caps could move far away, and its distance counts a degenerate triangle
// as near every point.)
class ModSurfaceSamples : public OpenMesh::Decimater::ModBaseT<HalfEdgeMesh> {
 public:
  using Base = OpenMesh::Decimater::ModBaseT<HalfEdgeMesh>;
  using Self = ModSurfaceSamples;
  using Handle = OpenMesh::Decimater::ModHandleT<Self>;
  using Mesh = HalfEdgeMesh;
  using CollapseInfo = Base::CollapseInfo;
  DECIMATER_MODNAME(SurfaceSamples)

  explicit ModSurfaceSamples(Mesh& mesh) : Base(mesh, true) { mesh.add_property(samples_); }
  ~ModSurfaceSamples() override { Base::mesh().remove_property(samples_); }
  void set_tolerance(double tolerance) { tolerance_ = tolerance; }

  void initialize() override {
    Mesh& m = Base::mesh();
    for (const auto f : m.faces()) {
      std::vector<Point> corners;
      for (const auto v : m.fv_range(f)) corners.push_back(m.point(v));
      const double longest =
          std::max({(corners[1] - corners[0]).norm(), (corners[2] - corners[1]).norm(),
                    (corners[0] - corners[2]).norm()});
      const int n =
          std::clamp(static_cast<int>(std::ceil(longest / tolerance_)), 1, kMaxSampleSubdivisions);
      std::vector<Point>& points = m.property(samples_, f);
      points.clear();
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; i + j <= n; ++j) {
          const double u = double(i) / n, v = double(j) / n;
          points.push_back(corners[0] + (corners[1] - corners[0]) * u +
                           (corners[2] - corners[0]) * v);
        }
      }
    }
  }

  float collapse_priority(const CollapseInfo& ci) override {
    Mesh& m = Base::mesh();
    after_.clear();
    for (const auto f : m.vf_range(ci.v0)) {
      if (f != ci.fl && f != ci.fr) after_.push_back(f);
    }
    m.set_point(ci.v0, ci.p1);  // the collapse, simulated
    const double limit = tolerance_ * tolerance_;
    // A point is held when some face after the collapse is near it. Most
    // points stay near the face they were sampled on, so that face is tried
    // first: the answer is the same, found after one test instead of half.
    const auto held = [&](const Point& p, Mesh::FaceHandle own) {
      if (own.is_valid() && squared_distance_to(p, own) <= limit) return true;
      for (const auto f : after_) {
        if (f != own && squared_distance_to(p, f) <= limit) return true;
      }
      return false;
    };
    bool ok = true;
    for (const auto f : m.vf_range(ci.v0)) {
      const bool kept = f != ci.fl && f != ci.fr;
      for (const Point& p : m.property(samples_, f)) {
        if (!held(p, kept ? Mesh::FaceHandle(f) : Mesh::FaceHandle())) {
          ok = false;
          break;
        }
      }
      if (!ok) break;
    }
    m.set_point(ci.v0, ci.p0);
    return ok ? float(Base::LEGAL_COLLAPSE) : float(Base::ILLEGAL_COLLAPSE);
  }

  void postprocess_collapse(const CollapseInfo& ci) override {
    Mesh& m = Base::mesh();
    std::vector<Mesh::FaceHandle> around;
    points_.clear();
    const auto take = [&](Mesh::FaceHandle f) {
      std::vector<Point>& own = m.property(samples_, f);
      points_.insert(points_.end(), own.begin(), own.end());
      own.clear();
    };
    for (const auto f : m.vf_range(ci.v1)) {
      around.push_back(f);
      take(f);
    }
    if (ci.fl.is_valid()) take(ci.fl);
    if (ci.fr.is_valid()) take(ci.fr);
    if (around.empty()) return;
    for (const Point& p : points_) {
      Mesh::FaceHandle nearest = around.front();
      double best = HUGE_VAL;
      for (const auto f : around) {
        const double d = squared_distance_to(p, f);
        if (d < best) best = d, nearest = f;
      }
      m.property(samples_, nearest).push_back(p);
    }
  }

 private:
  double squared_distance_to(const Point& p, Mesh::FaceHandle f) {
    Mesh& m = Base::mesh();
    auto v = m.cfv_iter(f);
    const Point& a = m.point(*v);
    const Point& b = m.point(*++v);
    const Point& c = m.point(*++v);
    return squared_distance_to_triangle(p, a, b, c);
  }

  OpenMesh::FPropHandleT<std::vector<Point>> samples_;
  std::vector<Point> points_;            // scratch, kept to spare allocations
  std::vector<Mesh::FaceHandle> after_;  // scratch: the faces a collapse keeps
  double tolerance_ = HUGE_VAL;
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
  double tolerance = 0;  // ModSurfaceSamples'; 0: no distance guard
};

// One decimation of a fresh copy of `surface`.
Expected<Mesh> decimate_once(const Mesh& surface, const Guards& guards, std::size_t max_triangles) {
  auto mesh = to_half_edges(surface);
  if (!mesh) return mesh.status();
  mesh->request_vertex_status();
  mesh->request_edge_status();
  mesh->request_face_status();
  mesh->request_face_normals();
  mesh->update_face_normals();
  Decimater decimater(*mesh);
  OpenMesh::Decimater::ModQuadricT<HalfEdgeMesh>::Handle quadric;
  decimater.add(quadric);
  decimater.module(quadric).unset_max_err();  // the priority only: bounds are the guards'
  OpenMesh::Decimater::ModNormalFlippingT<HalfEdgeMesh>::Handle flips;
  if (guards.normal_flips) decimater.add(flips);
  OpenMesh::Decimater::ModAspectRatioT<HalfEdgeMesh>::Handle aspect;
  if (guards.aspect_ratio) {
    decimater.add(aspect);
    decimater.module(aspect).set_aspect_ratio(kMinAspectRatio);
  }
  ModSurfaceSamples::Handle samples;
  if (guards.tolerance > 0) {
    decimater.add(samples);
    decimater.module(samples).set_tolerance(guards.tolerance);
  }
  if (!decimater.initialize()) return internal_error("decimation: OpenMesh refused the modules");
  if (max_triangles > 0) {
    decimater.decimate_to_faces(0, max_triangles);
  } else {
    decimater.decimate();
  }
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
