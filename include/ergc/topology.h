// What ergc measures of a mesh's topology (`ergc info`): the report type and
// the one call that fills it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ergc/export.h"
#include "ergc/mesh.h"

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

struct ERGC_API TopologyReport {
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

//! Measures everything in TopologyReport: counts, components, boundary and
//! non-manifold defects, orientability, Euler characteristic and genus.
//! Linear in the mesh size; any mesh is accepted (defects are reported, not
//! refused).
ERGC_API TopologyReport topology(const Mesh& mesh);

//! The genus of each component in ascending order, -1 where it is undefined
//! (a non-manifold or non-orientable component): the multiset two meshes of
//! the same topology share whatever order their components come in.
ERGC_API std::vector<long> sorted_genus(const TopologyReport& report);

//! Whether two measured meshes have the same topology: closedness,
//! manifoldness, orientability, boundary loops, Euler characteristic and the
//! genus per component as multisets (sorted_genus). What `ergc compare`
//! calls equal (Comparison::same_topology).
ERGC_API bool same_topology(const TopologyReport& a, const TopologyReport& b);

//! The report as the JSON object `ergc info --json` prints for a mesh, less
//! what the tool adds (file, format, polygons, triangulated_polygons,
//! seconds): vertices faces edges components boundary_edges ... euler genus
//! genus_per_component bbox{min,max,diagonal}; an undefined genus is null.
//! One definition of those keys for the tool and the Python module.
ERGC_API std::string topology_json(const TopologyReport& report);

//! What a sketch stores of the mesh it was made from, so that a decoder can
//! prove its output keeps it.
struct OriginalStats {
  std::uint64_t vertices = 0;
  std::uint64_t faces = 0;
  std::int64_t euler = 0;
  std::vector<std::int32_t> genus_per_component;  //!< in order of first triangle
  BoundingBox bounding_box;

  std::size_t components() const { return genus_per_component.size(); }
  std::int64_t genus() const {
    std::int64_t sum = 0;
    for (std::int32_t g : genus_per_component) sum += g;
    return sum;
  }
};

//! The stored genus of each component in ascending order, comparable with
//! sorted_genus of a measured mesh.
ERGC_API std::vector<long> sorted_genus(const OriginalStats& original);

}  // namespace ergc
