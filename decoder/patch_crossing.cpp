#include "decoder/patch_crossing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

#include "core/connectivity.h"
#include "core/topology.h"
#include "decoder/box_index.h"

namespace ergc::decoder {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

K::Point_3 point(const std::vector<Vec3>& positions, VertexIndex v) {
  return {positions[v].x, positions[v].y, positions[v].z};
}

// Bounds on the rounding of the double expressions below, relative to the
// product of the lengths they multiply: far above their true error (a few
// units of 1e-16), so a decision they make is one exact arithmetic makes.
constexpr double kRounding = 1e-12;

// What the tests below read of a triangle's plane, found once per triangle
// per sweep: its normal (e1 x e2, e1 and e2 its edges from its first corner)
// and kRounding^2 |e1|^2 |e2|^2, the scale of that normal's rounding.
struct Plane {
  Vec3 normal;
  double scale_squared = 0;
};

Plane plane_of(const std::vector<Vec3>& positions, const Triangle& t) {
  const Vec3 e1 = positions[t[1]] - positions[t[0]], e2 = positions[t[2]] - positions[t[0]];
  return {cross(e1, e2), kRounding * kRounding * dot(e1, e1) * dot(e2, e2)};
}

// `plane` is plane_of(t) when t has three distinct corners.
bool is_degenerate(const std::vector<Vec3>& positions, const Triangle& t, const Plane& plane) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const double bound_squared = plane.scale_squared;
  if (bound_squared >= std::numeric_limits<double>::min() &&
      dot(plane.normal, plane.normal) > bound_squared)
    return false;
  return CGAL::collinear(point(positions, t[0]), point(positions, t[1]), point(positions, t[2]));
}

bool is_degenerate(const std::vector<Vec3>& positions, const Triangle& t) {
  return is_degenerate(positions, t, plane_of(positions, t));
}

// The planes of `triangles` and whether each is degenerate, each found when
// first asked for.
class PlanesOf {
 public:
  PlanesOf(const std::vector<Vec3>& positions, std::span<const Triangle> triangles)
      : positions_(positions),
        triangles_(triangles),
        degenerate_(triangles.size(), -1),
        planes_(triangles.size()) {}
  bool degenerate(std::size_t i) {
    if (degenerate_[i] < 0) {
      planes_[i] = plane_of(positions_, triangles_[i]);
      degenerate_[i] = is_degenerate(positions_, triangles_[i], planes_[i]) ? 1 : 0;
    }
    return degenerate_[i] == 1;
  }
  //! After degenerate(i).
  const Plane& operator[](std::size_t i) const { return planes_[i]; }

 private:
  const std::vector<Vec3>& positions_;
  std::span<const Triangle> triangles_;
  std::vector<std::int8_t> degenerate_;  // -1 until found
  std::vector<Plane> planes_;
};

// Whether doubles prove that the corners of `b` outside `a` all lie strictly
// on one side of a's plane: then b meets that plane at most where it shares
// corners with a, and the two cannot cross. Squares are compared (s^2
// against kRounding^2 |e1|^2 |e2|^2 |d|^2) rather than square roots taken
// per corner: as sound, by the same margin, and its share of bull.off's
// decode 18 -> 10 %. A bound too small to be a normal double decides nothing.
bool strictly_beside(const std::vector<Vec3>& positions, const Triangle& a, const Plane& plane,
                     const Triangle& b) {
  const Vec3 a0 = positions[a[0]];
  const Vec3& normal = plane.normal;
  const double scale_squared = plane.scale_squared;
  int side = 0;
  for (const VertexIndex v : b) {
    if (v == a[0] || v == a[1] || v == a[2]) continue;
    const Vec3 d = positions[v] - a0;
    const double s = dot(normal, d), bound_squared = scale_squared * dot(d, d);
    if (!(bound_squared >= std::numeric_limits<double>::min())) return false;
    const int here = s * s > bound_squared ? (s > 0 ? 1 : -1) : 0;
    if (here == 0 || (side != 0 && here != side)) return false;
    side = here;
  }
  return side != 0;
}

