// Arc tracing (paper section 5; DESIGN "Graph"): the maximal chains of regular
// regions between critical ones.
#pragma once

#include <cstdint>
#include <vector>

#include "erg/regions.h"
#include "ergc/reeb_graph.h"

namespace ergc::erg {

struct ArcChains {
  std::vector<Arc> arcs;
  std::vector<std::uint32_t> region_arc;  //!< arc of a regular region, else kNoIndex
};

//! Follows every loop above each node (the node on its lower side) upwards
//! across regular regions (two loops each) to the next critical region, so
//! that each arc is found once, from below; an arc whose two nodes share its
//! loop has no regular region. Numbers the arcs by lower node, then loop, and
//! sets the `arc` of every contour on a chain. `region_node` and
//! `node_region` map critical regions and nodes both ways (erg/classification.h).
ArcChains trace_arcs(const RegionSet& regions, const std::vector<Node>& nodes,
                     const std::vector<std::uint32_t>& region_node,
                     const std::vector<RegionIndex>& node_region, std::vector<Contour>& contours);

}  // namespace ergc::erg
