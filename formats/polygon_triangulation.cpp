#include "formats/polygon_triangulation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <exception>
#include <utility>

namespace ergc::formats {
namespace {

struct Point2 {
  double x, y;
};

double cross2(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

Vec3 newell_normal(const std::vector<Vec3>& positions, std::span<const VertexIndex> corners) {
  Vec3 normal;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vec3& a = positions[corners[i]];
    const Vec3& b = positions[corners[(i + 1) % corners.size()]];
    normal.x += (a.y - b.y) * (a.z + b.z);
    normal.y += (a.z - b.z) * (a.x + b.x);
    normal.z += (a.x - b.x) * (a.y + b.y);
  }
  return normal;
}

void fan(std::span<const VertexIndex> corners, std::vector<Triangle>* triangles) {
  for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
    triangles->push_back({corners[0], corners[i], corners[i + 1]});
  }
}

// Projects onto the coordinate plane most orthogonal to `normal`, flipped so
// that the polygon winds counter-clockwise there.
std::vector<Point2> project(const std::vector<Vec3>& positions,
                            std::span<const VertexIndex> corners, const Vec3& normal) {
  const double ax = std::fabs(normal.x), ay = std::fabs(normal.y), az = std::fabs(normal.z);
  int drop = 2;
  if (ax >= ay && ax >= az) {
    drop = 0;
  } else if (ay >= az) {
    drop = 1;
  }
  const double sign = normal[drop] < 0 ? -1.0 : 1.0;
  std::vector<Point2> points;
  points.reserve(corners.size());
  for (const VertexIndex corner : corners) {
    const Vec3& p = positions[corner];
    if (drop == 0) {
      points.push_back({p.y * sign, p.z});
    } else if (drop == 1) {
      points.push_back({p.z * sign, p.x});
    } else {
      points.push_back({p.x * sign, p.y});
    }
  }
  return points;
}

bool inside_triangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

void ear_clip(std::span<const VertexIndex> corners, const std::vector<Point2>& points,
              std::vector<Triangle>* triangles) {
  std::vector<std::size_t> ring(corners.size());
  for (std::size_t i = 0; i < ring.size(); ++i) ring[i] = i;
  std::size_t misses = 0;
  std::size_t at = 0;
  while (ring.size() > 3) {
    if (misses >= ring.size()) {  // no ear left: not a simple polygon
      std::vector<VertexIndex> rest;
      rest.reserve(ring.size());
      for (const std::size_t i : ring) rest.push_back(corners[i]);
      fan(rest, triangles);
      return;
    }
    const std::size_t n = ring.size();
    const std::size_t prev = ring[(at + n - 1) % n], curr = ring[at % n], next = ring[(at + 1) % n];
    const Point2 &a = points[prev], &b = points[curr], &c = points[next];
    bool is_ear = cross2(a, b, c) > 0;
    for (std::size_t k = 0; is_ear && k < n; ++k) {
      const std::size_t other = ring[k];
      if (other == prev || other == curr || other == next) continue;
      const Point2& p = points[other];
      // Coincident points (a polygon touching itself) do not block an ear.
      if ((p.x == a.x && p.y == a.y) || (p.x == b.x && p.y == b.y) || (p.x == c.x && p.y == c.y)) {
        continue;
      }
      if (inside_triangle(p, a, b, c)) is_ear = false;
    }
    if (is_ear) {
      triangles->push_back({corners[prev], corners[curr], corners[next]});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(at % n));
      misses = 0;
      if (at >= ring.size()) at = 0;
    } else {
      ++misses;
      at = (at + 1) % n;
    }
  }
  triangles->push_back({corners[ring[0]], corners[ring[1]], corners[ring[2]]});
}

