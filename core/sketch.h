// The Sketch: everything a .erg container holds, and all the decoder may use
// (DESIGN "Sketch"). Flat arrays with plain indices; no pointers into meshes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "ergc/mesh.h"
#include "ergc/node_type.h"
#include "ergc/topology.h"

namespace ergc {

//! A closed polygon in a level plane, as 2D coordinates in that plane's frame
//! (PlaneFrame::from_direction(direction)). Oriented as the surface induces:
//! walking along it, the surface above the level lies on the left when seen
//! from outside (so an outer loop runs counter-clockwise seen from above).
struct SketchContour {
  std::uint32_t level = 0;  //!< index into Sketch::levels
  std::vector<std::array<double, 2>> points;
  //! The chunk of a progressive sketch (format v4) it arrives in: 0 with the
  //! graph and the critical sections, k > 0 the k-th refinement. Only an
  //! arc's intermediate sections may arrive after chunk 0; the chunks in use
  //! are 0..K-1 with none empty.
  std::uint32_t chunk = 0;
};

struct SketchNode {
  NodeType type = NodeType::kMinimum;
  ExtremumKind extremum = ExtremumKind::kNone;
  std::vector<std::uint32_t> contours;  //!< its boundary loops (the critical sections)
  Vec3 representative;                  //!< extreme vertex of an extremum, saddle vertex otherwise
  std::uint32_t component = 0;
};

//! A tube of the surface from a lower node to an upper one through the
//! listed sections, lowest first: front() is a boundary contour of
//! lower_node, back() one of upper_node (the same contour when the arc is
//! empty), and any contours between are intermediate sections.
struct SketchArc {
  std::uint32_t lower_node = 0, upper_node = 0;
  std::vector<std::uint32_t> contours;
};

//! What the error-bounded encoder aimed at and achieved, relative to the
//! original's bounding-box diagonal; all 0 for a sketch of fixed slicing.
struct ErrorRecord {
  double max_error = 0;      //!< the target
  double hausdorff_rel = 0;  //!< the decoded surface's symmetric Hausdorff distance
  double mean_rel = 0;       //!< and mean distance
};

//! The measured distances of a prefix of a progressive sketch's chunks.
struct PrefixError {
  double hausdorff_rel = 0;
  double mean_rel = 0;
};

struct Sketch {
  OriginalStats original;
  ErrorRecord error;  //!< of the whole sketch, all its chunks
  //! Entry k: the error of chunks 0..k decoded, for every chunk but the last
  //! (whose prefix is the whole sketch: `error`). Empty when there is one
  //! chunk or error.max_error is 0 (nothing measured).
  std::vector<PrefixError> prefix_errors;
  Vec3 direction{0, 0, 1};     //!< unit height direction
  std::vector<double> levels;  //!< heights along `direction`, ascending
  std::vector<SketchContour> contours;
  std::vector<SketchNode> nodes;
  std::vector<SketchArc> arcs;
  //! The quantization grid the points are on: `bits` bits per coordinate
  //! over the original's bounding box diagonal (core/quantization_grid.h).
  //! The encoder snaps to it and checks the topology there; the container
  //! stores points on this grid and records it, so the two never disagree.
  int bits = 12;
  //! How the decoder splits long ring edges (decoder/rings.h,
  //! split_spacing): where longer than the error target (true: format 5) or
  //! at the fine ring spacing (false: files of format 4 and earlier, whose
  //! recorded distances were measured on that decode and so stay right).
  bool split_rings_at_target = true;
};

}  // namespace ergc
