#include "repair/mesh_repair.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <iterator>
#include <optional>
#include <vector>

#include "core/connectivity.h"
#include "core/orientation.h"
#include "core/topology.h"

namespace ergc::repair {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Polygon = std::vector<std::size_t>;

// True when `after` is `before` read backwards (same corners, other winding).
bool is_reversed(const Polygon& before, const Polygon& after) {
  if (before.size() != after.size() || before.size() < 3) return false;
  const auto start = std::find(after.begin(), after.end(), before[0]);
  if (start == after.end()) return false;
  const std::size_t n = before.size(), s = static_cast<std::size_t>(start - after.begin());
  return after[(s + n - 1) % n] == before[1];
}

// The surface of an oriented soup of triangles whose edges and vertices are
// all manifold, built in linear time straight from its edges; nothing when
// two triangles of an edge run it the same way. CGAL's
// polygon_soup_to_polygon_mesh finds each face's half-edges by walking
// around its vertices, which is quadratic at a vertex of high valence.
std::optional<SurfaceMesh> manifold_surface(const std::vector<Point>& points,
                                            const std::vector<Polygon>& polygons) {
  using Halfedge = SurfaceMesh::Halfedge_index;
  Mesh soup;
  soup.positions.resize(points.size());
  for (const Polygon& p : polygons) {
    soup.triangles.push_back({static_cast<VertexIndex>(p[0]), static_cast<VertexIndex>(p[1]),
                              static_cast<VertexIndex>(p[2])});
  }
  const MeshEdges edges = build_edges(soup);
  if (!edges.degenerate_triangles.empty() || edges.same_direction_edges > 0) return std::nullopt;
  SurfaceMesh surface;
  surface.reserve(points.size(), edges.edge_count(), soup.triangles.size());
  for (const Point& p : points) surface.add_vertex(p);
  std::vector<Halfedge> forward(edges.edge_count());  // each edge's half from its smaller end
  for (EdgeIndex e = 0; e < edges.edge_count(); ++e) {
    if (edges.face_count[e] > 2) return std::nullopt;
    forward[e] = surface.add_edge(SurfaceMesh::Vertex_index(edges.endpoints[e][0]),
                                  SurfaceMesh::Vertex_index(edges.endpoints[e][1]));
  }
  for (FaceIndex t = 0; t < soup.triangles.size(); ++t) {
    const SurfaceMesh::Face_index f = surface.add_face();
    std::array<Halfedge, 3> sides;
    for (int i = 0; i < 3; ++i) {
      const EdgeIndex e = edges.triangle_edges[t][i];
      const bool runs_forward = soup.triangles[t][i] == edges.endpoints[e][0];
      sides[i] = runs_forward ? forward[e] : surface.opposite(forward[e]);
      surface.set_face(sides[i], f);
    }
    for (int i = 0; i < 3; ++i) surface.set_next(sides[i], sides[(i + 1) % 3]);
    surface.set_halfedge(f, sides[0]);
  }
  // Border half-edges chain through their vertices (one border fan each, the
  // vertices being manifold); a vertex's half-edge is a border one if it has any.
  std::vector<Halfedge> border_from(points.size());
  for (const Halfedge h : surface.halfedges()) {
    if (surface.is_border(h)) border_from[surface.source(h)] = h;
  }
  for (const Halfedge h : surface.halfedges()) {
    const SurfaceMesh::Vertex_index v = surface.target(h);
    if (surface.is_border(h)) {
      if (border_from[v] == Halfedge()) return std::nullopt;
      surface.set_next(h, border_from[v]);
    }
    if (surface.halfedge(v) == Halfedge() || surface.is_border(h)) surface.set_halfedge(v, h);
  }
  if (!surface.is_valid(false)) return std::nullopt;
  return surface;
}
}  // namespace