// A constrained Delaunay triangulation of the simple polygon `points`
// (counter-clockwise), as triangles of `corners`: O(n log n) expected, where
// ear clipping is quadratic. False, with nothing appended, when the polygon
// is not simple (edges that cross or touch, repeated points).
bool constrained_delaunay(std::span<const VertexIndex> corners, const std::vector<Point2>& points,
                          std::vector<Triangle>* triangles) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
  using Fbb = CGAL::Triangulation_face_base_with_info_2<int, Kernel>;  // nesting depth
  using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbb>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt =
      CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;
  const std::size_t n = corners.size();
  try {
    std::vector<std::pair<Kernel::Point_2, std::uint32_t>> located;
    located.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      located.emplace_back(Kernel::Point_2(points[i].x, points[i].y),
                           static_cast<std::uint32_t>(i));
    }
    Cdt cdt;
    cdt.insert(located.begin(), located.end());  // spatially sorted first
    if (cdt.number_of_vertices() != n || cdt.dimension() != 2) return false;
    std::vector<Cdt::Vertex_handle> vertex(n);
    for (const Cdt::Vertex_handle v : cdt.finite_vertex_handles()) vertex[v->info()] = v;
    for (std::size_t i = 0; i < n; ++i) cdt.insert_constraint(vertex[i], vertex[(i + 1) % n]);
    if (cdt.number_of_vertices() != n) return false;

    // Each face's nesting depth: how many constraints separate it from the
    // infinite face (CGAL's polygon-triangulation example). Inside a simple
    // polygon is depth one; a deeper face means the polygon winds over itself.
    for (const Cdt::Face_handle f : cdt.all_face_handles()) f->info() = -1;
    std::vector<Cdt::Edge> border;
    const auto flood = [&](Cdt::Face_handle start, int depth) {
      std::vector<Cdt::Face_handle> stack{start};
      while (!stack.empty()) {
        const Cdt::Face_handle f = stack.back();
        stack.pop_back();
        if (f->info() != -1) continue;
        f->info() = depth;
        for (int i = 0; i < 3; ++i) {
          if (f->neighbor(i)->info() != -1) continue;
          if (cdt.is_constrained({f, i})) {
            border.emplace_back(f, i);
          } else {
            stack.push_back(f->neighbor(i));
          }
        }
      }
    };
    flood(cdt.infinite_face(), 0);
    for (std::size_t k = 0; k < border.size(); ++k) {
      const auto [f, i] = border[k];
      if (f->neighbor(i)->info() == -1) flood(f->neighbor(i), f->info() + 1);
    }
    std::vector<Triangle> inside;
    inside.reserve(n - 2);
    for (const Cdt::Face_handle f : cdt.finite_face_handles()) {
      if (f->info() != 1) continue;
      inside.push_back({corners[f->vertex(0)->info()], corners[f->vertex(1)->info()],
                        corners[f->vertex(2)->info()]});
    }
    for (const Cdt::Face_handle f : cdt.finite_face_handles()) {
      if (f->info() > 1) return false;
    }
    if (inside.size() != n - 2) return false;  // what a simple polygon of n corners has
    triangles->insert(triangles->end(), inside.begin(), inside.end());
    return true;
  } catch (const std::exception&) {  // constraints that cross
    return false;
  }
}

}  // namespace

void triangulate_polygon(const std::vector<Vec3>& positions, std::span<const VertexIndex> corners,
                         std::vector<Triangle>* triangles) {
  assert(corners.size() >= 3);
  if (corners.size() == 3) {
    triangles->push_back({corners[0], corners[1], corners[2]});
    return;
  }
  const Vec3 normal = newell_normal(positions, corners);
  if (!(dot(normal, normal) > 0)) {
    fan(corners, triangles);
    return;
  }
  if (corners.size() > kMaxEarClippingCorners) {
    // A corner used twice makes the polygon not simple: fan it at once rather
    // than triangulate millions of points to find out.
    std::vector<bool> used(positions.size(), false);
    const bool repeats = std::any_of(corners.begin(), corners.end(), [&](VertexIndex v) {
      const bool seen = used[v];
      used[v] = true;
      return seen;
    });
    if (repeats || !constrained_delaunay(corners, project(positions, corners, normal), triangles)) {
      fan(corners, triangles);
    }
    return;
  }
  if (corners.size() == 4) {
    // Split along 0-2 unless that leaves a half turned against the quad,
    // which happens exactly when corner 1 or 3 is the reflex one.
    const Vec3& p0 = positions[corners[0]];
    const Vec3& p1 = positions[corners[1]];
    const Vec3& p2 = positions[corners[2]];
    const Vec3& p3 = positions[corners[3]];
    const bool split_02_ok =
        dot(cross(p1 - p0, p2 - p0), normal) > 0 && dot(cross(p2 - p0, p3 - p0), normal) > 0;
    if (split_02_ok) {
      triangles->push_back({corners[0], corners[1], corners[2]});
      triangles->push_back({corners[0], corners[2], corners[3]});
    } else {
      triangles->push_back({corners[1], corners[2], corners[3]});
      triangles->push_back({corners[1], corners[3], corners[0]});
    }
    return;
  }
  ear_clip(corners, project(positions, corners, normal), triangles);
}

std::size_t triangulate_polygons(const std::vector<Vec3>& positions, const PolygonList& polygons,
                                 std::vector<Triangle>* triangles) {
  std::size_t triangulated = 0;
  std::size_t corner = 0;
  if (polygons.corners.size() >= 2 * polygons.sizes.size()) {
    triangles->reserve(triangles->size() + polygons.corners.size() - 2 * polygons.sizes.size());
  }
  for (const std::uint32_t size : polygons.sizes) {
    assert(size >= 3 && corner + size <= polygons.corners.size());
    const std::span<const VertexIndex> face(polygons.corners.data() + corner, size);
    if (size == 3) {
      triangles->push_back({face[0], face[1], face[2]});
    } else {
      triangulate_polygon(positions, face, triangles);
      ++triangulated;
    }
    corner += size;
  }
  return triangulated;
}

}  // namespace ergc::formats
