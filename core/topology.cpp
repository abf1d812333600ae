#include "core/topology.h"

#include <algorithm>
#include <string>

#include "core/orientation.h"

namespace ergc {

// Built with strings alone: an ostringstream would link the iostream
// locale machinery, a sixth of the WebAssembly decoder.
std::string TopologyReport::defects() const {
  std::string out;
  auto add = [&](std::size_t n, const char* what) {
    if (n == 0) return;
    if (!out.empty()) out += ", ";
    out += std::to_string(n) + ' ' + what;
  };
  if (faces == 0) return "the mesh has no faces";
  add(boundary_edges, "boundary edges");
  add(boundary_loops, "boundary loops (holes)");
  add(nonmanifold_edges, "non-manifold edges");
  add(nonmanifold_vertices, "non-manifold vertices");
  add(repeated_index_faces, "faces with a repeated vertex");
  if (!orientable) out += out.empty() ? "not orientable" : ", not orientable";
  return out;
}

std::vector<long> sorted_genus(const TopologyReport& report) {
  std::vector<long> genus;
  genus.reserve(report.components.size());
  for (const ComponentTopology& c : report.components) genus.push_back(c.genus.value_or(-1));
  std::sort(genus.begin(), genus.end());
  return genus;
}

std::vector<long> sorted_genus(const OriginalStats& original) {
  std::vector<long> genus(original.genus_per_component.begin(), original.genus_per_component.end());
  std::sort(genus.begin(), genus.end());
  return genus;
}

bool same_topology(const TopologyReport& a, const TopologyReport& b) {
  return a.closed == b.closed && a.manifold == b.manifold && a.orientable == b.orientable &&
         a.boundary_loops == b.boundary_loops && a.euler == b.euler &&
         sorted_genus(a) == sorted_genus(b);
}

TopologyReport measure_topology(const Mesh& mesh) {
  return measure_topology(mesh, build_edges(mesh));
}

TopologyReport measure_topology(const Mesh& mesh, const MeshEdges& edges,
                                std::vector<std::uint32_t>* vertex_component_out) {
  TopologyReport report;
  const std::size_t vertex_count = mesh.positions.size();
  const std::size_t face_count = mesh.triangles.size();
  report.vertices = vertex_count;
  report.faces = face_count;
  report.edges = edges.edge_count();
  report.bounding_box = mesh.bounding_box();
  report.repeated_index_faces = edges.degenerate_triangles.size();
  report.inconsistent_edges = edges.same_direction_edges;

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

  // Components join vertices through edges (two spheres sharing a vertex are
  // one). Fans: corners around a vertex joined across the manifold edges at it;
  // a vertex with more than one fan is pinched. Both from one pass over edges.
  UnionFind vertex_sets(vertex_count);
  UnionFind corner_sets(3 * face_count);
  std::vector<char> nonmanifold_vertex(vertex_count, 0);
  std::vector<std::pair<VertexIndex, VertexIndex>> boundary;
  for (EdgeIndex e = 0; e < edges.edge_count(); ++e) {
    const auto [a, b] = edges.endpoints[e];
    vertex_sets.unite(a, b);
    const std::uint32_t count = edges.face_count[e];
    if (count == 1) {
      boundary.emplace_back(a, b);
    } else if (count > 2) {
      ++report.nonmanifold_edges;
      nonmanifold_vertex[a] = nonmanifold_vertex[b] = 1;
    } else {
      // Half-edge at corner c runs from corner c to the next corner of its
      // triangle; opposite half-edges meet start to end.
      const auto [c0, c1] = edges.corners[e];
      const auto next = [](std::uint32_t c) { return c - c % 3 + (c % 3 + 1) % 3; };
      if (edges.runs_forward(mesh, c0, e) != edges.runs_forward(mesh, c1, e)) {
        corner_sets.unite(c0, next(c1));
        corner_sets.unite(next(c0), c1);
      } else {
        corner_sets.unite(c0, c1);
        corner_sets.unite(next(c0), next(c1));
      }
    }
  }
  report.boundary_edges = boundary.size();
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

  // Components, numbered in order of their first triangle.
  std::vector<std::uint32_t> component_of_root(vertex_count, kNoIndex);
  for (FaceIndex t = 0; t < face_count; ++t) {
    const std::uint32_t root = vertex_sets.find(mesh.triangles[t][0]);
    if (component_of_root[root] == kNoIndex) {
      component_of_root[root] = static_cast<std::uint32_t>(report.components.size());
      report.components.emplace_back().first_face = t;
    }
  }
  std::vector<std::uint32_t> vertex_component(vertex_count, kNoIndex);
  for (VertexIndex v = 0; v < vertex_count; ++v) {
    if (!referenced[v]) continue;
    const std::uint32_t c = component_of_root[vertex_sets.find(v)];
    vertex_component[v] = c;
    ++report.components[c].vertices;
    if (nonmanifold_vertex[v]) report.components[c].manifold = false;
  }
  for (const Triangle& tri : mesh.triangles) ++report.components[vertex_component[tri[0]]].faces;
  for (const auto& [a, b] : edges.endpoints) ++report.components[vertex_component[a]].edges;
  for (FaceIndex t : edges.degenerate_triangles) {
    report.components[vertex_component[mesh.triangles[t][0]]].manifold = false;
  }
  if (!boundary.empty()) {
    UnionFind loops(vertex_count);
    for (const auto& [a, b] : boundary) loops.unite(a, b);
    std::vector<char> counted(vertex_count, 0);
    for (const auto& [a, b] : boundary) {
      const std::uint32_t root = loops.find(a);
      if (!counted[root]) {
        counted[root] = 1;
        ++report.components[vertex_component[a]].boundary_loops;
      }
    }
  }

  // Orientability, only needed where some edge disagrees: propagate a flip bit
  // over manifold edges; a contradiction means no choice of flips makes the
  // component consistent.
  if (edges.same_direction_edges > 0) {
    std::vector<std::uint8_t> flips;
    for (FaceIndex seed : propagate_orientation(mesh, edges, flips)) {
      report.components[vertex_component[mesh.triangles[seed][0]]].orientable = false;
    }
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
  if (vertex_component_out) *vertex_component_out = std::move(vertex_component);
  return report;
}

}  // namespace ergc
