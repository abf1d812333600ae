// Topology measurement: what `ergc info` reports, what the ERG requires of its
// input and what the decoder proves of its output.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/connectivity.h"
#include "core/mesh.h"

namespace ergc {

//! One connected component (vertices joined by edges).
struct ComponentTopology {
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::size_t boundary_loops = 0;
  long euler = 0;
  bool manifold = true;
  bool orientable = true;
  //! g = (2 - euler - boundary_loops) / 2; empty where it is undefined
  //! (a non-manifold or non-orientable component).
  std::optional<long> genus;
  //! Index of the component's first triangle in the mesh (its stable name).
  std::size_t first_face = 0;
};

struct TopologyReport {
  std::size_t vertices = 0;  //!< all positions, referenced or not
  std::size_t unreferenced_vertices = 0;
  std::size_t faces = 0;
  std::size_t edges = 0;
  std::size_t boundary_edges = 0;
  std::size_t boundary_loops = 0;
  std::size_t nonmanifold_edges = 0;     //!< edges with more than two triangles
  std::size_t nonmanifold_vertices = 0;  //!< pinched vertices and ends of non-manifold edges
  std::size_t degenerate_faces = 0;      //!< a repeated index or zero area
  std::size_t repeated_index_faces = 0;  //!< the subset with a repeated index
  std::size_t inconsistent_edges = 0;    //!< manifold edges both triangles traverse the same way
  bool manifold = true;                  //!< no non-manifold edge or vertex, no repeated index
  bool closed = false;                   //!< a closed 2-manifold: manifold and no boundary edge
  bool orientable = true;
  bool consistently_oriented = true;
  long euler = 0;                             //!< V - E + F over referenced vertices
  std::optional<long> genus;                  //!< sum over components; empty if any is undefined
  std::vector<ComponentTopology> components;  //!< in order of first triangle
  BoundingBox bounding_box;

  //! True when the ERG can be built: a closed orientable 2-manifold.
  bool is_closed_orientable_manifold() const { return closed && orientable && faces > 0; }
  //! A one-line statement of what keeps the mesh from being a closed orientable
  //! manifold, with counts; empty when it is one.
  std::string defects() const;
};

//! Measures everything in TopologyReport. Linear in the mesh size.
TopologyReport measure_topology(const Mesh& mesh);
//! The same, reusing edges already built for this mesh. When
//! `vertex_component` is given it receives each vertex's component index
//! (kNoIndex for unreferenced vertices).
TopologyReport measure_topology(const Mesh& mesh, const MeshEdges& edges,
                                std::vector<std::uint32_t>* vertex_component = nullptr);

}  // namespace ergc
