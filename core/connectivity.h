// Edge connectivity of a triangle soup, built in linear time.
//
// Shared by the topology report (info), the ERG (which needs, per edge, its two
// triangles) and the decoder's own check. Triangles with a repeated vertex
// index have no edges and are listed in `degenerate_triangles` instead.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "ergc/mesh.h"

namespace ergc {

using EdgeIndex = std::uint32_t;
using FaceIndex = std::uint32_t;
inline constexpr std::uint32_t kNoIndex = std::numeric_limits<std::uint32_t>::max();

//! Undirected edges of a mesh and their incident triangles.
struct MeshEdges {
  //! Endpoints of each edge, smaller index first.
  std::vector<std::array<VertexIndex, 2>> endpoints;
  //! Number of triangles using each edge (2 for an interior manifold edge).
  std::vector<std::uint32_t> face_count;
  //! The corners (3 * triangle + i) whose half-edges (corner i to i + 1) are
  //! the first two uses of each edge; kNoIndex where there are fewer.
  std::vector<std::array<std::uint32_t, 2>> corners;
  //! For each triangle, the edge from corner i to corner (i + 1) % 3.
  std::vector<std::array<EdgeIndex, 3>> triangle_edges;
  //! Triangles with a repeated vertex index; their triangle_edges are kNoIndex.
  std::vector<FaceIndex> degenerate_triangles;

  //! Edges whose two triangles traverse them in the same direction.
  std::size_t same_direction_edges = 0;

  std::size_t edge_count() const { return endpoints.size(); }
  //! Triangle k (0 or 1) of edge e, or kNoIndex.
  FaceIndex face(EdgeIndex e, int k) const {
    return corners[e][k] == kNoIndex ? kNoIndex : corners[e][k] / 3;
  }
  //! True when the half-edge at `corner` runs from the edge's smaller endpoint.
  bool runs_forward(const Mesh& mesh, std::uint32_t corner, EdgeIndex e) const {
    return mesh.triangles[corner / 3][corner % 3] == endpoints[e][0];
  }
};

//! Builds the edges of `mesh` in O(V + F). The mesh's indices must be valid.
MeshEdges build_edges(const Mesh& mesh);

//! Disjoint-set forest with path halving and union by size.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n);
  std::uint32_t find(std::uint32_t x);
  //! Joins the sets of a and b; returns false when they were already one.
  bool unite(std::uint32_t a, std::uint32_t b);

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> size_;
};

}  // namespace ergc
