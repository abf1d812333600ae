// The Extended Reeb Graph (paper sections 3 and 5; DESIGN "Classification" and
// "Graph"): critical areas of a closed mesh under a height function as nodes,
// chains of regular areas between them as arcs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/status.h"
#include "erg/prepared_mesh.h"

namespace ergc::erg {

//! Every node has exactly one type; degenerate and handle-like areas are
//! extrema spread over several loops (ExtremumKind says which way they open).
enum class NodeType : std::uint8_t {
  kMinimum,
  kMaximum,
  kSaddle,
  kDegenerate,
  kHandleLike,
  kMacro
};
enum class ExtremumKind : std::uint8_t { kNone, kMinimum, kMaximum };

//! "min", "max", "saddle", "degenerate", "handle_like", "macro" (the JSON names).
const char* node_type_name(NodeType type);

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

struct ReebGraph {
  Vec3 direction{0, 0, 1};
  std::vector<double> levels;  //!< final level heights, ascending
  int requested_levels = 0;    //!< slices or explicit levels asked for
  int nudged_levels = 0;       //!< levels moved off vertex heights
  int refinements = 0;         //!< levels added inside regions that hid a handle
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

struct ErgOptions {
  Vec3 direction{0, 0, 1};     //!< unit height direction
  int slices = 32;             //!< uniform levels, used when `levels` is empty
  std::vector<double> levels;  //!< explicit heights along `direction`
  //! The most memory slicing may take, in bytes; 0: what the machine has
  //! available (core/memory.h).
  std::uint64_t memory_limit = 0;
};

//! What T* costs per crossing of an edge by a level (a vertex, two
//! triangles, a contour point and their bookkeeping), measured: 75 bytes on
//! fertility from 1,000 to 100,000 slices.
inline constexpr std::uint64_t kBytesPerLevelCrossing = 80;

//! What the build leaves besides the graph, for exports of T* (region colours).
struct ErgTrace {
  ContourSet contours;
  RegionSet regions;
  std::vector<std::uint32_t> region_node;  //!< node of a critical region, else kNoIndex
  std::vector<std::uint32_t> region_arc;   //!< arc of a regular region, else kNoIndex
};

//! Builds the ERG of a prepared mesh (a closed, consistently oriented,
//! orientable manifold). Levels that meet a vertex height are nudged; regions
//! of genus > 0 (a handle hidden between two levels) or with no boundary (a
//! component inside one slab) get further levels until none is left.
//! Fails with kUsage for options it cannot use (no level inside the height
//! range; levels that cross the mesh's edges so often that T* would need
//! more than options.memory_limit, counted exactly before anything is cut), kTopology when a
//! component lies flat in a level plane (the height is constant on it) and kInternal if refinement
//! does not converge.
Expected<ReebGraph> build_erg(const PreparedMesh& input, const ErgOptions& options,
                              ErgTrace* trace = nullptr);

}  // namespace ergc::erg