// Whether doubles prove that two triangles sharing only corner a[ia] ==
// b[ib] have disjoint angles there, seen along a's normal: then nothing but
// that corner is common to them (each lies in its angle's wedge). Both
// angles are below a half turn, so they are disjoint exactly when the line
// along one of their four sides has the other angle strictly on its far
// side (the side's own angle is on the near side by convexity). Asking for
// one particular side instead misses half the pairs of a flat fan, which
// then cost exact arithmetic (slow without GMP, in the WebAssembly build).
bool angles_apart(const std::vector<Vec3>& positions, const Triangle& a, int ia, const Triangle& b,
                  int ib) {
  const Vec3 v = positions[a[ia]];
  const Vec3 u1 = positions[a[(ia + 1) % 3]] - v, u2 = positions[a[(ia + 2) % 3]] - v;
  Vec3 w1 = positions[b[(ib + 1) % 3]] - v, w2 = positions[b[(ib + 2) % 3]] - v;
  const Vec3 normal = cross(u1, u2);
  const double scale = kRounding * norm(u1) * norm(u2);
  // +1 when y proves to turn counter-clockwise from x (about a's normal),
  // -1 clockwise, 0 when doubles cannot tell.
  const auto turn = [&](const Vec3& x, const Vec3& y) {
    const double t = dot(normal, cross(x, y)), bound = scale * norm(x) * norm(y);
    return t > bound ? 1 : t < -bound ? -1 : 0;
  };
  const int own = turn(w1, w2);
  if (own == 0) return false;
  if (own < 0) std::swap(w1, w2);  // both angles now run counter-clockwise
  // An angle's first side has the angle on its left, its second on its right.
  const auto beyond = [&](const Vec3& side, int far, const Vec3& x, const Vec3& y) {
    return turn(side, x) == far && turn(side, y) == far;
  };
  return beyond(u1, -1, w1, w2) || beyond(u2, 1, w1, w2) || beyond(w1, -1, u1, u2) ||
         beyond(w2, 1, u1, u2);
}

// Whether doubles prove, seen along a's normal, that an edge of one
// triangle has the whole other triangle strictly on its outer side: then
// their projections, and so the triangles, are disjoint. This settles the
// coplanar pairs of flat faces, for which exact arithmetic is slow.
// Squares are compared, as in strictly_beside.
bool edge_separates(const std::vector<Vec3>& positions, const Triangle& a, const Plane& plane,
                    const Triangle& b) {
  const Vec3& normal = plane.normal;
  const double size_squared = kRounding * kRounding * dot(normal, normal);
  const auto outside = [&](const Triangle& t, const Triangle& other) {
    for (int i = 0; i < 3; ++i) {
      const Vec3 p = positions[t[i]], along = positions[t[(i + 1) % 3]] - p;
      const Vec3 to_r = positions[t[(i + 2) % 3]] - p;
      const double scale_squared = size_squared * dot(along, along);
      const double inner = dot(normal, cross(along, to_r));
      const double inner_bound = scale_squared * dot(to_r, to_r);
      if (!(inner_bound >= std::numeric_limits<double>::min()) || inner * inner <= inner_bound)
        continue;
      bool all = true;
      for (const VertexIndex v : other) {
        const Vec3 to_x = positions[v] - p;
        const double here = dot(normal, cross(along, to_x));
        const double bound_squared = scale_squared * dot(to_x, to_x);
        const bool beyond = (inner > 0 ? here < 0 : here > 0) && here * here > bound_squared &&
                            bound_squared >= std::numeric_limits<double>::min();
        if (!beyond) {
          all = false;
          break;
        }
      }
      if (all) return true;
    }
    return false;
  };
  return outside(a, b) || outside(b, a);
}

