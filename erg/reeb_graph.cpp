#include "erg/reeb_graph.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/memory.h"
#include "erg/containment.h"
#include "erg/contours.h"
#include "erg/heights.h"
#include "erg/levels.h"
#include "erg/refinement.h"

namespace ergc::erg {
namespace {

// The size of T* is known before it is built: each crossing of an edge by a
// level adds a vertex. Refuses what the machine cannot hold.
Status check_slicing_fits(const MeshEdges& edges, const VertexHeights& h,
                          const std::vector<double>& levels, std::uint64_t memory_limit) {
  std::uint64_t crossings = 0;
  for (const auto& [a, b] : edges.endpoints) {
    const double lo = std::min(h.heights[a], h.heights[b]);
    const double hi = std::max(h.heights[a], h.heights[b]);
    crossings += static_cast<std::uint64_t>(std::lower_bound(levels.begin(), levels.end(), hi) -
                                            std::upper_bound(levels.begin(), levels.end(), lo));
  }
  const std::uint64_t needed = crossings * kBytesPerLevelCrossing;
  const std::uint64_t allowed = memory_limit > 0 ? memory_limit : available_memory_bytes();
  if (needed <= allowed) return Status::ok();
  return usage_error(std::to_string(levels.size()) + " levels cross the mesh's edges " +
                     std::to_string(crossings) + " times: slicing would need about " +
                     format_bytes(needed) + ", more than the " + format_bytes(allowed) +
                     " available; use fewer levels");
}

double signed_area(const std::vector<Vec3>& loop, const PlaneFrame& frame) {
  double area = 0;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    area += dot(loop[j], frame.u) * dot(loop[i], frame.v) -
            dot(loop[i], frame.u) * dot(loop[j], frame.v);
  }
  return 0.5 * area;
}

}  // namespace

