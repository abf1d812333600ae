// Contour tracing and insertion into the mesh (paper section 4; DESIGN "Contour
// insertion (T*)").
//
// T* is kept implicit and flat: every edge that crosses a level gets one cut
// vertex per crossed level, numbered contiguously per edge; inside each
// triangle the two cuts of one level are joined by a contour segment. No mesh
// surgery happens, so insertion is one linear pass however many levels there are.
#pragma once

#include <cstdint>
#include <vector>

#include "core/connectivity.h"
#include "ergc/mesh.h"
#include "ergc/reeb_graph.h"

namespace ergc::erg {

using CutIndex = std::uint32_t;
using SlabIndex = std::uint32_t;

//! One connected component of a level set: a simple closed polygon of cuts.
struct ContourLoop {
  std::uint32_t level = 0;     //!< index into the level heights
  std::vector<CutIndex> cuts;  //!< in order, oriented with the part above on the left
};

//! The level sets of a mesh inserted as constraints.
struct ContourSet {
  //! slab[v]: how many levels lie below vertex v; the slab between level s-1
  //! and level s is slab s.
  std::vector<SlabIndex> vertex_slab;
  //! Cuts of edge e are cut_begin[e] .. cut_begin[e + 1] - 1, lowest level first.
  std::vector<CutIndex> cut_begin;
  std::vector<Vec3> cut_position;
  std::vector<std::uint32_t> cut_level;
  //! The triangle holding the contour segment that leaves each cut.
  std::vector<FaceIndex> cut_triangle;
  //! The next cut along its contour.
  std::vector<CutIndex> cut_next;
  std::vector<std::uint32_t> cut_contour;
  std::vector<ContourLoop> contours;

  std::size_t cut_count() const { return cut_position.size(); }
};

//! Inserts every level of `levels` (sorted, none equal to a vertex height) into
//! a closed, consistently oriented manifold mesh whose edges are `edges` and
//! whose vertex heights are `heights`. Orientation: following a contour, the
//! surface above the level lies on the left when seen from outside.
ContourSet insert_contours(const Mesh& mesh, const MeshEdges& edges,
                           const std::vector<double>& heights, const std::vector<double>& levels);

//! The loops of `contours` as the graph's polygons (one Contour per
//! ContourLoop, same order), at the heights `levels` they were cut at. Their
//! `arc` is left for arc tracing (erg/arcs.h) to set.
std::vector<Contour> contour_polygons(const ContourSet& contours,
                                      const std::vector<double>& levels);

}  // namespace ergc::erg