// Whether two non-degenerate triangles meet anywhere but in what they
// share, by the rules of CGAL's Polygon_mesh_processing::self_intersections
// (so a patch accepted here is not reported there): with a shared edge, only
// when they are coplanar and fold onto each other; with a shared vertex, when
// the edge opposite it in either one meets the other; else when they
// intersect at all. Doubles decide first where they can (see kRounding).
// `plane_a`, `plane_b`: plane_of(a), plane_of(b).
bool triangles_cross(const std::vector<Vec3>& positions, const Triangle& a, const Plane& plane_a,
                     const Triangle& b, const Plane& plane_b) {
  int shared = 0, ia = 0, ib = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) ++shared, ia = i, ib = j;
  if (shared == 3) return false;  // the same triangle twice: not a crossing
  if (strictly_beside(positions, a, plane_a, b) || strictly_beside(positions, b, plane_b, a))
    return false;
  if (shared == 2) {
    std::array<VertexIndex, 2> edge{};
    VertexIndex apex_a = 0, apex_b = 0;
    int found = 0;
    for (const VertexIndex v : a) {
      if (std::find(b.begin(), b.end(), v) == b.end()) {
        apex_a = v;
      } else {
        edge[found++] = v;
      }
    }
    for (const VertexIndex v : b)
      if (std::find(a.begin(), a.end(), v) == a.end()) apex_b = v;
    // Apexes clearly on opposite sides of the edge: a flat fold is ruled out.
    const Vec3 s0 = positions[edge[0]], along = positions[edge[1]] - s0;
    const Vec3 to_a = positions[apex_a] - s0, to_b = positions[apex_b] - s0;
    const double turn = dot(cross(along, to_a), cross(along, to_b));
    if (turn < -kRounding * dot(along, along) * norm(to_a) * norm(to_b)) return false;
    const K::Point_3 ps = point(positions, edge[0]), pt = point(positions, edge[1]),
                     pa = point(positions, apex_a), pb = point(positions, apex_b);
    return CGAL::coplanar(ps, pt, pa, pb) &&
           CGAL::coplanar_orientation(ps, pt, pa, pb) == CGAL::POSITIVE;
  }
  const K::Triangle_3 ta(point(positions, a[0]), point(positions, a[1]), point(positions, a[2]));
  const K::Triangle_3 tb(point(positions, b[0]), point(positions, b[1]), point(positions, b[2]));
  if (shared == 1) {
    if (angles_apart(positions, a, ia, b, ib)) return false;
    const K::Segment_3 opposite_a(point(positions, a[(ia + 1) % 3]),
                                  point(positions, a[(ia + 2) % 3]));
    const K::Segment_3 opposite_b(point(positions, b[(ib + 1) % 3]),
                                  point(positions, b[(ib + 2) % 3]));
    return CGAL::do_intersect(ta, opposite_b) || CGAL::do_intersect(tb, opposite_a);
  }
  if (edge_separates(positions, a, plane_a, b)) return false;
  return CGAL::do_intersect(ta, tb);
}

// Up to how many subjects sweep compares boxes pair by pair.
constexpr std::size_t kFewSubjects = 16;
// Below how many boxes CGAL's box intersection scans rather than splits.
constexpr std::ptrdiff_t kCutoff = 1000;

