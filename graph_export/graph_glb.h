// The ERG as a GLB scene: T* coloured by region (minima blue, maxima red,
// saddles green, degenerate purple, handle-like orange, macro cyan, regular
// grey), every contour as a line loop, and the graph as points (nodes, by
// type) and lines (arcs through the centroids of their contours): the paper's
// Fig. 9 in any glTF viewer.
#pragma once

#include <string>

#include "erg/reeb_graph.h"
#include "erg/retiled_mesh.h"
#include "ergc/status.h"

namespace ergc::graph_export {

//! GLB bytes; `retiled` must come from the same build as `trace`.
Expected<std::string> graph_glb(const ReebGraph& graph, const erg::RetiledMesh& retiled,
                                const erg::ErgTrace& trace);

}  // namespace ergc::graph_export
