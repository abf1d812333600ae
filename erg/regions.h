// Region growing over T* (paper section 5; DESIGN "Regions"): the connected
// pieces of surface between adjacent levels, with their Euler counts.
#pragma once

#include <cstdint>
#include <vector>

#include "erg/contours.h"

namespace ergc::erg {

using RegionIndex = std::uint32_t;

struct Region {
  SlabIndex slab = 0;
  std::size_t vertices = 0;  //!< of T*: original vertices inside plus cuts on its boundary
  std::size_t edges = 0;
  std::size_t faces = 0;  //!< polygonal pieces of triangles (a triangulation changes no count)
  std::size_t original_vertices = 0;
  std::vector<std::uint32_t> contours;  //!< boundary loops, ascending id

  long euler() const {
    return static_cast<long>(vertices) - static_cast<long>(edges) + static_cast<long>(faces);
  }
  //! g = (2 - b - chi) / 2 (Euler's formula for a surface with b boundary loops).
  long genus() const { return (2 - static_cast<long>(contours.size()) - euler()) / 2; }
};

struct RegionSet {
  //! Pieces of triangle t are piece_begin[t] .. piece_begin[t + 1] - 1, one per
  //! slab it spans, lowest first.
  std::vector<std::uint32_t> piece_begin;
  std::vector<RegionIndex> piece_region;
  std::vector<Region> regions;
  //! For each contour, the region just below and just above it.
  std::vector<RegionIndex> contour_below;
  std::vector<RegionIndex> contour_above;
  //! The region holding each original vertex.
  std::vector<RegionIndex> vertex_region;

  //! The piece of triangle t in slab s (t must span s).
  std::uint32_t piece(FaceIndex t, SlabIndex s, SlabIndex lowest_slab_of_t) const {
    return piece_begin[t] + (s - lowest_slab_of_t);
  }
};

//! Splits the sliced surface into regions: pieces of triangles joined across
//! every unconstrained (sub-)edge, by union-find. Linear in the size of T*.
RegionSet grow_regions(const Mesh& mesh, const MeshEdges& edges, const ContourSet& contours);

}  // namespace ergc::erg