// Calls found(i, k) for each crossing pair of triangles[i], triangles[k]
// with at least one of them a subject, until it returns true (then true).
// CGAL's box intersection finds the pairs whose boxes meet.
// `boxes`: the triangles' bounding boxes when the caller has them (else
// empty).
template <class Found>
bool sweep(const std::vector<Vec3>& positions, std::span<const Triangle> triangles,
           const std::vector<bool>& subject, Found found, std::span<const BoundingBox> boxes = {}) {
  // CGAL reports a degenerate face as crossing itself; so does this. Pairs
  // with a degenerate triangle are not tested further (CGAL cannot). Only
  // triangles whose box meets a subject's are asked, so few of them when
  // the subjects are few.
  PlanesOf planes(positions, triangles);
  // Whether the pair crosses and found() says to stop there.
  const auto stops_at = [&](std::size_t i, std::size_t k) {
    return !planes.degenerate(i) && !planes.degenerate(k) &&
           triangles_cross(positions, triangles[i], planes[i], triangles[k], planes[k]) &&
           found(i, k);
  };
  std::vector<std::size_t> subjects;
  for (std::size_t i = 0; i < triangles.size(); ++i)
    if (subject[i]) subjects.push_back(i);
  for (const std::size_t i : subjects)
    if (planes.degenerate(i) && found(i, i)) return true;
  // Untangling measures a few edited triangles against their neighbourhood
  // thousands of times: there, testing each subject's box against every
  // box costs less than the sweep's sorting (and stopping needs no throw).
  if (subjects.size() <= kFewSubjects) {
    std::vector<BoundingBox> own;
    if (boxes.empty()) {
      for (std::size_t i = 0; i < triangles.size(); ++i)
        own.push_back(bounding_box(positions, triangles.subspan(i, 1)));
      boxes = own;
    }
    const auto meet = [&](std::size_t a, std::size_t b) { return boxes[a].overlaps(boxes[b]); };
    for (std::size_t s = 0; s < subjects.size(); ++s) {
      const std::size_t i = subjects[s];
      for (std::size_t t = s + 1; t < subjects.size(); ++t)
        if (meet(i, subjects[t]) && stops_at(i, subjects[t])) return true;
      for (std::size_t k = 0; k < triangles.size(); ++k)
        if (!subject[k] && meet(i, k) && stops_at(i, k)) return true;
    }
    return false;
  }
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  std::vector<Box> subject_boxes, others;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const BoundingBox b =
        boxes.empty() ? bounding_box(positions, triangles.subspan(i, 1)) : boxes[i];
    double lo[3] = {b.min.x, b.min.y, b.min.z}, hi[3] = {b.max.x, b.max.y, b.max.z};
    (subject[i] ? subject_boxes : others).emplace_back(lo, hi, i);
  }
  struct Stop {};
  const auto check = [&](const Box& a, const Box& b) {
    if (stops_at(a.info(), b.info())) throw Stop{};
  };
  try {
    // Closed boxes: triangles that only touch a neighbour's box still meet it.
    CGAL::box_self_intersection_d(subject_boxes.begin(), subject_boxes.end(), check, kCutoff,
                                  CGAL::Box_intersection_d::CLOSED);
    if (!others.empty() && !subject_boxes.empty())
      CGAL::box_intersection_d(subject_boxes.begin(), subject_boxes.end(), others.begin(),
                               others.end(), check, kCutoff, CGAL::Box_intersection_d::CLOSED,
                               CGAL::Box_intersection_d::BIPARTITE);
  } catch (const Stop&) {
    return true;
  }
  return false;
}

}  // namespace

std::vector<std::array<double, 2>> loop_crossings(
    std::span<const std::vector<std::array<double, 2>>> loops) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  struct Segment {
    std::size_t loop, index;
  };
  std::vector<Segment> segments;
  std::vector<Box> boxes;
  const auto end = [&](const Segment& s, std::size_t k) {
    const std::vector<std::array<double, 2>>& loop = loops[s.loop];
    const auto& p = loop[(s.index + k) % loop.size()];
    return K::Point_2(p[0], p[1]);
  };
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const std::size_t n = loops[l].size();
    if (n < 2) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = loops[l][i];
      const auto& b = loops[l][(i + 1) % n];
      double lo[2] = {std::min(a[0], b[0]), std::min(a[1], b[1])};
      double hi[2] = {std::max(a[0], b[0]), std::max(a[1], b[1])};
      boxes.emplace_back(lo, hi, segments.size());
      segments.push_back({l, i});
    }
  }
  std::vector<bool> crosses(segments.size(), false);
  const auto check = [&](const Box& x, const Box& y) {
    const Segment &s = segments[x.info()], &t = segments[y.info()];
    if (s.loop == t.loop) {
      const std::size_t n = loops[s.loop].size();
      if ((s.index + 1) % n == t.index || (t.index + 1) % n == s.index) return;
    }
    if (CGAL::do_intersect(K::Segment_2(end(s, 0), end(s, 1)), K::Segment_2(end(t, 0), end(t, 1))))
      crosses[x.info()] = crosses[y.info()] = true;
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), check, std::ptrdiff_t(10),
                                CGAL::Box_intersection_d::CLOSED);
  std::vector<std::array<double, 2>> middles;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (!crosses[i]) continue;
    const K::Point_2 a = end(segments[i], 0), b = end(segments[i], 1);
    middles.push_back({0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y())});
  }
  return middles;
}

