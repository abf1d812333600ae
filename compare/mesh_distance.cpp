#include "compare/mesh_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <random>
#include <vector>

namespace ergc::compare {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle3 = K::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle3>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

Point to_point(const Vec3& p) { return {p.x, p.y, p.z}; }

std::vector<Triangle3> triangles_of(const Mesh& m) {
  std::vector<Triangle3> out;
  out.reserve(m.triangles.size());
  for (const Triangle& t : m.triangles) {
    Triangle3 tri(to_point(m.positions[t[0]]), to_point(m.positions[t[1]]),
                  to_point(m.positions[t[2]]));
    if (!tri.is_degenerate()) out.push_back(tri);
  }
  return out;
}

// Every referenced vertex, then `count` points uniform by area.
std::vector<Point> samples_of(const Mesh& m, const std::vector<Triangle3>& tris,
                              std::size_t count) {
  std::vector<Point> out;
  std::vector<char> used(m.positions.size(), 0);
  for (const Triangle& t : m.triangles) {
    for (VertexIndex v : t) used[v] = 1;
  }
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    if (used[v]) out.push_back(to_point(m.positions[v]));
  }
  std::vector<double> cumulative;
  cumulative.reserve(tris.size());
  double total = 0;
  for (const Triangle3& t : tris) cumulative.push_back(total += std::sqrt(t.squared_area()));
  std::mt19937_64 random(20240613);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t k = 0; k < count && total > 0; ++k) {
    const double pick = unit(random) * total;
    const std::size_t i = std::min<std::size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
        tris.size() - 1);
    double r1 = unit(random), r2 = unit(random);
    if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;
    const Triangle3& t = tris[i];
    out.push_back(t[0] + (t[1] - t[0]) * r1 + (t[2] - t[0]) * r2);
  }
  return out;
}

// Largest and summed distance from the points to the tree's surface.
std::array<double, 2> one_side(const std::vector<Point>& points, const Tree& tree) {
  double largest = 0, sum = 0;
  for (const Point& p : points) {
    const double d = std::sqrt(tree.squared_distance(p));
    largest = std::max(largest, d);
    sum += d;
  }
  return {largest, sum};
}

}  // namespace

Expected<DistanceReport> mesh_distance(const Mesh& a, const Mesh& b, std::size_t samples_per_mesh) {
  const std::vector<Triangle3> ta = triangles_of(a), tb = triangles_of(b);
  if (ta.empty() || tb.empty()) {
    return usage_error("compare: both meshes need a triangle of non-zero area");
  }
  Tree tree_a(ta.begin(), ta.end()), tree_b(tb.begin(), tb.end());
  tree_a.accelerate_distance_queries();
  tree_b.accelerate_distance_queries();
  const std::vector<Point> sa = samples_of(a, ta, samples_per_mesh);
  const std::vector<Point> sb = samples_of(b, tb, samples_per_mesh);
  const auto ab = one_side(sa, tree_b);
  const auto ba = one_side(sb, tree_a);
  DistanceReport r;
  r.a_to_b = ab[0];
  r.b_to_a = ba[0];
  r.hausdorff = std::max(ab[0], ba[0]);
  r.samples = sa.size() + sb.size();
  r.mean = (ab[1] + ba[1]) / static_cast<double>(r.samples);
  return r;
}

std::optional<bool> self_intersects(const Mesh& mesh) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  try {
    std::vector<Point> points;
    points.reserve(mesh.positions.size());
    for (const Vec3& p : mesh.positions) points.push_back(to_point(p));
    std::vector<std::array<std::size_t, 3>> faces;
    faces.reserve(mesh.triangles.size());
    for (const Triangle& t : mesh.triangles) faces.push_back({t[0], t[1], t[2]});
    if (!PMP::is_polygon_soup_a_polygon_mesh(faces)) return std::nullopt;
    CGAL::Surface_mesh<Point> sm;
    PMP::polygon_soup_to_polygon_mesh(points, faces, sm);
    return PMP::does_self_intersect<CGAL::Parallel_if_available_tag>(sm);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace ergc::compare
