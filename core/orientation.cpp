#include "core/orientation.h"

#include <utility>

namespace ergc {
namespace {

// Reverses triangle t's winding and keeps its edges and corners aligned: the
// corners were (0, 1, 2) with half-edges 0-1, 1-2, 2-0; now they are (0, 2, 1).
void flip_triangle(Mesh& mesh, MeshEdges& edges, FaceIndex t) {
  Triangle& tri = mesh.triangles[t];
  std::swap(tri[1], tri[2]);
  auto& tri_edges = edges.triangle_edges[t];
  tri_edges = {tri_edges[2], tri_edges[1], tri_edges[0]};
  for (int i = 0; i < 3; ++i) {
    const EdgeIndex e = tri_edges[i];
    if (e == kNoIndex) continue;
    for (std::uint32_t& c : edges.corners[e]) {
      if (c != kNoIndex && c / 3 == t) c = 3 * t + static_cast<std::uint32_t>(i);
    }
  }
}

}  // namespace

std::vector<FaceIndex> propagate_orientation(const Mesh& mesh, const MeshEdges& edges,
                                             std::vector<std::uint8_t>& flips) {
  const std::size_t face_count = mesh.triangles.size();
  constexpr std::uint8_t kUnset = 2;
  flips.assign(face_count, kUnset);
  std::vector<FaceIndex> twisted;
  std::vector<FaceIndex> stack;
  for (FaceIndex seed = 0; seed < face_count; ++seed) {
    if (flips[seed] != kUnset) continue;
    flips[seed] = 0;
    stack.push_back(seed);
    bool agrees = true;
    while (!stack.empty()) {
      const FaceIndex t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        const EdgeIndex e = edges.triangle_edges[t][i];
        if (e == kNoIndex || edges.face_count[e] != 2) continue;
        const auto [c0, c1] = edges.corners[e];
        const std::uint32_t mine = c0 / 3 == t ? c0 : c1, theirs = c0 / 3 == t ? c1 : c0;
        const FaceIndex u = theirs / 3;
        const bool same_way =
            edges.runs_forward(mesh, mine, e) == edges.runs_forward(mesh, theirs, e);
        const auto wanted = static_cast<std::uint8_t>(flips[t] ^ (same_way ? 1 : 0));
        if (flips[u] == kUnset) {
          flips[u] = wanted;
          stack.push_back(u);
        } else if (flips[u] != wanted) {
          agrees = false;
        }
      }
    }
    if (!agrees) twisted.push_back(seed);
  }
  return twisted;
}

Expected<OrientationFix> orient_consistently(Mesh& mesh, MeshEdges& edges,
                                             const std::vector<std::uint32_t>& vertex_component,
                                             std::size_t component_count) {
  const std::size_t face_count = mesh.triangles.size();
  OrientationFix fix;
  // flip[t]: whether t must turn to agree with its component's first triangle.
  std::vector<std::uint8_t> flip(face_count, 0);
  if (edges.same_direction_edges > 0) {
    const std::vector<FaceIndex> twisted = propagate_orientation(mesh, edges, flip);
    if (!twisted.empty()) {
      return topology_error("a component is not orientable (a Moebius-like twist near face " +
                            std::to_string(twisted.front()) + ")");
    }
  }
  // Outward: the signed volume (divergence theorem) of a closed, consistently
  // oriented component is positive when its normals point out.
  std::vector<double> volume6(component_count, 0.0);
  for (FaceIndex t = 0; t < face_count; ++t) {
    const Triangle& tri = mesh.triangles[t];
    const double v =
        dot(mesh.positions[tri[0]], cross(mesh.positions[tri[1]], mesh.positions[tri[2]]));
    volume6[vertex_component[tri[0]]] += flip[t] ? -v : v;
  }
  for (double v : volume6) fix.flipped_components += v < 0 ? 1 : 0;
  for (FaceIndex t = 0; t < face_count; ++t) {
    const bool turn = volume6[vertex_component[mesh.triangles[t][0]]] < 0;
    if ((flip[t] != 0) != turn) {
      flip_triangle(mesh, edges, t);
      ++fix.flipped_faces;
    }
  }
  if (fix.flipped_faces > 0) edges.same_direction_edges = 0;
  return fix;
}

}  // namespace ergc