struct SurfaceAround::Index {
  Index(const std::vector<Vec3>& positions, std::span<const Triangle> around)
      : planes(positions, around) {
    for (std::size_t i = 0; i < around.size(); ++i)
      boxes.push_back(bounding_box(positions, around.subspan(i, 1)));
    grid.build(boxes);
  }
  std::vector<BoundingBox> boxes;
  BoxIndex grid;
  PlanesOf planes;
};

SurfaceAround::SurfaceAround(const std::vector<Vec3>& positions, std::span<const Triangle> around)
    : positions_(positions), around_(around), index_(std::make_unique<Index>(positions, around)) {}

SurfaceAround::~SurfaceAround() = default;

bool SurfaceAround::crossed_by(std::span<const Triangle> patch) {
  // The patch's own pairs and degenerate triangles, as patch_crosses finds them.
  if (patch_crosses(positions_, patch, {})) return true;
  // Then each patch triangle against the triangles around whose boxes meet
  // its box (closed boxes, as the sweep's): the pairs the sweep tests.
  Index& index = *index_;
  for (const Triangle& t : patch) {
    const BoundingBox box = bounding_box(positions_, std::span<const Triangle>(&t, 1));
    const Plane plane = plane_of(positions_, t);  // not degenerate: patch_crosses said so
    for (const std::size_t k : index.grid.meeting(box, index.boxes)) {
      if (!index.planes.degenerate(k) &&
          triangles_cross(positions_, t, plane, around_[k], index.planes[k]))
        return true;
    }
  }
  return false;
}

bool patch_crosses(const std::vector<Vec3>& positions, std::span<const Triangle> patch,
                   std::span<const Triangle> around) {
  std::vector<Triangle> all(patch.begin(), patch.end());
  all.insert(all.end(), around.begin(), around.end());
  std::vector<bool> subject(all.size(), false);
  std::fill(subject.begin(), subject.begin() + static_cast<std::ptrdiff_t>(patch.size()), true);
  return sweep(positions, all, subject, [](std::size_t, std::size_t) { return true; });
}

std::vector<std::pair<std::size_t, std::size_t>> crossing_pairs(const std::vector<Vec3>& positions,
                                                                std::span<const Triangle> triangles,
                                                                const std::vector<bool>& subject) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  sweep(positions, triangles, subject, [&](std::size_t i, std::size_t k) {
    pairs.emplace_back(std::min(i, k), std::max(i, k));
    return false;
  });
  // CGAL's box intersection reports pairs in an order that depends on its
  // default random generator, so on every box intersection run before.
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

bool find_crossing_pair(const std::vector<Vec3>& positions, std::span<const Triangle> triangles,
                        const std::vector<bool>& subject,
                        const std::function<bool(std::size_t, std::size_t)>& found,
                        std::span<const BoundingBox> boxes) {
  return sweep(positions, triangles, subject, found, boxes);
}

std::vector<std::size_t> crossing_triangles(const std::vector<Vec3>& positions,
                                            std::span<const Triangle> triangles,
                                            const std::vector<bool>& subject,
                                            std::span<const BoundingBox> boxes) {
  std::vector<bool> crossing(triangles.size(), false);
  sweep(
      positions, triangles, subject,
      [&](std::size_t i, std::size_t k) {
        crossing[i] = crossing[k] = true;
        return false;
      },
      boxes);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < triangles.size(); ++i)
    if (crossing[i]) out.push_back(i);
  return out;
}

namespace {

// Where the edges of `a` pass through `b` (strictly from one side of its
// plane to the other, inside it up to rounding).
void edges_through(const std::vector<Vec3>& positions, const Triangle& a, const Triangle& b,
                   std::vector<Vec3>& out) {
  const Vec3 &b0 = positions[b[0]], &b1 = positions[b[1]], &b2 = positions[b[2]];
  const Vec3 normal = cross(b1 - b0, b2 - b0);
  const double area2 = dot(normal, normal);
  if (!(area2 > 0)) return;
  for (int i = 0; i < 3; ++i) {
    const Vec3 &p = positions[a[i]], &q = positions[a[(i + 1) % 3]];
    const double dp = dot(p - b0, normal), dq = dot(q - b0, normal);
    if (!((dp < 0 && dq > 0) || (dp > 0 && dq < 0))) continue;
    const Vec3 x = p + (q - p) * (dp / (dp - dq));
    // Barycentric coordinates of x in b, each the share of one corner.
    const double u = dot(cross(b2 - b1, x - b1), normal) / area2;
    const double v = dot(cross(b0 - b2, x - b2), normal) / area2;
    const double w = 1 - u - v;
    constexpr double kSlack = 1e-9;
    if (u >= -kSlack && v >= -kSlack && w >= -kSlack) out.push_back(x);
  }
}

Vec3 centroid(const std::vector<Vec3>& positions, const Triangle& t) {
  return (positions[t[0]] + positions[t[1]] + positions[t[2]]) * (1.0 / 3);
}

}  // namespace

