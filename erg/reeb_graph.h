// The Extended Reeb Graph (paper sections 3 and 5; DESIGN "Classification" and
// "Graph"): critical areas of a closed mesh under a height function as nodes,
// chains of regular areas between them as arcs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "erg/prepared_mesh.h"
#include "ergc/mesh.h"
#include "ergc/reeb_graph.h"
#include "ergc/status.h"

namespace ergc::erg {

//! What T* costs per crossing of an edge by a level (a vertex, two
//! triangles, a contour point and their bookkeeping), measured: 75 bytes on
//! fertility from 1,000 to 100,000 slices.
inline constexpr std::uint64_t kBytesPerLevelCrossing = 80;

//! What the build leaves besides the graph, for exports of T* (region colours).
struct ErgTrace {
  ContourSet contours;
  RegionSet regions;
  std::vector<std::uint32_t> region_node;  //!< node of a critical region, else kNoIndex
  std::vector<std::uint32_t> region_arc;   //!< arc of a regular region, else kNoIndex
};

//! Builds the ERG of a prepared mesh (a closed, consistently oriented,
//! orientable manifold). Levels that meet a vertex height are nudged; regions
//! of genus > 0 (a handle hidden between two levels) or with no boundary (a
//! component inside one slab) get further levels until none is left.
//! Fails with kUsage for options it cannot use (fewer than one slice; no level
//! inside the height range; levels that cross the mesh's edges so often that T* would need
//! more than options.memory_limit, counted exactly before anything is cut), kTopology when a
//! component lies flat in a level plane (the height is constant on it) and kInternal if refinement
//! does not converge.
Expected<ReebGraph> build_erg(const PreparedMesh& input, const GraphSettings& options,
                              ErgTrace* trace = nullptr);

}  // namespace ergc::erg
