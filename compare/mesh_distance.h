// How far apart two surfaces are, and whether one cuts through itself: the
// geometric half of `ergc compare` (the topological half is core/topology.h).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "ergc/mesh.h"
#include "ergc/status.h"

namespace ergc::mesh_compare {

struct DistanceReport {
  double hausdorff = 0;  //!< symmetric: max(a_to_b, b_to_a)
  double a_to_b = 0;     //!< largest distance from a sample of A to B
  double b_to_a = 0;
  double mean = 0;  //!< mean over the samples of both sides
  std::size_t samples = 0;
  //! The area-weighted mean angle, in degrees, between each surface's normal
  //! and the other's at the nearest point (the face normal of the nearest
  //! triangle), averaged over both directions: over the area samples, which
  //! are uniform by area. 0 when there are no area samples.
  double normal_deviation_deg = 0;
};

//! Triangles whose normals the normal deviation takes reversed, per
//! triangle of each mesh (1: reversed; empty: none). The distances do not
//! depend on them.
struct ReversedNormals {
  std::vector<std::uint8_t> a, b;
};

//! Symmetric Hausdorff and mean distance between the surfaces of `a` and `b`,
//! sampled: every vertex of each mesh plus `samples_per_mesh` points spread
//! uniformly by area over its triangles (a fixed seed, so the result is
//! reproducible), each measured to the nearest point of the other surface
//! through a CGAL AABB tree of its triangles; the same queries give the
//! normal deviation. Both meshes need at least one
//! non-degenerate triangle (else kUsage).
//!
//! The two trees are built and the queries answered on all cores; the result
//! does not depend on the number of threads (sums are taken per fixed chunk,
//! in order). `on_progress`, when set, is called on the calling thread with
//! the fraction of queries answered, about ten times a second.
Expected<DistanceReport> mesh_distance(const Mesh& a, const Mesh& b,
                                       std::size_t samples_per_mesh = 100000,
                                       const std::function<void(double)>& on_progress = {},
                                       const ReversedNormals& reversed = {});

//! mesh_distance(a, b, samples_per_mesh).hausdorff, from the same samples,
//! for a caller that needs nothing else (the decoder's decimation check):
//! a sample that cannot be farther than one already measured is not
//! searched for. The value is the same but, where a sample is equally near
//! two triangles, for its last bits.
Expected<double> hausdorff_distance(const Mesh& a, const Mesh& b,
                                    std::size_t samples_per_mesh = 100000);

//! mesh_distance(reference, b, samples_per_mesh) for many b, bit for bit,
//! with the reference's tree and samples built once (the error-bounded
//! encoder checks each candidate within its target, and each prefix of the
//! sketch, against the original). mesh_distance's frame follows the box of
//! both meshes, by a multiple of its scale: a b reaching far enough outside
//! the reference's bounding box to change it gets mesh_distance itself.
//! `reference` must outlive the meter.
class ReferenceDistance {
 public:
  //! kUsage when `reference` has no non-degenerate triangle.
  static Expected<ReferenceDistance> build(const Mesh& reference, std::size_t samples_per_mesh);
  ReferenceDistance(ReferenceDistance&&) noexcept;
  ReferenceDistance& operator=(ReferenceDistance&&) noexcept;
  ~ReferenceDistance();

  //! What mesh_distance(reference, mesh, samples_per_mesh) returns.
  Expected<DistanceReport> measure(const Mesh& mesh) const;

 private:
  friend class ReferenceMeter;  // shares the reference's tree
  struct State;
  explicit ReferenceDistance(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

//! The symmetric Hausdorff distance between the surfaces of `a` and `b`
//! within `error_bound` (absolute) of the true value, by CGAL's
//! bounded_error_symmetric_Hausdorff_distance: a subdivision of the
//! triangles with upper and lower bounds, sharing nothing with
//! mesh_distance's sampling, so it can check it. Slow on large meshes.
//! kUsage when a mesh is not a polygon mesh CGAL can build.
Expected<double> bounded_hausdorff(const Mesh& a, const Mesh& b, double error_bound);

//! A sample of one surface farther than asked from the other.
struct FarSample {
  Vec3 point;
  double distance = 0;
  bool on_reference = false;  //!< a sample of the reference (else of the measured mesh)
};

//! What ReferenceMeter::measure found. The largest distances are exact
//! when above the threshold; at or below it they are only bounds at most
//! the threshold.
struct Measurement {
  double reference_to_mesh = 0;  //!< largest distance from a reference sample to the mesh
  double mesh_to_reference = 0;
  double hausdorff() const { return std::max(reference_to_mesh, mesh_to_reference); }
  //! Every sample farther than the threshold, farthest first, at most the cap.
  std::vector<FarSample> far;
};

//! mesh_distance against one fixed reference surface measured many times
//! (the error-bounded encoder's loop): the reference's tree and samples are
//! built once. Samples are as mesh_distance's, but at most about
//! `max_vertex_samples` of each mesh's vertices are used (every k-th by
//! index; 0: all), so that a huge mesh does not make every measurement slow.
//! Not the meter of a reported value: that is mesh_distance.
class ReferenceMeter {
 public:
  //! kUsage when `reference` has no non-degenerate triangle.
  static Expected<ReferenceMeter> build(const Mesh& reference, std::size_t area_samples,
                                        std::size_t max_vertex_samples);
  //! The same meter, of the reference of `exact`, sharing its tree (on a
  //! 1.2M-triangle reference, building one took 5 % of an encode).
  static Expected<ReferenceMeter> build(const ReferenceDistance& exact, std::size_t area_samples,
                                        std::size_t max_vertex_samples);
  ReferenceMeter(ReferenceMeter&&) noexcept;
  ReferenceMeter& operator=(ReferenceMeter&&) noexcept;
  ~ReferenceMeter();

  //! Distances between the reference and `mesh` both ways, with the samples
  //! farther than `threshold` (at most `max_far` of them, the farthest).
  Expected<Measurement> measure(const Mesh& mesh, double threshold,
                                std::size_t max_far = 4096) const;

 private:
  struct State;
  explicit ReferenceMeter(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

//! Whether two non-adjacent triangles of `mesh` intersect (CGAL
//! Polygon_mesh_processing::does_self_intersect; triangles sharing a vertex or
//! an edge intersect only when they overlap beyond it). Empty when the mesh is
//! not a polygon mesh CGAL can build (non-manifold edges or vertices).
std::optional<bool> self_intersects(const Mesh& mesh);

}  // namespace ergc::mesh_compare
