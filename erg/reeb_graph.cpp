#include "erg/reeb_graph.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/memory.h"
#include "erg/arcs.h"
#include "erg/classification.h"
#include "erg/contours.h"
#include "erg/heights.h"
#include "erg/invariants.h"
#include "erg/levels.h"
#include "erg/refinement.h"
#include "erg/representatives.h"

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

}  // namespace

Expected<ReebGraph> build_erg(const PreparedMesh& input, const GraphSettings& options,
                              ErgTrace* trace) {
  const double length = norm(options.direction);
  if (!(length > 0) || !std::isfinite(length)) return usage_error("the direction has no length");
  ReebGraph graph;
  graph.direction = options.direction * (1.0 / length);
  const VertexHeights heights = measure_heights(input.mesh, graph.direction);

  auto levels = initial_levels(options, heights);
  if (!levels) return levels.status();
  graph.requested_levels = levels->requested;
  graph.nudged_levels = levels->nudged;
  ERGC_RETURN_IF_ERROR(
      check_slicing_fits(input.edges, heights, levels->heights, options.memory_limit));
  auto slicing = slice_and_refine(input, heights, std::move(levels->heights));
  if (!slicing) return slicing.status();
  graph.levels = slicing->levels;
  graph.refinements = slicing->added_levels;
  graph.contours = contour_polygons(slicing->contours, graph.levels);

  CriticalRegions critical = classify_regions(slicing->regions, graph.contours,
                                              PlaneFrame::from_direction(graph.direction));
  graph.nodes = std::move(critical.nodes);
  ERGC_RETURN_IF_ERROR(place_representatives(input, heights, slicing->regions, critical.region_node,
                                             graph.contours, graph.nodes));
  ArcChains chains = trace_arcs(slicing->regions, graph.nodes, critical.region_node,
                                critical.node_region, graph.contours);
  graph.arcs = std::move(chains.arcs);
  graph.components = measure_invariants(graph.nodes, graph.arcs, input.topology.components);

  if (trace) {
    trace->contours = std::move(slicing->contours);
    trace->regions = std::move(slicing->regions);
    trace->region_node = std::move(critical.region_node);
    trace->region_arc = std::move(chains.region_arc);
  }
  return graph;
}

}  // namespace ergc::erg
