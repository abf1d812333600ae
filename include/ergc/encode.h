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

//! The default bound on the decoded surface's distance from the original,
//! relative to its bounding-box diagonal (`ergc encode`'s default too).
inline constexpr double kDefaultMaxError = 0.02;

//! Everything that chooses a sketch's bytes, each in one place.
struct EncodeSettings {
  GraphSettings graph;
  SectionSettings sections;
  //! When > 0, the error-bounded encoder: the slice count (graph.slices is
  //! ignored) and the intermediate sections (`sections` is ignored) are
  //! chosen by decoding and measuring candidate sketches until the symmetric
  //! Hausdorff distance between the decoded surface and the mesh is at most
  //! max_error x the bounding-box diagonal, or no candidate gets closer
  //! (EncodeReport::error_met says which). 0: the paper's fixed slicing.
  double max_error = kDefaultMaxError;
  //! Tries +z and the mesh's three principal axes (graph.direction is then
  //! ignored) and keeps the smallest sketch within max_error (the closest
  //! to it when none is; under fixed slicing the smallest).
  bool auto_direction = false;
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
  //! The error-bounded encoder's outcome (all 0 under fixed slicing): the
  //! target, and the decoded sketch's symmetric Hausdorff and mean distance
  //! from the mesh, relative to its diagonal, measured as ergc::compare does
  //! (every vertex of both plus 100,000 area samples each).
  double max_error = 0;
  double hausdorff_rel = 0;
  double mean_rel = 0;
  bool error_met = false;    //!< hausdorff_rel <= max_error
  int slices = 0;            //!< the slice count chosen
  std::size_t sections = 0;  //!< intermediate sections kept
  //! Levels the loop added at the height of far points in node regions,
  //! beyond the slices and the graph's own refinements.
  std::size_t added_levels = 0;
  std::size_t trials = 0;  //!< candidate sketches decoded and measured
  Vec3 direction;          //!< the unit height direction used
  std::size_t directions_tried = 1;
};

struct Encoded {
  std::string bytes;  //!< the .erg container
  ReebGraph graph;    //!< the graph the sketch was made from
  EncodeReport report;
};

//! The sketch of `mesh`: its ERG (reeb_graph), the critical sections plus
//! the chosen intermediate ones, snapped to the grid of `settings.bits` and
//! simplified without changing the topology, as container bytes. With
//! settings.max_error > 0 the slicing and sections are chosen by the
//! error-bounded loop (encoder/error_bounded.h), and the target and the
//! achieved distances are stored in the sketch. The same mesh and settings
//! always give the same bytes. Errors: those of reeb_graph, and kUsage for
//! settings out of range.
ERGC_API Expected<Encoded> encode(const Mesh& mesh, const EncodeSettings& settings = {});

}  // namespace ergc
