// Shape sketch -> closed surface, with the proof that it keeps the original's
// topology (DESIGN "Reconstruction").
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "ergc/export.h"
#include "ergc/mesh.h"
#include "ergc/progress.h"
#include "ergc/status.h"
#include "ergc/topology.h"

namespace ergc {

//! The share of the error a sketch was encoded for that a default
//! decimation (DecodeSettings::decimate; the command line's glTF outputs)
//! may add over the decoded surface. Half: on the 12 meshes of docs/glb.md
//! the GLB then lies 1.47-2.23 % from the original for a 2 % sketch
//! (1.58-2.05 % at a quarter) with 30-42 % fewer bytes.
inline constexpr double kDefaultDecimationShare = 0.5;
//! The decimation error (relative) of a sketch that records no encoding
//! error (fixed slicing, format 1 and 2): kDefaultDecimationShare of
//! encode's default --max-error 0.02, as for a default sketch.
inline constexpr double kDefaultDecimationError = 0.01;

struct DecodeSettings {
  //! Contours are resampled by arc length to this spacing when they hold more
  //! points than it needs, and their edges longer than four spacings are
  //! split; 0 means the original bounding box diagonal / 500.
  double ring_spacing = 0;
  //! Upper bound on the points of one decoded contour.
  int max_ring_points = 512;
  //! Taubin lambda|mu passes over the free (non-contour) vertices; 0 disables blending.
  int smoothing_iterations = 10;
  //! When false (the default) a surface whose topology differs from the
  //! original's is an error (kTopology); when true it is returned with
  //! Decoded::topology_ok false, for reports that show both.
  bool allow_topology_change = false;
  //! Decimation after blending (decoder/decimation.h): the extra distance
  //! allowed between the blended surface and the output, relative to the
  //! original's bounding-box diagonal as the container stores it. 0 keeps
  //! every triangle. Empty: `decimate` decides.
  std::optional<double> max_error;
  //! Without max_error or max_triangles: whether to decimate within
  //! kDefaultDecimationShare of the error the sketch was encoded for (its
  //! error record), or
  //! kDefaultDecimationError for a sketch without one. Off by default here
  //! (the command line turns it on for glTF outputs): it adds 0.2-0.7 s to
  //! a decode that takes 20 ms (docs/glb.md).
  bool decimate = false;
  //! A hard budget: at most this many triangles, whatever the distance; 0:
  //! none. When set, max_error is not applied.
  std::size_t max_triangles = 0;
  //! A byte budget: when > 0, only the longest prefix of whole chunks of a
  //! progressive sketch (format version 4) that lies within the file's
  //! first `max_bytes` bytes is decoded; a budget below the first chunk is
  //! kUsage. The whole file is still checked (a file cut short is refused).
  std::size_t max_bytes = 0;
  StageCallback on_stage;  //!< told each step as it starts
};

//! How the node patches were built, for reports and tests.
struct DecodeStats {
  std::size_t tubes = 0;           //!< bands between consecutive sections of an arc
  std::size_t retiled_bands = 0;   //!< of those, tiled otherwise because the default crossed
  std::size_t closed_fingers = 0;  //!< bands tiled after a ring's thin fingers were closed
  std::size_t planar_patches = 0;  //!< constrained Delaunay patches (caps, annuli, branchings)
  std::size_t split_patches = 0;  //!< saddles whose single loop is cut by a bridge for two partners
  std::size_t merged_patches = 0;       //!< macro-nodes: the loops of one side joined by corridors
  std::size_t fan_caps = 0;             //!< fallback caps: a fan to the representative point
  std::size_t hub_patches = 0;          //!< fallback: every loop joined by a short tube to a hub
  std::size_t unsmoothed_vertices = 0;  //!< put back after smoothing made their triangles cross
  std::size_t untangle_edits = 0;       //!< flips, splits and moves that took out crossings left
  std::size_t blended_choices = 0;   //!< patches chosen because they crossed nothing once blended
  std::size_t crossing_levels = 0;   //!< levels whose contours cross: no clean surface exists
  std::size_t unsearched_nodes = 0;  //!< nodes all of whose patches crossed, near crossing contours
};

struct Decoded {
  Mesh mesh;
  TopologyReport topology;  //!< measured on `mesh`
  OriginalStats original;   //!< what the container stored of the original
  //! Closed, manifold, consistently oriented, and the same genus per
  //! component as the original (components compared as multisets).
  bool topology_ok = false;
  std::string topology_message;  //!< when not ok: both values, e.g. "genus 3 in 1 component, ..."
  DecodeStats stats;
  std::size_t triangles_before_decimation = 0;  //!< the blended surface's
  //! The distance decimation added, relative to the original's diagonal, as
  //! compare's sampled symmetric Hausdorff distance measures it (0 when
  //! nothing was collapsed).
  double decimation_error = 0;
  //! Bits per coordinate for quantized GLB positions (WriteSettings) that
  //! round each vertex by at most a tenth of the error this decode allows:
  //! the decimation bound, or the one a default decimation holds; 10 to 16.
  int position_bits = 14;
  //! The chunks of the file, how many were decoded (all, but under
  //! DecodeSettings::max_bytes) and the bytes they take from its start.
  std::size_t chunks = 1;
  std::size_t chunks_read = 1;
  std::size_t bytes_read = 0;
  //! The distances the file stores for what was decoded (relative to the
  //! original's diagonal, rounded up; 0 when it stores none).
  double hausdorff_rel = 0;
  double mean_rel = 0;
};

//! Rebuilds a closed surface from container bytes alone (or from the sketch
//! a GLB carries, ergc/embedded_sketch.h, its messages naming it
//! "NAME: embedded sketch"; a GLB without one is kBadInput): a tube per arc
//! segment, a genus-0 patch per node, blending, decimation within
//! settings.max_error or settings.max_triangles, then the topology check.
//! `name` names the input in messages. Errors: kBadInput for corrupt bytes
//! or an inconsistent sketch; kTopology when the surface does not keep the
//! original's topology (unless settings.allow_topology_change); kUsage for a
//! negative or non-finite max_error, a max_triangles decimation cannot reach,
//! or settings.max_bytes below the file's first chunk.
ERGC_API Expected<Decoded> decode(std::string_view bytes, const std::string& name,
                                  const DecodeSettings& settings = {});

}  // namespace ergc
