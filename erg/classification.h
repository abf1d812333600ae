// Classification of regions (paper section 3; DESIGN "Classification"): which
// regions of T* are critical areas, and of which kind, from their boundary
// loops alone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/plane_frame.h"
#include "erg/regions.h"
#include "ergc/node_type.h"
#include "ergc/reeb_graph.h"

namespace ergc::erg {

//! What a critical region is.
struct NodeClass {
  NodeType type = NodeType::kMinimum;
  //! Which side of its loops an extremum lies on (also set for kMinimum and
  //! kMaximum); kNone for saddles and macro-nodes.
  ExtremumKind extremum = ExtremumKind::kNone;

  bool operator==(const NodeClass&) const = default;
};

//! The paper's table, for a region between two adjacent levels with
//! `loops_below` boundary loops on the level under it and `loops_above` on
//! the level over it (at least one loop in all):
//!   one loop: a minimum (its loop above it) or a maximum (below it);
//!   one loop below and one above: regular (nullopt);
//!   several loops, all on one side: a minimum or maximum area, degenerate
//!     when one loop contains all the others in their plane, else handle-like;
//!   loops on both sides: a saddle with three loops, a macro-node with more.
//! `one_loop_contains_the_others` is asked only when the answer depends on
//! it (several loops on one side), as it takes exact predicates on polygons.
std::optional<NodeClass> classify_region(std::size_t loops_below, std::size_t loops_above,
                                         const std::function<bool()>& one_loop_contains_the_others);

//! The critical regions of a slicing, as the graph's nodes.
struct CriticalRegions {
  //! In region order, with their type, extremum kind and boundary contours;
  //! heights, representative and component are left to erg/representatives.h.
  std::vector<Node> nodes;
  std::vector<std::uint32_t> region_node;  //!< node of a critical region, else kNoIndex
  std::vector<RegionIndex> node_region;    //!< region of each node
};

//! Classifies every region of `regions` (none without boundary: see
//! erg/refinement.h) with classify_region. `contours` are their polygons
//! (erg/contours.h: contour_polygons), `frame` the frame of the level planes.
CriticalRegions classify_regions(const RegionSet& regions, const std::vector<Contour>& contours,
                                 const PlaneFrame& frame);

}  // namespace ergc::erg
