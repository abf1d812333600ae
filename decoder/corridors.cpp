#include "decoder/corridors.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <utility>

#include "decoder/loop_cuts.h"

namespace ergc::decoder {
namespace {

//! A loop not yet joined, and where it and the ring so far are nearest.
struct NearestLoop {
  std::size_t loop = 0, at_ring = 0, at_loop = 0;
};

NearestLoop nearest_unjoined(const std::vector<Ring>& rings, const std::vector<NodeLoop>& loops,
                             const std::vector<bool>& joined, const std::vector<Point2>& uv) {
  NearestLoop found;
  double nearest = HUGE_VAL;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    if (joined[k]) continue;
    const std::vector<Point2>& other = rings[loops[k].contour].uv;
    for (std::size_t i = 0; i < uv.size(); ++i) {
      for (std::size_t j = 0; j < other.size(); ++j) {
        const double d = squared_distance(uv[i], other[j]);
        if (d < nearest) nearest = d, found = {k, i, j};
      }
    }
  }
  return found;
}

// The corridor replaces the ring's edge (i, i + 1) and the loop's edge
// (j - 1, j): two rails of new vertices, i to j and i + 1 to j - 1, with a
// ladder of triangles between them.
void add_corridor(const PatchContext& context, JoinedRing& ring, const Ring& loop,
                  std::size_t at_ring, std::size_t at_loop, bool node_above,
                  std::vector<Triangle>& tris) {
  const std::vector<Vec3>& positions = context.surface.positions();
  const PlaneFrame& frame = context.frame;
  const std::size_t m = ring.vertices.size(), n = loop.vertices.size();
  const std::size_t i = at_ring, i1 = (at_ring + 1) % m, j = at_loop, j0 = (at_loop + n - 1) % n;
  const double edge = std::max(loop_length(loop.uv) / static_cast<double>(n), 1e-300);
  const Vec3 ri = positions[ring.vertices[i]], ri1 = positions[ring.vertices[i1]];
  const Vec3 lj = positions[loop.vertices[j]], lj0 = positions[loop.vertices[j0]];
  const int count = std::clamp(static_cast<int>(std::lround(norm(lj - ri) / edge)) - 1, 1, 64);
  std::vector<VertexIndex> rail, back;  // ring[i] -> loop[j]; ring[i + 1] -> loop[j - 1]
  std::vector<Point2> rail_uv, back_uv;
  for (int k = 1; k <= count; ++k) {
    const double t = static_cast<double>(k) / (count + 1);
    const Vec3 x = ri + (lj - ri) * t, y = ri1 + (lj0 - ri1) * t;
    rail.push_back(context.surface.add_vertex(x, true));
    rail_uv.push_back({frame.to_u(x), frame.to_v(x)});
    back.push_back(context.surface.add_vertex(y, true));
    back_uv.push_back({frame.to_u(y), frame.to_v(y)});
  }
  std::vector<VertexIndex> left{ring.vertices[i]}, right{ring.vertices[i1]};
  left.insert(left.end(), rail.begin(), rail.end());
  left.push_back(loop.vertices[j]);
  right.insert(right.end(), back.begin(), back.end());
  right.push_back(loop.vertices[j0]);
  for (std::size_t t = 0; t + 1 < left.size(); ++t) {
    // Wound so the ring's edge runs forward when the node lies above it.
    Triangle first{left[t], right[t], right[t + 1]}, second{left[t], right[t + 1], left[t + 1]};
    if (!node_above) std::swap(first[1], first[2]), std::swap(second[1], second[2]);
    tris.push_back(first);
    tris.push_back(second);
  }
  JoinedRing joined;
  for (std::size_t t = 0; t < m; ++t) {
    joined.vertices.push_back(ring.vertices[(i1 + t) % m]);
    joined.uv.push_back(ring.uv[(i1 + t) % m]);
  }
  joined.vertices.insert(joined.vertices.end(), rail.begin(), rail.end());
  joined.uv.insert(joined.uv.end(), rail_uv.begin(), rail_uv.end());
  for (std::size_t t = 0; t < n; ++t) {
    joined.vertices.push_back(loop.vertices[(j + t) % n]);
    joined.uv.push_back(loop.uv[(j + t) % n]);
  }
  joined.vertices.insert(joined.vertices.end(), back.rbegin(), back.rend());
  joined.uv.insert(joined.uv.end(), back_uv.rbegin(), back_uv.rend());
  ring = std::move(joined);
}

}  // namespace

JoinedRing join_by_corridors(const PatchContext& context, const std::vector<NodeLoop>& loops,
                             std::vector<Triangle>& tris) {
  assert(!loops.empty());
  const bool node_above = loops.front().node_above;
  JoinedRing ring{context.rings[loops[0].contour].vertices, context.rings[loops[0].contour].uv};
  std::vector<bool> joined(loops.size(), false);
  joined[0] = true;
  for (std::size_t round = 1; round < loops.size(); ++round) {
    const NearestLoop next = nearest_unjoined(context.rings, loops, joined, ring.uv);
    assert(loops[next.loop].node_above == node_above);
    joined[next.loop] = true;
    add_corridor(context, ring, context.rings[loops[next.loop].contour], next.at_ring, next.at_loop,
                 node_above, tris);
  }
  return ring;
}

}  // namespace ergc::decoder
