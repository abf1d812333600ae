#include "decoder/patch_crossing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>

namespace ergc::decoder {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

BoundingBox box_of(const std::vector<Vec3>& positions, const Triangle& t) {
  BoundingBox b;
  for (const VertexIndex v : t) b.extend(positions[v]);
  return b;
}

K::Point_3 point(const std::vector<Vec3>& positions, VertexIndex v) {
  return {positions[v].x, positions[v].y, positions[v].z};
}

bool is_degenerate(const std::vector<Vec3>& positions, const Triangle& t) {
  return t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
         CGAL::collinear(point(positions, t[0]), point(positions, t[1]), point(positions, t[2]));
}

// Whether two triangles meet anywhere but in what they share, by the rules
// of CGAL's Polygon_mesh_processing::self_intersections (so a patch accepted
// here is not reported there): with a shared edge, only when they are
// coplanar and fold onto each other; with a shared vertex, when the edge
// opposite it in either one meets the other; else when they intersect at all.
bool triangles_cross(const std::vector<Vec3>& positions, const Triangle& a, const Triangle& b) {
  int shared = 0, ia = 0, ib = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) ++shared, ia = i, ib = j;
  const K::Triangle_3 ta(point(positions, a[0]), point(positions, a[1]), point(positions, a[2]));
  const K::Triangle_3 tb(point(positions, b[0]), point(positions, b[1]), point(positions, b[2]));
  if (ta.is_degenerate() || tb.is_degenerate()) return false;
  if (shared == 3) return false;  // the same triangle twice: not a crossing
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
    const K::Point_3 ps = point(positions, edge[0]), pt = point(positions, edge[1]),
                     pa = point(positions, apex_a), pb = point(positions, apex_b);
    return CGAL::coplanar(ps, pt, pa, pb) &&
           CGAL::coplanar_orientation(ps, pt, pa, pb) == CGAL::POSITIVE;
  }
  if (shared == 1) {
    const K::Segment_3 opposite_a(point(positions, a[(ia + 1) % 3]),
                                  point(positions, a[(ia + 2) % 3]));
    const K::Segment_3 opposite_b(point(positions, b[(ib + 1) % 3]),
                                  point(positions, b[(ib + 2) % 3]));
    return CGAL::do_intersect(ta, opposite_b) || CGAL::do_intersect(tb, opposite_a);
  }
  return CGAL::do_intersect(ta, tb);
}

// Calls found(i, k) for each crossing pair of triangles[i], triangles[k]
// with at least one of them a subject, until it returns true (then true).
// CGAL's box intersection finds the pairs whose boxes meet.
template <class Found>
bool sweep(const std::vector<Vec3>& positions, std::span<const Triangle> triangles,
           const std::vector<bool>& subject, Found found) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  std::vector<Box> subjects, others;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const BoundingBox b = box_of(positions, triangles[i]);
    double lo[3] = {b.min.x, b.min.y, b.min.z}, hi[3] = {b.max.x, b.max.y, b.max.z};
    (subject[i] ? subjects : others).emplace_back(lo, hi, i);
  }
  struct Stop {};
  // CGAL reports a degenerate face as crossing itself; so does this.
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    if (subject[i] && is_degenerate(positions, triangles[i]) && found(i, i)) return true;
  }
  const auto check = [&](const Box& a, const Box& b) {
    if (triangles_cross(positions, triangles[a.info()], triangles[b.info()]) &&
        found(a.info(), b.info()))
      throw Stop{};
  };
  try {
    // Closed boxes: triangles that only touch a neighbour's box still meet it.
    CGAL::box_self_intersection_d(subjects.begin(), subjects.end(), check, std::ptrdiff_t(10),
                                  CGAL::Box_intersection_d::CLOSED);
    if (!others.empty() && !subjects.empty())
      CGAL::box_intersection_d(subjects.begin(), subjects.end(), others.begin(), others.end(),
                               check, std::ptrdiff_t(10), CGAL::Box_intersection_d::CLOSED,
                               CGAL::Box_intersection_d::BIPARTITE);
  } catch (const Stop&) {
    return true;
  }
  return false;
}

}  // namespace

bool patch_crosses(const std::vector<Vec3>& positions, std::span<const Triangle> patch,
                   std::span<const Triangle> around) {
  std::vector<Triangle> all(patch.begin(), patch.end());
  all.insert(all.end(), around.begin(), around.end());
  std::vector<bool> subject(all.size(), false);
  std::fill(subject.begin(), subject.begin() + static_cast<std::ptrdiff_t>(patch.size()), true);
  return sweep(positions, all, subject, [](std::size_t, std::size_t) { return true; });
}

std::vector<std::size_t> crossing_triangles(const std::vector<Vec3>& positions,
                                            std::span<const Triangle> triangles,
                                            const std::vector<bool>& subject) {
  std::vector<bool> crossing(triangles.size(), false);
  sweep(positions, triangles, subject, [&](std::size_t i, std::size_t k) {
    crossing[i] = crossing[k] = true;
    return false;
  });
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < triangles.size(); ++i)
    if (crossing[i]) out.push_back(i);
  return out;
}

}  // namespace ergc::decoder