Expected<Mesh> repair_mesh(const Mesh& mesh, RepairReport* report_out) {
  RepairReport report;
  std::vector<Point> points;
  points.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions) points.emplace_back(p.x, p.y, p.z);
  std::vector<Polygon> polygons;
  polygons.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) polygons.push_back({t[0], t[1], t[2]});

  try {
    report.welded_vertices = PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
    const std::size_t with_repeats = polygons.size();
    PMP::internal::simplify_polygons_in_polygon_soup<Kernel>(points, polygons, Kernel());
    PMP::internal::remove_invalid_polygons_in_polygon_soup(points, polygons);
    report.degenerate_faces_removed = with_repeats - polygons.size();
    report.duplicate_faces_removed =
        PMP::merge_duplicate_polygons_in_polygon_soup(points, polygons);
    report.isolated_vertices_removed =
        PMP::remove_isolated_points_in_polygon_soup(points, polygons);
    if (polygons.empty()) return topology_error("cannot repair: no face is left");

    // Judge the surface once duplicates are welded: an unwelded STL is all
    // boundary before and a closed surface after.
    Mesh welded;
    for (const Point& p : points) welded.positions.push_back({p.x(), p.y(), p.z()});
    for (const Polygon& polygon : polygons) {
      for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
        welded.triangles.push_back({static_cast<VertexIndex>(polygon[0]),
                                    static_cast<VertexIndex>(polygon[i]),
                                    static_cast<VertexIndex>(polygon[i + 1])});
      }
    }
    const TopologyReport before = measure_topology(welded);
    if (!before.orientable) {
      return topology_error(
          "cannot repair: the surface is not orientable (a Moebius band or "
          "Klein bottle has no consistent inside and outside)");
    }
    if (2 * before.boundary_edges > before.edges) {
      return topology_error("cannot repair: a triangle soup, not a surface (" +
                            std::to_string(before.boundary_edges) + " of " +
                            std::to_string(before.edges) + " edges are on a boundary)");
    }

    const bool triangles_only = std::all_of(polygons.begin(), polygons.end(),
                                            [](const Polygon& p) { return p.size() == 3; });
    if (triangles_only && before.nonmanifold_edges == 0 && before.nonmanifold_vertices == 0) {
      // A manifold soup only needs its windings made to agree, which takes
      // linear time here; CGAL's orient_polygon_soup keeps a sorted set per
      // vertex and is quadratic at a vertex of high valence.
      const MeshEdges edges = build_edges(welded);
      std::vector<std::uint8_t> flips;
      propagate_orientation(welded, edges, flips);
      for (std::size_t i = 0; i < polygons.size(); ++i) {
        if (flips[i] == 1) {
          std::reverse(polygons[i].begin(), polygons[i].end());
          ++report.flipped_faces;
        }
      }
    } else {
      const std::vector<Polygon> unoriented = polygons;
      const std::size_t points_before = points.size();
      PMP::orient_polygon_soup(points, polygons);
      report.nonmanifold_vertices_split = points.size() - points_before;
      for (std::size_t i = 0; i < polygons.size(); ++i) {
        if (is_reversed(unoriented[i], polygons[i])) ++report.flipped_faces;
      }
    }

    SurfaceMesh surface;
    std::optional<SurfaceMesh> built;
    if (std::all_of(polygons.begin(), polygons.end(),
                    [](const Polygon& p) { return p.size() == 3; })) {
      built = manifold_surface(points, polygons);
    }
    if (built) {
      surface = std::move(*built);
    } else {
      PMP::polygon_soup_to_polygon_mesh(points, polygons, surface);
    }
    std::vector<SurfaceMesh::Halfedge_index> holes;
    PMP::extract_boundary_cycles(surface, std::back_inserter(holes));
    for (SurfaceMesh::Halfedge_index h : holes) {
      std::vector<SurfaceMesh::Face_index> patch_faces;
      std::vector<SurfaceMesh::Vertex_index> patch_vertices;
      const auto result = PMP::triangulate_refine_and_fair_hole(
          surface, h, std::back_inserter(patch_faces), std::back_inserter(patch_vertices));
      ++report.holes_filled;
      report.hole_faces_added += patch_faces.size();
      if (!std::get<0>(result)) ++report.holes_unfaired;
    }
    // What CGAL could not triangulate (a boundary it finds degenerate) gets a
    // fan around a new vertex at its centroid: always a valid disk.
    holes.clear();
    PMP::extract_boundary_cycles(surface, std::back_inserter(holes));
    for (SurfaceMesh::Halfedge_index h : holes) {
      std::vector<std::pair<SurfaceMesh::Vertex_index, SurfaceMesh::Vertex_index>> rim;
      double x = 0, y = 0, z = 0;
      for (SurfaceMesh::Halfedge_index b : CGAL::halfedges_around_face(h, surface)) {
        rim.emplace_back(surface.source(b), surface.target(b));
        const Point& p = surface.point(surface.source(b));
        x += p.x();
        y += p.y();
        z += p.z();
      }
      const double n = static_cast<double>(rim.size());
      const SurfaceMesh::Vertex_index centre = surface.add_vertex(Point(x / n, y / n, z / n));
      for (const auto& [from, to] : rim) {
        if (surface.add_face(from, to, centre) == SurfaceMesh::null_face()) {
          return topology_error("repair could not close a hole of " + std::to_string(rim.size()) +
                                " edges");
        }
      }
      report.hole_faces_added += rim.size();
      ++report.holes_unfaired;
    }

    Mesh repaired;
    std::vector<VertexIndex> index_of(surface.number_of_vertices() +
                                      surface.number_of_removed_vertices());
    for (SurfaceMesh::Vertex_index v : surface.vertices()) {
      index_of[v] = static_cast<VertexIndex>(repaired.positions.size());
      const Point& p = surface.point(v);
      repaired.positions.push_back({p.x(), p.y(), p.z()});
    }
    for (SurfaceMesh::Face_index f : surface.faces()) {
      Triangle t{};
      int corner = 0;
      for (SurfaceMesh::Vertex_index v : CGAL::vertices_around_face(surface.halfedge(f), surface)) {
        if (corner < 3) t[corner] = index_of[v];
        ++corner;
      }
      if (corner != 3)
        return internal_error("repair left a face with " + std::to_string(corner) + " corners");
      repaired.triangles.push_back(t);
    }
    const TopologyReport after = measure_topology(repaired);
    if (!after.is_closed_orientable_manifold()) {
      return topology_error("repair could not close the surface: " + after.defects());
    }
    if (report_out) *report_out = report;
    return repaired;
  } catch (const std::exception& e) {
    return internal_error(std::string("repair failed: ") + e.what());
  }
}

}  // namespace ergc::repair
