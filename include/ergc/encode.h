// Mesh -> shape sketch: the ERG's critical sections and graph in a compact
// .erg container (docs/FORMAT.md).
#pragma once

#include <cstddef>
#include <string>

#include "ergc/export.h"
#include "ergc/mesh.h"
#include "ergc/reeb_graph.h"
#include "ergc/sketch_info.h"
#include "ergc/status.h"

namespace ergc {

//! Which contours besides the critical sections a sketch keeps along its arcs.
struct SectionSettings {
  //! Intermediate sections kept per arc, spread evenly along its chain.
  int sections_per_arc = 0;
  //! When > 0 (relative to the bounding-box diagonal), intermediate sections
  //! are chosen where the contour shape changes by more than this instead;
  //! sections_per_arc is then ignored.
  double tolerance = 0;
};

//! The default contour simplification as a fraction of the mean level spacing.
inline constexpr double kDefaultSimplifyFraction = 0.5;
//! The default coarse-grid step as a fraction of the simplification tolerance.
inline constexpr double kDefaultGridFraction = 1.0;

//! Everything that chooses a sketch's bytes, each in one place.
struct EncodeSettings {
  GraphSettings graph;
  SectionSettings sections;
  //! Quantization bits per coordinate over the bounding-box diagonal, 4..24.
  //! The encoder snaps every point to this grid and checks the topology on
  //! it; the container stores that grid, so the two cannot disagree.
  int bits = 12;
  //! Contour simplification tolerance relative to the bounding-box diagonal;
  //! < 0 means kDefaultSimplifyFraction of the mean level spacing; 0 disables it.
  double simplify = -1;
  //! Contour points go onto the coarsest sub-grid whose step is at most this
  //! fraction of the simplification tolerance, level by level, where that
  //! keeps the level's topology. 0 keeps every point on the fine grid.
  double grid_fraction = kDefaultGridFraction;
  //! Store the point stream through Draco instead of the range coder.
  bool draco = false;
};

//! What encoding did, besides the bytes.
struct EncodeReport {
  ContainerInfo container;
  std::size_t points_before_simplification = 0;
  double simplify_tolerance = 0;  //!< the absolute tolerance used
};

struct Encoded {
  std::string bytes;  //!< the .erg container
  ReebGraph graph;    //!< the graph the sketch was made from
  EncodeReport report;
};

//! The sketch of `mesh`: its ERG (reeb_graph), the critical sections plus
//! the chosen intermediate ones, snapped to the grid of `settings.bits` and
//! simplified without changing the topology, as container bytes. The same
//! mesh and settings always give the same bytes. Errors: those of
//! reeb_graph, and kUsage for settings out of range.
ERGC_API Expected<Encoded> encode(const Mesh& mesh, const EncodeSettings& settings = {});

}  // namespace ergc
