// The error-bounded encoder (`ergc encode --max-error`): a closed loop that
// chooses the slicing and the intermediate sections of a sketch until its
// decoded surface lies within a distance of the original.
//
// The loop knows graphs and sketches only. How a graph is built at a slice
// count and how a sketch is decoded and measured are given to it by the
// caller (api/encode.cpp), so the encoder does not depend on the decoder.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/sketch.h"
#include "core/topology.h"
#include "encoder/sketch_builder.h"
#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "ergc/encode.h"
#include "ergc/status.h"

namespace ergc::encoder {

//! A point of one surface farther than the target from the other.
struct FarPoint {
  Vec3 point;
  double distance = 0;
};

//! What decoding and measuring one candidate sketch gave.
struct SketchTrial {
  std::size_t bytes = 0;
  //! False when the sketch could not be decoded to the original's topology;
  //! the distances are then meaningless.
  bool decoded = false;
  double hausdorff = 0;  //!< symmetric, absolute (the caller's meter)
  double mean = 0;       //!< of a trial measured by ergc::compare's meter, else 0
  //! Samples of either surface farther than the target, farthest first.
  std::vector<FarPoint> far;
};

//! The graph of the mesh at `slices` uniform levels, or when `levels` is not
//! empty at those heights (ascending).
using GraphAtSlices =
    std::function<Expected<ReebGraph>(int slices, const std::vector<double>& levels)>;
//! The bytes of `sketch`, and when `decode` is set its decoded surface
//! measured against the original with far points beyond `target`.
using SketchMeter =
    std::function<Expected<SketchTrial>(const Sketch& sketch, bool decode, double target)>;

struct BoundedSketch {
  Sketch sketch;
  ReebGraph graph;  //!< the graph it was made from
  int slices = 0;   //!< the slice count the loop chose
  std::size_t sections = 0;
  std::size_t added_levels = 0;  //!< levels added through node regions
  std::size_t trials = 0;        //!< sketches decoded and measured
  SketchTrial trial;             //!< the chosen sketch's own measurement
  bool met = false;              //!< trial.hausdorff <= the target
  SketchReport report;
};

//! The slice counts the loop tries, coarse to fine.
const std::vector<int>& slice_ladder();

//! The smallest sketch the loop finds whose decoded surface is within
//! `target` (absolute) of the original by `measure`, else the one closest to
//! it (met false). For each slice count of the ladder, coarse first: the
//! critical sections alone, then while the distance exceeds the target, on
//! every arc and between every two of its kept sections where a far point
//! lies, the contour nearest the farthest of them, and for every node with a
//! far point that no section can reach (its nearest contour bounds the node)
//! a level at the farthest one's height (levels_for); finer slicings are tried
//! while their critical sections alone are smaller than the best sketch
//! found. Contours are simplified within `simplify_fraction` of the target
//! (at most half a level spacing). `settings` gives bits and grid. The
//! sketch's intermediate sections are tagged with the chunk of a progressive
//! file they go into (SketchContour::chunk): one per round that added them.
Expected<BoundedSketch> encode_within(double target, double simplify_fraction,
                                      const TopologyReport& topology,
                                      const EncodeSettings& settings, const GraphAtSlices& graph_at,
                                      const SketchMeter& measure);

}  // namespace ergc::encoder
