// How far apart two surfaces are, and whether one cuts through itself: the
// geometric half of `ergc compare` (the topological half is core/topology.h).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>

#include "ergc/mesh.h"
#include "ergc/status.h"

namespace ergc::mesh_compare {

struct DistanceReport {
  double hausdorff = 0;  //!< symmetric: max(a_to_b, b_to_a)
  double a_to_b = 0;     //!< largest distance from a sample of A to B
  double b_to_a = 0;
  double mean = 0;  //!< mean over the samples of both sides
  std::size_t samples = 0;
};

//! Symmetric Hausdorff and mean distance between the surfaces of `a` and `b`,
//! sampled: every vertex of each mesh plus `samples_per_mesh` points spread
//! uniformly by area over its triangles (a fixed seed, so the result is
//! reproducible), each measured to the nearest point of the other surface
//! through a CGAL AABB tree of its triangles. Both meshes need at least one
//! non-degenerate triangle (else kUsage).
//!
//! The two trees are built and the queries answered on all cores; the result
//! does not depend on the number of threads (sums are taken per fixed chunk,
//! in order). `on_progress`, when set, is called on the calling thread with
//! the fraction of queries answered, about ten times a second.
Expected<DistanceReport> mesh_distance(const Mesh& a, const Mesh& b,
                                       std::size_t samples_per_mesh = 100000,
                                       const std::function<void(double)>& on_progress = {});

//! Whether two non-adjacent triangles of `mesh` intersect (CGAL
//! Polygon_mesh_processing::does_self_intersect; triangles sharing a vertex or
//! an edge intersect only when they overlap beyond it). Empty when the mesh is
//! not a polygon mesh CGAL can build (non-manifold edges or vertices).
std::optional<bool> self_intersects(const Mesh& mesh);

}  // namespace ergc::mesh_compare
