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

struct EncodeOptions {
  SectionOptions sections;
  int bits = 12;  //!< the container's quantization bits
  //! Simplification tolerance relative to the bounding-box diagonal; < 0
  //! means the default, kDefaultSimplifyFraction of the mean level spacing;
  //! 0 disables simplification.
  double simplify = -1;
};

//! The default tolerance as a fraction of the mean spacing between levels.
inline constexpr double kDefaultSimplifyFraction = 0.5;

struct EncodeReport {
  double tolerance = 0;  //!< the absolute simplification tolerance used
  std::size_t snapped_duplicates = 0;
  SimplificationReport simplification;
};

//! The sketch of `graph` (built on the mesh `topology` describes), ready for
//! the codec: sections chosen, points on the grid of `options.bits`, contours
//! simplified without changing the topology.
Sketch encode_graph(const erg::ReebGraph& graph, const TopologyReport& topology,
                    const EncodeOptions& options, EncodeReport* report = nullptr);

}  // namespace ergc::encoder
