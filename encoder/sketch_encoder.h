// The encoder pipeline (DESIGN "Sketch"): graph -> sections -> grid snapping
// -> topology-preserving simplification. The result is what formats'
// encode_sketch stores without further loss.
#pragma once

#include "core/sketch.h"
#include "core/topology.h"
#include "encoder/contour_simplification.h"
#include "encoder/sketch_builder.h"
#include "erg/reeb_graph.h"

namespace ergc::encoder {

//! The default coarse-grid step as a fraction of the simplification tolerance.
inline constexpr double kDefaultGridFraction = 1.0;

struct EncodeOptions {
  SectionOptions sections;
  int bits = 12;  //!< the container's quantization bits
  //! Simplification tolerance relative to the bounding-box diagonal; < 0
  //! means the default, kDefaultSimplifyFraction of the mean level spacing;
  //! 0 disables simplification.
  double simplify = -1;
  //! Contour points go onto the coarsest sub-grid of the codec's grid whose
  //! step is at most this fraction of the simplification tolerance (level by
  //! level, only where that keeps the level's topology; the codec stores such
  //! points in fewer bits). 0 keeps every point on the fine grid.
  double grid_fraction = kDefaultGridFraction;
};

//! The default tolerance as a fraction of the mean spacing between levels.
inline constexpr double kDefaultSimplifyFraction = 0.5;

struct EncodeReport {
  double tolerance = 0;  //!< the absolute simplification tolerance used
  std::size_t snapped_duplicates = 0;
  int grid_shift = 0;           //!< contour points on a grid of 2^grid_shift codec steps
  std::size_t fine_levels = 0;  //!< levels left on the fine grid to keep their topology
  //! node representatives left on the fine grid to stay on their side of their levels
  std::size_t fine_representatives = 0;
  SimplificationReport simplification;
};

//! The sketch of `graph` (built on the mesh `topology` describes), ready for
//! the codec: sections chosen, points on the grid of `options.bits`, contours
//! simplified without changing the topology.
Sketch encode_graph(const erg::ReebGraph& graph, const TopologyReport& topology,
                    const EncodeOptions& options, EncodeReport* report = nullptr);

}  // namespace ergc::encoder
