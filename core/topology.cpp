#include "core/topology.h"

#include <algorithm>
#include <sstream>

namespace ergc {
namespace {

// Index (0..2) of vertex v in triangle tri; the caller knows it is there.
int corner_of(const Triangle& tri, VertexIndex v) { return tri[0] == v ? 0 : tri[1] == v ? 1 : 2; }

// True when triangle t traverses edge e from its smaller to its larger endpoint.
bool runs_forward(const Mesh& mesh, const MeshEdges& edges, FaceIndex t, EdgeIndex e) {
  for (int i = 0; i < 3; ++i) {
    if (edges.triangle_edges[t][i] == e) return mesh.triangles[t][i] == edges.endpoints[e][0];
  }
  return false;
}

}  // namespace

std::string TopologyReport::defects() const {
  std::ostringstream out;
  const char* sep = "";
  auto add = [&](std::size_t n, const char* what) {
    if (n == 0) return;
    out << sep << n << ' ' << what;
    sep = ", ";
  };
  if (faces == 0) return "the mesh has no faces";
  add(boundary_edges, "boundary edges");
  add(boundary_loops, "boundary loops (holes)");
  add(nonmanifold_edges, "non-manifold edges");
  add(nonmanifold_vertices, "non-manifold vertices");
  add(repeated_index_faces, "faces with a repeated vertex");
  if (!orientable) {
    out << sep << "not orientable";
    sep = ", ";
  }
  return out.str();
}

TopologyReport measure_topology(const Mesh& mesh) {
  return measure_topology(mesh, build_edges(mesh));
}

TopologyReport measure_topology(const Mesh& mesh, const MeshEdges& edges) {
  TopologyReport report;
  const std::size_t vertex_count = mesh.positions.size();
  const std::size_t face_count = mesh.triangles.size();
  report.vertices = vertex_count;
  report.faces = face_count;
  report.edges = edges.edge_count();
  report.bounding_box = mesh.bounding_box();
  report.repeated_index_faces = edges.degenerate_triangles.size();

  std::vector<char> referenced(vertex_count, 0);
  for (const Triangle& tri : mesh.triangles) {
    for (VertexIndex v : tri) referenced[v] = 1;
    const Vec3 n = cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
                         mesh.positions[tri[2]] - mesh.positions[tri[0]]);
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] || dot(n, n) == 0.0) {
      ++report.degenerate_faces;
    }
  }
  report.unreferenced_vertices =
      vertex_count - static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), 1));

  // Components join vertices through edges (two spheres sharing a vertex are one).
  UnionFind vertex_sets(vertex_count);
  UnionFind boundary_sets(vertex_count);
  std::vector<char> on_boundary(vertex_count, 0);
  std::vector<char> nonmanifold_vertex(vertex_count, 0);
  for (const Triangle& tri : mesh.triangles) {
    vertex_sets.unite(tri[0], tri[1]);
    vertex_sets.unite(tri[1], tri[2]);
  }
  // Fans: corners around a vertex joined across the manifold edges at it. A
  // vertex with more than one fan is pinched.
  UnionFind corner_sets(3 * face_count);
  for (EdgeIndex e = 0; e < edges.edge_count(); ++e) {
    const auto [a, b] = edges.endpoints[e];
    const std::uint32_t count = edges.face_count[e];
    if (count == 1) {
      ++report.boundary_edges;
      boundary_sets.unite(a, b);
      on_boundary[a] = on_boundary[b] = 1;
    } else if (count > 2) {
      ++report.nonmanifold_edges;
      nonmanifold_vertex[a] = nonmanifold_vertex[b] = 1;
    } else {
      const auto [t0, t1] = edges.faces[e];
      for (VertexIndex v : {a, b}) {
        corner_sets.unite(3 * t0 + corner_of(mesh.triangles[t0], v),
                          3 * t1 + corner_of(mesh.triangles[t1], v));
      }
    }
  }
  std::vector<std::uint32_t> fan_of(vertex_count, kNoIndex);
  for (FaceIndex t = 0; t < face_count; ++t) {
    for (int i = 0; i < 3; ++i) {
      const VertexIndex v = mesh.triangles[t][i];
      const std::uint32_t fan = corner_sets.find(3 * t + i);
      if (fan_of[v] == kNoIndex) {
        fan_of[v] = fan;
      } else if (fan_of[v] != fan) {
        nonmanifold_vertex[v] = 1;
      }
    }
  }
  report.nonmanifold_vertices =
      static_cast<std::size_t>(std::count(nonmanifold_vertex.begin(), nonmanifold_vertex.end(), 1));

  // Orientability: propagate a flip bit over manifold edges; a contradiction
  // means no choice of flips makes the component consistent.
  std::vector<signed char> flip(face_count, -1);
  std::vector<char> component_orientable(face_count, 1);
  std::vector<FaceIndex> stack;
  for (FaceIndex seed = 0; seed < face_count; ++seed) {
    if (flip[seed] != -1) continue;
    flip[seed] = 0;
    stack.push_back(seed);
    bool ok = true;
    while (!stack.empty()) {
      const FaceIndex t = stack.back();
      stack.pop_back();
      for (EdgeIndex e : edges.triangle_edges[t]) {
        if (e == kNoIndex || edges.face_count[e] != 2) continue;
        const FaceIndex u = edges.faces[e][0] == t ? edges.faces[e][1] : edges.faces[e][0];
        const bool same_way = runs_forward(mesh, edges, t, e) == runs_forward(mesh, edges, u, e);
        const signed char wanted = static_cast<signed char>(flip[t] ^ (same_way ? 1 : 0));
        if (flip[u] == -1) {
          flip[u] = wanted;
          stack.push_back(u);
        } else if (flip[u] != wanted) {
          ok = false;
        }
      }
    }
    if (!ok) component_orientable[seed] = 0;
  }
  for (EdgeIndex e = 0; e < edges.edge_count(); ++e) {
    if (edges.face_count[e] != 2) continue;
    const auto [t0, t1] = edges.faces[e];
    if (runs_forward(mesh, edges, t0, e) == runs_forward(mesh, edges, t1, e)) {
      ++report.inconsistent_edges;
    }
  }

  // Per component sums, named by the component's first triangle.
  std::vector<std::uint32_t> component_of_root(vertex_count, kNoIndex);
  auto component_index = [&](VertexIndex v) -> ComponentTopology& {
    const std::uint32_t root = vertex_sets.find(v);
    if (component_of_root[root] == kNoIndex) {
      component_of_root[root] = static_cast<std::uint32_t>(report.components.size());
      report.components.emplace_back();
    }
    return report.components[component_of_root[root]];
  };
  for (FaceIndex t = 0; t < face_count; ++t) {
    ComponentTopology& c = component_index(mesh.triangles[t][0]);
    if (c.faces == 0) c.first_face = t;
    ++c.faces;
  }
  for (VertexIndex v = 0; v < vertex_count; ++v) {
    if (!referenced[v]) continue;
    ComponentTopology& c = component_index(v);
    ++c.vertices;
    if (nonmanifold_vertex[v]) c.manifold = false;
    if (on_boundary[v] && boundary_sets.find(v) == v) ++c.boundary_loops;
  }
  for (EdgeIndex e = 0; e < edges.edge_count(); ++e) ++component_index(edges.endpoints[e][0]).edges;
  for (FaceIndex t : edges.degenerate_triangles)
    component_index(mesh.triangles[t][0]).manifold = false;
  for (FaceIndex seed = 0; seed < face_count; ++seed) {
    if (!component_orientable[seed]) component_index(mesh.triangles[seed][0]).orientable = false;
  }

  report.genus = 0;
  for (ComponentTopology& c : report.components) {
    c.euler =
        static_cast<long>(c.vertices) - static_cast<long>(c.edges) + static_cast<long>(c.faces);
    report.euler += c.euler;
    report.boundary_loops += c.boundary_loops;
    if (c.manifold && c.orientable) {
      c.genus = (2 - c.euler - static_cast<long>(c.boundary_loops)) / 2;
      if (report.genus) *report.genus += *c.genus;
    } else {
      report.genus.reset();
    }
    report.orientable = report.orientable && c.orientable;
  }
  if (report.components.empty()) report.genus.reset();
  report.manifold = report.nonmanifold_edges == 0 && report.nonmanifold_vertices == 0 &&
                    report.repeated_index_faces == 0;
  report.closed = report.manifold && report.boundary_edges == 0 && face_count > 0;
  report.consistently_oriented = report.inconsistent_edges == 0;
  return report;
}

}  // namespace ergc
