// How far apart two surfaces are, whether one cuts through itself, and how
// their topology and Reeb graphs differ (`ergc compare`).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "ergc/export.h"
#include "ergc/mesh.h"
#include "ergc/progress.h"
#include "ergc/reeb_graph.h"
#include "ergc/status.h"
#include "ergc/topology.h"

namespace ergc {

struct CompareSettings {
  //! Points sampled uniformly by area on each surface, besides its vertices.
  std::size_t samples_per_mesh = 100000;
  //! Both graphs are built at `slices` uniform levels of A's height range
  //! along `direction`, so their nodes and arcs line up.
  int slices = 32;
  Vec3 direction{0, 0, 1};
  //! Called on the calling thread with the fraction of distance queries
  //! answered, about ten times a second.
  std::function<void(double)> on_progress;
  StageCallback on_stage;  //!< told each step as it starts
};

struct Comparison {
  TopologyReport a, b;
  bool same_topology = false;  //!< closedness, manifoldness, euler, genus per component
  double hausdorff = 0;        //!< symmetric: max(a_to_b, b_to_a)
  double a_to_b = 0;           //!< largest distance from a sample of A to B
  double b_to_a = 0;
  double mean = 0;  //!< over the samples of both sides
  std::size_t samples = 0;
  //! Area-weighted mean angle (degrees) between each surface's normal and
  //! the other's at the nearest point, the mean of both directions: 0 for a
  //! surface against itself, how far shading differs otherwise. A closed
  //! orientable mesh's normals are taken pointing out, however it is wound.
  double normal_deviation_deg = 0;
  double diagonal = 0;  //!< of A's bounding box: the scale of the _rel values
  double hausdorff_rel() const { return diagonal > 0 ? hausdorff / diagonal : 0; }
  double mean_rel() const { return diagonal > 0 ? mean / diagonal : 0; }
  //! Whether two non-adjacent triangles of B intersect; empty when B is not
  //! a polygon mesh (non-manifold).
  std::optional<bool> b_self_intersects;
  //! The two graphs at A's levels, or why there is none (e.g. an open mesh).
  std::optional<ReebGraph> graph_a, graph_b;
  std::string graph_a_error, graph_b_error;
};

//! Measures A against B: topology of both, sampled symmetric Hausdorff and
//! mean distances (a fixed seed: reproducible, whatever the thread count),
//! B's self-intersection, and both Reeb graphs. Errors: kUsage when a mesh
//! has no non-degenerate triangle or the direction is not a finite non-zero
//! vector.
ERGC_API Expected<Comparison> compare(const Mesh& a, const Mesh& b,
                                      const CompareSettings& settings = {});

}  // namespace ergc
