// Graph -> Sketch: the critical sections, the graph, and optionally
// intermediate sections along arcs (paper section 6).
#pragma once

#include "core/sketch.h"
#include "ergc/encode.h"
#include "core/topology.h"
#include "erg/reeb_graph.h"

namespace ergc::encoder {

//! The sketch of `graph` for the mesh described by `topology`: every node's
//! boundary contours, every arc's end contours plus the chosen intermediate
//! ones, as 2D points in their level planes. Levels no kept contour uses are
//! dropped. Points are copied exactly (no simplification, no quantization).
Sketch build_sketch(const ReebGraph& graph, const TopologyReport& topology,
                    const SectionSettings& options = {});

}  // namespace ergc::encoder
