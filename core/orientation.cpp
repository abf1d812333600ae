#include "core/orientation.h"

#include <utility>
#include <vector>

namespace ergc {
namespace {

bool runs_forward(const Mesh& mesh, const MeshEdges& edges, FaceIndex t, EdgeIndex e) {
  for (int i = 0; i < 3; ++i) {
    if (edges.triangle_edges[t][i] == e) return mesh.triangles[t][i] == edges.endpoints[e][0];
  }
  return false;
}

// Reverses a triangle's winding and keeps triangle_edges aligned with corners.
void flip_triangle(Triangle& tri, std::array<EdgeIndex, 3>& tri_edges) {
  std::swap(tri[1], tri[2]);
  // Corner edges were (0-1, 1-2, 2-0); now the corners are (0, 2, 1).
  tri_edges = {tri_edges[2], tri_edges[1], tri_edges[0]};
}

}  // namespace

Expected<OrientationFix> orient_consistently(Mesh& mesh, MeshEdges& edges_in) {
  const std::size_t face_count = mesh.triangles.size();
  OrientationFix fix;

  std::vector<signed char> flip(face_count, -1);
  std::vector<FaceIndex> stack, component;
  for (FaceIndex seed = 0; seed < face_count; ++seed) {
    if (flip[seed] != -1 || edges_in.triangle_edges[seed][0] == kNoIndex) continue;
    flip[seed] = 0;
    stack.push_back(seed);
    component.clear();
    while (!stack.empty()) {
      const FaceIndex t = stack.back();
      stack.pop_back();
      component.push_back(t);
      for (int i = 0; i < 3; ++i) {
        const EdgeIndex e = edges_in.triangle_edges[t][i];
        if (e == kNoIndex || edges_in.face_count[e] != 2) continue;
        const FaceIndex u = edges_in.faces[e][0] == t ? edges_in.faces[e][1] : edges_in.faces[e][0];
        const bool same_way =
            runs_forward(mesh, edges_in, t, e) == runs_forward(mesh, edges_in, u, e);
        const signed char wanted = static_cast<signed char>(flip[t] ^ (same_way ? 1 : 0));
        if (flip[u] == -1) {
          flip[u] = wanted;
          stack.push_back(u);
        } else if (flip[u] != wanted) {
          return topology_error("a component is not orientable (a Moebius-like twist at face " +
                                std::to_string(u) + ")");
        }
      }
    }
    // Outward: the signed volume (divergence theorem) of a closed, consistently
    // oriented component is positive when its normals point out.
    double volume6 = 0;
    for (FaceIndex t : component) {
      Triangle tri = mesh.triangles[t];
      if (flip[t]) std::swap(tri[1], tri[2]);
      volume6 += dot(mesh.positions[tri[0]], cross(mesh.positions[tri[1]], mesh.positions[tri[2]]));
    }
    const bool turn = volume6 < 0;
    if (turn) ++fix.flipped_components;
    for (FaceIndex t : component) {
      if ((flip[t] != 0) != turn) {
        flip_triangle(mesh.triangles[t], edges_in.triangle_edges[t]);
        ++fix.flipped_faces;
      }
    }
  }
  return fix;
}

}  // namespace ergc
