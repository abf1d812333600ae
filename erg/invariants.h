// The ERG's invariants (paper section 5: the Morse relation; DESIGN "Graph"),
// measured per mesh component: sum over nodes of (2 - degree) equals the
// Euler characteristic, independent cycles equal the genus, and the graph of
// a component is connected.
#pragma once

#include <vector>

#include "ergc/reeb_graph.h"
#include "ergc/topology.h"

namespace ergc::erg {

//! One GraphComponent per entry of `components` (the mesh's, in order of
//! first triangle): its nodes, arcs, sum over nodes of (2 - degree), graph
//! components and independent cycles (arcs - nodes + graph components), with
//! the component's Euler characteristic and genus to check them against
//! (GraphComponent::morse_ok). A node belongs to the component its `component`
//! names, an arc to its lower node's; every arc joins two nodes of one component.
std::vector<GraphComponent> measure_invariants(const std::vector<Node>& nodes,
                                               const std::vector<Arc>& arcs,
                                               const std::vector<ComponentTopology>& components);

}  // namespace ergc::erg
