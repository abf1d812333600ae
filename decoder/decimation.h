// Topology-safe decimation of the decoded surface (DESIGN "Reconstruction":
// decimation after blending): fewer triangles within a distance bound or a
// triangle budget, the genus kept because every collapse keeps the link
// condition. The decoder's topology check still runs on the result.
#pragma once

#include <cstddef>
#include <functional>

#include "ergc/mesh.h"
#include "ergc/status.h"

namespace ergc::decoder {

//! How far a candidate lies from the surface it was decimated from (a
//! symmetric distance, absolute): the caller's meter, since the decoder does
//! not measure distances itself (compare/ does).
using DistanceMeter = std::function<Expected<double>(const Mesh& candidate)>;

struct DecimationBudget {
  //! The symmetric distance to the undecimated surface the result may reach
  //! (absolute); used when max_triangles is 0.
  double max_distance = 0;
  //! A hard budget: at most this many triangles, whatever the distance; 0: none.
  std::size_t max_triangles = 0;
};

struct DecimationReport {
  std::size_t triangles_before = 0;
  double distance = 0;  //!< the meter's value on the result (0 when nothing was collapsed)
  int attempts = 0;     //!< decimations run (a bound missed is retried tighter)
};

//! Decimates `surface` (closed, manifold, consistently oriented triangles)
//! by halfedge collapses on OpenMesh's half-edge mesh, cheapest first by the
//! quadric error (as OpenMesh's ModQuadricT measures it), each legal only
//! when OpenMesh's collapse test holds (the link condition: the genus and
//! the components cannot change), no face normal turns by 90 degrees or more,
//! no triangle gets an aspect ratio worse than 1:10 and, under a distance
//! bound, both directions stay within it: points sampled over every face of
//! `surface` (at most 45 per face) stay within it of the result, and points
//! on the same grid over each face a collapse makes stay within it of
//! `surface`. That holds the bound at the samples only, so the result is
//! measured with `meter` and, when it exceeds 90 % of max_distance (a
//! sampled meter's margin), decimated again from the start with a tighter
//! tolerance (at most six times, then `surface` is returned unchanged): what
//! is returned is within max_distance as `meter` measures. Under
//! max_triangles the guards are dropped one by one (aspect ratio, then
//! normal flips) when the budget is not reached with them. Errors: kUsage
//! when max_triangles cannot be reached without changing the topology (the
//! message gives the least count reached); kInternal when the surface is not
//! an oriented 2-manifold OpenMesh can hold; the meter's errors.
Expected<Mesh> decimate_surface(const Mesh& surface, const DecimationBudget& budget,
                                const DistanceMeter& meter, DecimationReport* report = nullptr);

}  // namespace ergc::decoder
