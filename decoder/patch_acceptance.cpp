#include "decoder/patch_acceptance.h"

#include <cstdint>
#include <unordered_map>
#include <unordered_set>

#include "core/topology.h"
#include "decoder/untangle.h"

namespace ergc::decoder {

bool acceptable_patch(const SurfaceUnderConstruction& surface, const std::vector<Ring>& rings,
                      std::span<const Triangle> patch, const std::vector<NodeLoop>& loops,
                      VertexIndex first_new) {
  std::unordered_map<VertexIndex, VertexIndex> local;
  Mesh alone;
  for (const Triangle& t : patch) {
    Triangle out{};
    for (int i = 0; i < 3; ++i) {
      auto [it, inserted] =
          local.try_emplace(t[i], static_cast<VertexIndex>(alone.positions.size()));
      if (inserted) alone.positions.push_back(surface.positions()[t[i]]);
      out[i] = it->second;
    }
    alone.triangles.push_back(out);
  }
  const TopologyReport r = measure_topology(alone);
  std::size_t loop_edges = 0;
  for (const NodeLoop& l : loops) loop_edges += rings[l.contour].vertices.size();
  if (!r.manifold || !r.consistently_oriented || r.components.size() != 1 ||
      r.boundary_loops != loops.size() || r.boundary_edges != loop_edges ||
      r.components[0].genus.value_or(-1) != 0) {
    return false;
  }
  std::unordered_set<std::uint64_t> directed;
  for (const Triangle& t : patch) {
    for (int i = 0; i < 3; ++i) {
      directed.insert((static_cast<std::uint64_t>(t[i]) << 32) | t[(i + 1) % 3]);
    }
  }
  std::unordered_set<std::uint64_t> boundary;
  for (const NodeLoop& l : loops) {
    const std::vector<VertexIndex> b = patch_boundary(rings, l);
    for (std::size_t i = 0; i < b.size(); ++i) {
      const VertexIndex u = b[i], v = b[(i + 1) % b.size()];
      if (!directed.count((static_cast<std::uint64_t>(u) << 32) | v)) return false;
      boundary.insert(edge_key(u, v));
    }
  }
  for (const Triangle& t : patch) {
    for (int i = 0; i < 3; ++i) {
      const VertexIndex u = t[i], v = t[(i + 1) % 3];
      if (u >= first_new || v >= first_new) continue;
      if (!boundary.count(edge_key(u, v)) && surface.has_edge(u, v)) return false;
    }
  }
  return true;
}

}  // namespace ergc::decoder