Expected<ReebGraph> build_erg(const PreparedMesh& input, const GraphSettings& options,
                              ErgTrace* trace) {
  const double length = norm(options.direction);
  if (!(length > 0) || !std::isfinite(length)) return usage_error("the direction has no length");
  ReebGraph graph;
  graph.direction = options.direction * (1.0 / length);
  const Vec3 direction = graph.direction;
  const VertexHeights height_field = measure_heights(input.mesh, direction);

  auto levels = initial_levels(options, height_field);
  if (!levels) return levels.status();
  graph.requested_levels = levels->requested;
  graph.nudged_levels = levels->nudged;
  ERGC_RETURN_IF_ERROR(
      check_slicing_fits(input.edges, height_field, levels->heights, options.memory_limit));
  auto slicing = slice_and_refine(input, height_field, std::move(levels->heights));
  if (!slicing) return slicing.status();
  graph.levels = slicing->levels;
  graph.refinements = slicing->added_levels;
  graph.contours = contour_polygons(slicing->contours, graph.levels);

  ContourSet& contours = slicing->contours;
  RegionSet& regions = slicing->regions;
  const Mesh& mesh = input.mesh;
  const std::vector<double>& heights = height_field.heights;
  const std::vector<char>& referenced = height_field.referenced;
  const std::size_t vertex_count = mesh.positions.size();

  // Classification (paper section 3).
  const PlaneFrame frame = PlaneFrame::from_direction(direction);
  const std::size_t region_count = regions.regions.size();
  std::vector<std::uint32_t> region_node(region_count, kNoIndex);
  std::vector<RegionIndex> node_region;
  for (RegionIndex r = 0; r < region_count; ++r) {
    const Region& region = regions.regions[r];
    std::size_t loops_below = 0;  // loops at the level under the region
    for (std::uint32_t c : region.contours) loops_below += regions.contour_above[c] == r ? 1 : 0;
    const std::size_t b = region.contours.size();
    const std::size_t loops_above = b - loops_below;
    if (b == 2 && loops_below == 1) continue;  // regular
    Node node;
    node.contours = region.contours;
    if (loops_below == 0 || loops_above == 0) {
      node.extremum = loops_below > 0 ? ExtremumKind::kMaximum : ExtremumKind::kMinimum;
      if (b == 1) {
        node.type = loops_below > 0 ? NodeType::kMaximum : NodeType::kMinimum;
      } else {
        // Degenerate when one loop (the widest) encloses all the others.
        std::uint32_t widest = region.contours.front();
        double widest_area = -1;
        for (std::uint32_t c : region.contours) {
          const double area = std::abs(signed_area(graph.contours[c].points, frame));
          if (area > widest_area) {
            widest_area = area;
            widest = c;
          }
        }
        bool encloses_all = true;
        for (std::uint32_t c : region.contours) {
          if (c != widest &&
              !loop_contains(graph.contours[widest].points, graph.contours[c].points, frame)) {
            encloses_all = false;
            break;
          }
        }
        node.type = encloses_all ? NodeType::kDegenerate : NodeType::kHandleLike;
      }
    } else {
      node.type = b == 3 ? NodeType::kSaddle : NodeType::kMacro;
    }
    region_node[r] = static_cast<std::uint32_t>(graph.nodes.size());
    node_region.push_back(r);
    graph.nodes.push_back(std::move(node));
  }

  // Representative points: the extreme vertex of an extremum, else the vertex
  // whose link changes sign most often (a PL saddle), nearest mid-height.
  const std::size_t node_count = graph.nodes.size();
  std::vector<VertexIndex> lowest(node_count, kNoIndex), highest(node_count, kNoIndex);
  std::vector<double> node_lo(node_count, HUGE_VAL), node_hi(node_count, -HUGE_VAL);
  const auto below_of = [&](VertexIndex a, VertexIndex b) {  // simulation of simplicity
    return heights[a] < heights[b] || (heights[a] == heights[b] && a < b);
  };
  for (VertexIndex v = 0; v < vertex_count; ++v) {
    if (!referenced[v]) continue;
    const std::uint32_t n = region_node[regions.vertex_region[v]];
    if (n == kNoIndex) continue;
    if (lowest[n] == kNoIndex || below_of(v, lowest[n])) lowest[n] = v;
    if (highest[n] == kNoIndex || below_of(highest[n], v)) highest[n] = v;
  }
  std::vector<std::uint8_t> sign_changes(vertex_count, 0);
  for (const Triangle& t : mesh.triangles) {
    for (int i = 0; i < 3; ++i) {
      const VertexIndex v = t[i], a = t[(i + 1) % 3], b = t[(i + 2) % 3];
      const std::uint32_t n = region_node[regions.vertex_region[v]];
      if (n == kNoIndex || graph.nodes[n].extremum != ExtremumKind::kNone) continue;
      if (below_of(v, a) != below_of(v, b) && sign_changes[v] < 255) ++sign_changes[v];
    }
  }
  std::vector<VertexIndex> saddle(node_count, kNoIndex);
  for (VertexIndex v = 0; v < vertex_count; ++v) {
    if (!referenced[v]) continue;
    const std::uint32_t n = region_node[regions.vertex_region[v]];
    if (n == kNoIndex || graph.nodes[n].extremum != ExtremumKind::kNone) continue;
    const double mid = 0.5 * (heights[lowest[n]] + heights[highest[n]]);
    if (saddle[n] == kNoIndex || sign_changes[v] > sign_changes[saddle[n]] ||
        (sign_changes[v] == sign_changes[saddle[n]] &&
         std::abs(heights[v] - mid) < std::abs(heights[saddle[n]] - mid))) {
      saddle[n] = v;
    }
  }
  for (std::uint32_t n = 0; n < node_count; ++n) {
    Node& node = graph.nodes[n];
    if (lowest[n] == kNoIndex) return internal_error("a critical region holds no vertex");
    node.height_min = heights[lowest[n]];
    node.height_max = heights[highest[n]];
    for (std::uint32_t c : node.contours) {
      node.height_min = std::min(node.height_min, graph.contours[c].height);
      node.height_max = std::max(node.height_max, graph.contours[c].height);
    }
    const VertexIndex rep = node.extremum == ExtremumKind::kMinimum   ? lowest[n]
                            : node.extremum == ExtremumKind::kMaximum ? highest[n]
                                                                      : saddle[n];
    node.representative = mesh.positions[rep];
    node.component = input.vertex_component[rep];
  }

  // Arcs: from every node up through each loop above it, across regular
  // regions, to the next critical one. Each arc is found once, from below.
  std::vector<std::uint32_t> region_arc(region_count, kNoIndex);
  for (std::uint32_t n = 0; n < node_count; ++n) {
    for (std::uint32_t start : graph.nodes[n].contours) {
      if (regions.contour_below[start] != node_region[n]) continue;
      const auto arc_id = static_cast<std::uint32_t>(graph.arcs.size());
      Arc arc;
      arc.lower_node = n;
      std::uint32_t c = start;
      for (;;) {
        arc.contours.push_back(c);
        graph.contours[c].arc = arc_id;
        const RegionIndex up = regions.contour_above[c];
        if (region_node[up] != kNoIndex) {
          arc.upper_node = region_node[up];
          break;
        }
        region_arc[up] = arc_id;
        const Region& regular = regions.regions[up];
        c = regions.contour_above[regular.contours[0]] == up ? regular.contours[1]
                                                             : regular.contours[0];
      }
      graph.arcs.push_back(std::move(arc));
    }
  }

  // Invariants per component: sum of (2 - degree) = Euler characteristic,
  // independent cycles = genus, one graph component.
  const std::size_t component_count = input.topology.components.size();
  graph.components.resize(component_count);
  UnionFind joined(node_count);
  for (const Arc& arc : graph.arcs) {
    joined.unite(arc.lower_node, arc.upper_node);
    ++graph.components[graph.nodes[arc.lower_node].component].arcs;
  }
  for (std::uint32_t n = 0; n < node_count; ++n) {
    GraphComponent& c = graph.components[graph.nodes[n].component];
    ++c.nodes;
    c.node_sum += 2 - static_cast<long>(graph.nodes[n].contours.size());
    if (joined.find(n) == n) ++c.graph_components;
  }
  for (std::size_t i = 0; i < component_count; ++i) {
    GraphComponent& c = graph.components[i];
    c.euler = input.topology.components[i].euler;
    c.genus = input.topology.components[i].genus.value_or(0);
    c.loops = static_cast<long>(c.arcs) - static_cast<long>(c.nodes) +
              static_cast<long>(c.graph_components);
  }

  if (trace) {
    trace->contours = std::move(contours);
    trace->regions = std::move(regions);
    trace->region_node = std::move(region_node);
    trace->region_arc = std::move(region_arc);
  }
  return graph;
}

}  // namespace ergc::erg
