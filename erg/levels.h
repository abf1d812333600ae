// Level placement along the height function (DESIGN "Levels", paper section 4:
// "the distance among planes is slightly adjusted locally").
#pragma once

#include <vector>

#include "erg/heights.h"
#include "ergc/reeb_graph.h"
#include "ergc/status.h"

namespace ergc::erg {

//! N levels at hmin + (k + 1/2)(hmax - hmin)/N, k = 0..N-1, strictly inside.
std::vector<double> uniform_levels(double hmin, double hmax, int count);

//! Makes `levels` usable for slicing: sorted, without duplicates, without
//! levels outside (hmin, hmax), and with every level that lies within a
//! relative epsilon of a vertex height moved to the middle of the gap between
//! the nearest vertex heights below and above it. Afterwards no level equals a
//! vertex height, so every level set is a disjoint union of simple closed
//! polygons. Only vertices with `referenced[v]` count. Adds the number of moved
//! levels to `*nudged`.
std::vector<double> place_levels(std::vector<double> levels, const std::vector<double>& heights,
                                 const std::vector<char>& referenced, double hmin, double hmax,
                                 int* nudged);

//! A level through the middle of a region whose vertex heights are
//! `region_heights` (reordered): in the gap between two distinct heights
//! nearest the median. False when all heights are equal.
bool split_level(std::vector<double>& region_heights, double& level);

//! The levels a graph starts from, before refinement.
struct InitialLevels {
  std::vector<double> heights;  //!< ascending, strictly inside the range, none at a vertex height
  int requested = 0;            //!< slices or explicit levels asked for
  int nudged = 0;               //!< levels moved off a vertex height
};

//! settings.levels, or settings.slices uniform levels when none are given,
//! made usable by place_levels. Fails with kUsage when fewer than one slice
//! is asked for or no explicit level lies strictly inside the height range,
//! and with kTopology when the heights have no range (the mesh is flat along
//! the direction, or so nearly that every uniform level meets a vertex).
Expected<InitialLevels> initial_levels(const GraphSettings& settings, const VertexHeights& heights);

}  // namespace ergc::erg