std::vector<Vec3> crossing_points(const std::vector<Vec3>& positions,
                                  std::span<const Triangle> triangles) {
  std::vector<Vec3> points;
  const std::vector<bool> all(triangles.size(), true);
  for (const auto& [i, k] : crossing_pairs(positions, triangles, all)) {
    std::vector<Vec3> ends;
    if (i != k) {
      edges_through(positions, triangles[i], triangles[k], ends);
      edges_through(positions, triangles[k], triangles[i], ends);
    }
    if (ends.empty()) {  // degenerate, folded flat, or met only at a corner
      points.push_back((centroid(positions, triangles[i]) + centroid(positions, triangles[k])) *
                       0.5);
      continue;
    }
    Vec3 sum{0, 0, 0};
    for (const Vec3& e : ends) sum = sum + e;
    points.push_back(sum * (1.0 / static_cast<double>(ends.size())));
  }
  return points;
}

std::vector<Vec3> contact_points(const std::vector<Vec3>& positions,
                                 std::span<const Triangle> triangles,
                                 const std::vector<std::uint32_t>& part, double gap) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  std::vector<Box> boxes;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    if (is_degenerate(positions, triangles[i])) continue;
    const BoundingBox b = bounding_box(positions, triangles.subspan(i, 1)).grown({gap, gap, gap});
    double lo[3] = {b.min.x, b.min.y, b.min.z}, hi[3] = {b.max.x, b.max.y, b.max.z};
    boxes.emplace_back(lo, hi, i);
  }
  // Each triangle's corners, edge middles and centroid, each taken once.
  constexpr int kSamples = 7;
  std::vector<std::uint8_t> taken(triangles.size(), 0);
  std::vector<Vec3> points;
  const auto sample = [&](std::size_t t, int s) {
    const Triangle& tri = triangles[t];
    if (s < 3) return positions[tri[s]];
    if (s < 6) return (positions[tri[s - 3]] + positions[tri[(s - 2) % 3]]) * 0.5;
    return centroid(positions, tri);
  };
  const auto near = [&](std::size_t from, std::size_t to) {
    const K::Triangle_3 other(point(positions, triangles[to][0]),
                              point(positions, triangles[to][1]),
                              point(positions, triangles[to][2]));
    for (int s = 0; s < kSamples; ++s) {
      if (taken[from] & (1u << s)) continue;
      const Vec3 p = sample(from, s);
      if (CGAL::squared_distance(K::Point_3(p.x, p.y, p.z), other) > gap * gap) continue;
      taken[from] |= static_cast<std::uint8_t>(1u << s);
      points.push_back(p);
    }
  };
  const auto check = [&](const Box& a, const Box& b) {
    if (part[a.info()] == part[b.info()]) return;
    near(a.info(), b.info());
    near(b.info(), a.info());
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), check, std::ptrdiff_t(10),
                                CGAL::Box_intersection_d::CLOSED);
  return points;
}

std::vector<Vec3> crossing_or_contact_points(const Mesh& mesh, double gap) {
  std::vector<Vec3> points = crossing_points(mesh.positions, mesh.triangles);
  std::vector<std::uint32_t> vertex_component;
  measure_topology(mesh, build_edges(mesh), &vertex_component);
  std::vector<std::uint32_t> component;
  component.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) component.push_back(vertex_component[t[0]]);
  const std::vector<Vec3> contacts = contact_points(mesh.positions, mesh.triangles, component, gap);
  points.insert(points.end(), contacts.begin(), contacts.end());
  return points;
}

}  // namespace ergc::decoder
