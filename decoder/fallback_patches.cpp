#include "decoder/fallback_patches.h"

#include <algorithm>
#include <cstddef>
#include <numbers>

#include "decoder/tiling.h"

namespace ergc::decoder {
namespace {

// The point `fraction` (in [0, 1)) of the way round the closed polyline
// through `loop`'s vertices, by length, from its first vertex.
Vec3 point_along(const std::vector<Vec3>& positions, const std::vector<VertexIndex>& loop,
                 double fraction) {
  const std::size_t n = loop.size();
  double length = 0;
  for (std::size_t i = 0; i < n; ++i)
    length += norm(positions[loop[(i + 1) % n]] - positions[loop[i]]);
  double left = fraction * length;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = positions[loop[i]];
    const Vec3& b = positions[loop[(i + 1) % n]];
    const double edge = norm(b - a);
    if (left < edge) return a + (b - a) * (left / edge);
    left -= edge;
  }
  return positions[loop.front()];
}

// The hub's grid, w + 1 by 4 points from vertex `first` on, row by row.
struct HubGrid {
  VertexIndex first = 0;
  std::size_t w = 0;
  VertexIndex at(std::size_t x, std::size_t y) const {
    return first + static_cast<VertexIndex>(y * (w + 1) + x);
  }
};

// Boundary cycles of the hub, each with the hub on its left: the outer one,
// then the h holes of the middle row.
std::vector<std::vector<VertexIndex>> hub_cycles(const HubGrid& grid, std::size_t h) {
  const std::size_t w = grid.w;
  std::vector<std::vector<VertexIndex>> cycles;
  std::vector<VertexIndex> outer;
  for (std::size_t x = 0; x < w; ++x) outer.push_back(grid.at(x, 0));
  for (std::size_t y = 0; y < 3; ++y) outer.push_back(grid.at(w, y));
  for (std::size_t x = w; x > 0; --x) outer.push_back(grid.at(x, 3));
  for (std::size_t y = 3; y > 0; --y) outer.push_back(grid.at(0, y));
  cycles.push_back(outer);
  for (std::size_t t = 0; t < h; ++t) {
    const std::size_t x = 2 * t + 1;
    cycles.push_back({grid.at(x + 1, 1), grid.at(x, 1), grid.at(x, 2), grid.at(x + 1, 2)});
  }
  return cycles;
}

// The indices of `loops`, the longest loop's first (the first of the
// longest), the others in order but for the one it swapped places with.
std::vector<std::size_t> longest_first(const std::vector<Ring>& rings,
                                       const std::vector<NodeLoop>& loops) {
  std::vector<std::size_t> order(loops.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  const auto longest =
      std::max_element(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
        return loop_length(rings[loops[x].contour].uv) < loop_length(rings[loops[y].contour].uv);
      });
  std::iter_swap(order.begin(), longest);
  return order;
}

}  // namespace

void fan_cap(const PatchContext& context, const SketchNode& node, const NodeLoop& loop,
             std::vector<Triangle>& tris) {
  const VertexIndex apex = context.surface.add_vertex(node.representative, false);
  const std::vector<VertexIndex> b = patch_boundary(context.rings, loop);
  for (std::size_t i = 0; i < b.size(); ++i) tris.push_back({b[i], b[(i + 1) % b.size()], apex});
}

void hub_patch(const PatchContext& context, const SketchNode& node,
               const std::vector<NodeLoop>& loops, std::vector<Triangle>& tris) {
  const std::vector<Ring>& rings = context.rings;
  const std::vector<Vec3>& positions = context.surface.positions();
  const std::size_t h = loops.size() - 1;
  const HubGrid grid{context.surface.vertex_count(), 2 * h + 1};  // w cells along x; 3 along y
  const std::size_t w = grid.w;
  const Vec3 center = node.representative;
  double radius = 0;
  for (const NodeLoop& l : loops)
    radius += loop_length(rings[l.contour].uv) / (2 * std::numbers::pi);
  radius = std::max(0.25 * radius / static_cast<double>(loops.size()), 1e-12);
  // Where the grid's vertices go, from grid.first on: a grid in the level
  // plane's axes, then the cycles' onto their loops.
  std::vector<Vec3> points;
  for (std::size_t y = 0; y <= 3; ++y) {
    for (std::size_t x = 0; x <= w; ++x) {
      const double a = (static_cast<double>(x) / static_cast<double>(w) - 0.5) * 2 * radius;
      const double b = (static_cast<double>(y) / 3.0 - 0.5) * 2 * radius;
      points.push_back(center + context.frame.u * a + context.frame.v * b);
    }
  }
  const std::vector<std::vector<VertexIndex>> cycles = hub_cycles(grid, h);
  // The longest loop takes the outer boundary, the others the holes. Each
  // hub cycle is laid on its loop (evenly by arc length, a tenth of the way
  // to the representative point) so the joining tubes are short; only the
  // grid's interior moves when smoothed. By arc length, not by snapping to
  // every few loop vertices: a loop with fewer vertices than its cycle
  // would put two cycle vertices on one point, and their tube triangles
  // would cross.
  const std::vector<std::size_t> order = longest_first(rings, loops);
  std::vector<bool> laid(points.size(), false);
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    const NodeLoop& loop = loops[order[c]];
    const std::size_t count = cycles[c].size();
    for (std::size_t t = 0; t < count; ++t) {
      // Along the loop when the node is above it, against it otherwise, so
      // the band below runs the way both rings are laid.
      const std::size_t step = loop.node_above ? t : (count - t) % count;
      const Vec3 on_loop = point_along(positions, rings[loop.contour].vertices,
                                       static_cast<double>(step) / static_cast<double>(count));
      points[cycles[c][t] - grid.first] = on_loop + (center - on_loop) * 0.1;
      laid[cycles[c][t] - grid.first] = true;
    }
  }
  for (std::size_t k = 0; k < points.size(); ++k)
    context.surface.add_vertex(points[k], !laid[k], !laid[k]);
  for (std::size_t y = 0; y < 3; ++y) {
    for (std::size_t x = 0; x < w; ++x) {
      if (y == 1 && x % 2 == 1) continue;  // a hole
      tris.push_back({grid.at(x, y), grid.at(x + 1, y), grid.at(x + 1, y + 1)});
      tris.push_back({grid.at(x, y), grid.at(x + 1, y + 1), grid.at(x, y + 1)});
    }
  }
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    const NodeLoop& loop = loops[order[c]];
    const Ring& ring = rings[loop.contour];
    if (loop.node_above) {
      tile_band(positions, ring.vertices, cycles[c], tris);
    } else {
      const std::vector<VertexIndex> reversed(cycles[c].rbegin(), cycles[c].rend());
      tile_band(positions, reversed, ring.vertices, tris);
    }
  }
}

}  // namespace ergc::decoder
