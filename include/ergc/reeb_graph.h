// The Extended Reeb Graph (paper sections 3 and 5; DESIGN "Classification" and
// "Graph"): critical areas of a closed mesh under a height function as nodes,
// chains of regular areas between them as arcs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ergc/export.h"
#include "ergc/mesh.h"
#include "ergc/node_type.h"
#include "ergc/progress.h"
#include "ergc/status.h"

namespace ergc {

//! A level-set component, as a closed polygon oriented with the surface above
//! it on the left (seen from outside).
struct Contour {
  std::uint32_t level = 0;  //!< index into ReebGraph::levels
  double height = 0;
  std::vector<Vec3> points;
  std::uint32_t arc = 0;  //!< the arc whose chain holds this contour
};

struct Node {
  NodeType type = NodeType::kMinimum;
  ExtremumKind extremum = ExtremumKind::kNone;
  double height_min = 0, height_max = 0;
  std::vector<std::uint32_t> contours;  //!< boundary loops; the node's degree is their count
  Vec3 representative;                  //!< extreme vertex of an extremum, saddle vertex otherwise
  std::uint32_t component = 0;          //!< mesh component, in order of first triangle
};

//! A maximal chain of regular areas from a lower node to an upper one. The
//! chain may be empty: then both nodes share its single contour.
struct Arc {
  std::uint32_t lower_node = 0, upper_node = 0;
  std::vector<std::uint32_t>
      contours;  //!< lowest first: front() bounds lower_node, back() upper_node
};

//! Invariants of one connected component (paper section 5: Morse relation).
struct GraphComponent {
  std::size_t nodes = 0, arcs = 0;
  long euler = 0;                    //!< of the mesh component
  long genus = 0;                    //!< of the mesh component
  long node_sum = 0;                 //!< sum over nodes of (2 - degree)
  long loops = 0;                    //!< independent cycles: arcs - nodes + graph components
  std::size_t graph_components = 0;  //!< must be 1
  bool morse_ok() const { return node_sum == euler && loops == genus && graph_components == 1; }
};

struct NodeCounts {
  std::size_t total = 0, min = 0, max = 0, saddle = 0, degenerate = 0, handle_like = 0, macro = 0;
};

struct ERGC_API ReebGraph {
  Vec3 direction{0, 0, 1};
  std::vector<double> levels;        //!< final level heights, ascending
  int requested_levels = 0;          //!< slices or explicit levels asked for
  int nudged_levels = 0;             //!< levels moved off vertex heights
  int refinements = 0;               //!< levels added inside regions that hid a handle
  std::size_t reoriented_faces = 0;  //!< input triangles flipped for a consistent outward winding
  std::vector<Contour> contours;
  std::vector<Node> nodes;
  std::vector<Arc> arcs;
  std::vector<GraphComponent> components;

  NodeCounts node_counts() const;
  long euler() const;
  long genus() const;
  long loops() const;
  bool morse_ok() const;
};

//! How the graph is built: the height function and its levels.
struct GraphSettings {
  Vec3 direction{0, 0, 1};     //!< unit height direction
  int slices = 32;             //!< uniform levels, used when `levels` is empty
  std::vector<double> levels;  //!< explicit heights along `direction`, ascending
  //! The most memory slicing may take, in bytes; 0: what the machine has
  //! available (core/memory.h).
  std::uint64_t memory_limit = 0;
  //! Told each step (checking topology, building the graph; encode adds its
  //! own) as it starts.
  StageCallback on_stage;
};

//! The ERG of `mesh` under the height dot(p, settings.direction) (DESIGN
//! "The algorithm"). The mesh must be a closed orientable 2-manifold, in any
//! number of components; it is oriented consistently and outwards first
//! (ReebGraph::reoriented_faces says how many triangles that flipped).
//! Errors: kTopology when the mesh is not a closed orientable manifold (the
//! message names the defects and their counts) or a component lies flat in a
//! level plane; kUsage for settings it cannot use (no slice, a direction that
//! is not a finite non-zero vector, no level inside the height range, or
//! levels crossing the mesh's edges so often that slicing would need more
//! than settings.memory_limit); kInternal when refinement does not converge.
ERGC_API Expected<ReebGraph> reeb_graph(const Mesh& mesh, const GraphSettings& settings);

}  // namespace ergc
