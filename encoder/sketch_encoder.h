// The encoder pipeline (DESIGN "Sketch"): graph -> sections -> grid snapping
// -> topology-preserving simplification. The result is what the container's
// encode_sketch stores without further loss.
#pragma once

#include "core/sketch.h"
#include "core/topology.h"
#include "encoder/contour_simplification.h"
#include "encoder/sketch_builder.h"
#include "erg/reeb_graph.h"

namespace ergc::encoder {

//! What encode_graph did to the graph's contours.
struct SketchReport {
  double tolerance = 0;  //!< the absolute simplification tolerance used
  std::size_t snapped_duplicates = 0;
  int grid_shift = 0;           //!< contour points on a grid of 2^grid_shift codec steps
  std::size_t fine_levels = 0;  //!< levels left on the fine grid to keep their topology
  //! node representatives left on the fine grid to stay on their side of their levels
  std::size_t fine_representatives = 0;
  SimplificationReport simplification;
};

//! The level spacing the slicing of `graph` asked for (refinement levels
//! squeezed in between would otherwise shrink it); 0 with fewer than two levels.
double requested_level_spacing(const ReebGraph& graph);

//! The sketch of `graph` (built on the mesh `topology` describes), ready for
//! the container: sections chosen, points on the grid of `settings.bits`
//! (recorded as Sketch::bits), contours simplified without changing the
//! topology. settings.graph and settings.draco are not used here.
Sketch encode_graph(const ReebGraph& graph, const TopologyReport& topology,
                    const EncodeSettings& settings, SketchReport* report = nullptr);
//! encode_graph with the given intermediate sections (settings.sections is
//! not used).
Sketch encode_graph(const ReebGraph& graph, const TopologyReport& topology,
                    const ArcSections& sections, const EncodeSettings& settings,
                    SketchReport* report = nullptr);

}  // namespace ergc::encoder
