#include "decoder/lifted_patch.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "decoder/planar_patch.h"

namespace ergc::decoder {
namespace {

double mean_edge(const std::vector<std::vector<Point2>>& loops) {
  double length = 0;
  std::size_t count = 0;
  for (const auto& l : loops) length += loop_length(l), count += l.size();
  return count ? length / static_cast<double>(count) : 0.0;
}

}  // namespace

bool lifted_patch(const PatchContext& context, const SketchNode& node,
                  const std::vector<NodeLoop>& loops, std::vector<Triangle>& tris) {
  const std::vector<Ring>& rings = context.rings;
  std::vector<std::vector<Point2>> uv;
  std::vector<VertexIndex> index;
  std::size_t total = 0;
  bool one_level = true;
  for (const NodeLoop& l : loops) {
    uv.push_back(rings[l.contour].uv);
    index.insert(index.end(), rings[l.contour].vertices.begin(), rings[l.contour].vertices.end());
    total += uv.back().size();
    one_level = one_level && rings[l.contour].height == rings[loops[0].contour].height;
  }
  const std::size_t max_steiner = std::min<std::size_t>(4 * total, 20000);
  // The other side of a thin plate cut by one level has these loops too.
  const auto taken = [&](std::uint32_t a, std::uint32_t b) {
    return context.surface.has_edge(index[a], index[b]);
  };
  const auto domain = triangulate_domain(uv, 1.5 * mean_edge(uv), max_steiner, taken);
  if (!domain || domain->triangles.empty()) return false;

  const double rep_height = dot(node.representative, context.frame.d);
  double clearance_max = 0;
  const std::size_t b = loops.size();
  for (std::size_t k = 0; k < domain->steiner.size(); ++k) {
    double nearest = HUGE_VAL;
    for (std::size_t l = 0; l < b; ++l)
      nearest = std::min(nearest, domain->loop_distance[k * b + l]);
    clearance_max = std::max(clearance_max, nearest);
  }
  for (std::size_t k = 0; k < domain->steiner.size(); ++k) {
    double nearest = HUGE_VAL, weight = 0, blended = 0;
    for (std::size_t l = 0; l < b; ++l) {
      const double d = std::max(domain->loop_distance[k * b + l], 1e-300);
      nearest = std::min(nearest, d);
      weight += 1.0 / (d * d);
      blended += rings[loops[l].contour].height / (d * d);
    }
    double height = blended / weight;
    if (one_level) {
      const double t = std::min(1.0, nearest / std::max(clearance_max, 1e-300));
      height = rings[loops[0].contour].height +
               (rep_height - rings[loops[0].contour].height) * std::sqrt(1 - (1 - t) * (1 - t));
    }
    const Point2& p = domain->steiner[k];
    index.push_back(context.surface.add_vertex(context.frame.lift(p[0], p[1], height), true));
  }
  bool has_forward = false;
  const VertexIndex r0 = index[0], r1 = index[1];
  for (const auto& t : domain->triangles) {
    Triangle tri{index[t[0]], index[t[1]], index[t[2]]};
    for (int i = 0; i < 3; ++i) has_forward |= tri[i] == r0 && tri[(i + 1) % 3] == r1;
    tris.push_back(tri);
  }
  // Counter-clockwise seen from above runs the first loop forward exactly
  // when the triangle on its left is in the region.
  if (has_forward != loops[0].node_above) {
    for (Triangle& t : tris) std::swap(t[1], t[2]);
  }
  return true;
}

}  // namespace ergc::decoder
