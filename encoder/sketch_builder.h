// Graph -> Sketch: the critical sections, the graph, and optionally
// intermediate sections along arcs (paper section 6).
#pragma once

#include "core/sketch.h"
#include "core/topology.h"
#include "erg/reeb_graph.h"

namespace ergc::encoder {

struct SectionOptions {
  //! Intermediate sections kept per arc, spread evenly along its chain.
  int sections_per_arc = 0;
  //! When > 0 (relative to the bounding-box diagonal), intermediate sections
  //! are chosen where the contour shape changes most instead (shape_sections);
  //! sections_per_arc is then ignored.
  double tolerance = 0;
};

//! The sketch of `graph` for the mesh described by `topology`: every node's
//! boundary contours, every arc's end contours plus the chosen intermediate
//! ones, as 2D points in their level planes. Levels no kept contour uses are
//! dropped. Points are copied exactly (no simplification, no quantization).
Sketch build_sketch(const erg::ReebGraph& graph, const TopologyReport& topology,
                    const SectionOptions& options = {});

}  // namespace ergc::encoder
