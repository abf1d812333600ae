#include "core/connectivity.h"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace ergc {

MeshEdges build_edges(const Mesh& mesh) {
  assert(mesh.triangles.size() < (1u << 31) / 3 && "corner indices need 31 bits");
  const std::size_t vertex_count = mesh.positions.size();
  const std::size_t triangle_count = mesh.triangles.size();
  MeshEdges edges;
  edges.triangle_edges.assign(triangle_count, {kNoIndex, kNoIndex, kNoIndex});

  // Sort every half-edge by (smaller endpoint, larger endpoint) with two
  // stable counting sorts (least significant key first), so equal edges end
  // up adjacent in face order: O(V + F) whatever the valences, where sorting
  // inside each vertex's bucket would be quadratic at one high-valence vertex.
  struct HalfEdge {
    VertexIndex lo, hi;
    std::uint32_t corner;  // 3 * triangle + local index; top bit: runs from the smaller end
  };
  constexpr std::uint32_t kForward = 1u << 31;
  std::vector<HalfEdge> half_edges;
  half_edges.reserve(3 * triangle_count);
  for (FaceIndex t = 0; t < triangle_count; ++t) {
    const Triangle& tri = mesh.triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
      edges.degenerate_triangles.push_back(t);
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      const VertexIndex a = tri[i], b = tri[(i + 1) % 3];
      half_edges.push_back({std::min(a, b), std::max(a, b),
                            (3 * t + static_cast<std::uint32_t>(i)) | (a < b ? kForward : 0u)});
    }
  }
  const auto counting_sort = [vertex_count](std::vector<HalfEdge>& items, auto key) {
    std::vector<std::uint32_t> next(vertex_count + 1, 0);
    for (const HalfEdge& h : items) ++next[key(h) + 1];
    std::partial_sum(next.begin(), next.end(), next.begin());
    std::vector<HalfEdge> sorted(items.size());
    for (const HalfEdge& h : items) sorted[next[key(h)]++] = h;
    items.swap(sorted);
  };
  counting_sort(half_edges, [](const HalfEdge& h) { return h.hi; });
  counting_sort(half_edges, [](const HalfEdge& h) { return h.lo; });

  edges.endpoints.reserve(half_edges.size() / 2 + 1);
  edges.face_count.reserve(half_edges.size() / 2 + 1);
  edges.corners.reserve(half_edges.size() / 2 + 1);
  for (auto it = half_edges.begin(); it != half_edges.end();) {
    auto run_end = it;
    while (run_end != half_edges.end() && run_end->lo == it->lo && run_end->hi == it->hi) {
      ++run_end;
    }
    const EdgeIndex e = static_cast<EdgeIndex>(edges.endpoints.size());
    edges.endpoints.push_back({it->lo, it->hi});
    edges.face_count.push_back(static_cast<std::uint32_t>(run_end - it));
    std::array<std::uint32_t, 2> incident{kNoIndex, kNoIndex};
    int slot = 0;
    for (auto h = it; h != run_end; ++h) {
      const std::uint32_t corner = h->corner & ~kForward;
      if (slot < 2) incident[slot++] = corner;
      edges.triangle_edges[corner / 3][corner % 3] = e;
    }
    if (run_end - it == 2 && ((it->corner ^ (it + 1)->corner) & kForward) == 0) {
      ++edges.same_direction_edges;
    }
    edges.corners.push_back(incident);
    it = run_end;
  }
  return edges;
}

UnionFind::UnionFind(std::size_t n) : parent_(n), size_(n, 1) {
  std::iota(parent_.begin(), parent_.end(), 0u);
}

std::uint32_t UnionFind::find(std::uint32_t x) {
  while (parent_[x] != x) {
    parent_[x] = parent_[parent_[x]];
    x = parent_[x];
  }
  return x;
}

bool UnionFind::unite(std::uint32_t a, std::uint32_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return false;
  if (size_[a] < size_[b]) std::swap(a, b);
  parent_[b] = a;
  size_[a] += size_[b];
  return true;
}

}  // namespace ergc
