// Whether a candidate node patch passes through the surface already built
// around it (DESIGN "Reconstruction"): a patch whose interior is lifted
// between two levels, or split across thin contours, can cut the bands that
// leave its own loops even though its connectivity is sound.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "ergc/mesh.h"

namespace ergc::decoder {

//! True when some triangle of `patch` crosses another triangle of `patch`
//! or one of `around` (both vertex index triples into `positions`), by the
//! rules of CGAL's self-intersection test: triangles sharing an edge cross
//! only when they fold flat onto each other, triangles sharing a vertex when
//! the edge opposite it in one meets the other, and a degenerate triangle of
//! `patch` crosses itself. CGAL's box intersection finds the candidate pairs.
bool patch_crosses(const std::vector<Vec3>& positions, std::span<const Triangle> patch,
                   std::span<const Triangle> around);

//! Triangles that one candidate patch after another is tested against (the
//! surface built around a band or a node): their boxes in a grid
//! (decoder/box_index.h), their planes and degeneracy found once, so a test
//! costs the patch's own sweep and a look-up per patch triangle rather than
//! a sweep of the patch with all of them. The positions of their corners
//! must not change while it is used.
class SurfaceAround {
 public:
  //! `positions` (which may grow) and `around` must outlive this object.
  SurfaceAround(const std::vector<Vec3>& positions, std::span<const Triangle> around);
  ~SurfaceAround();
  SurfaceAround(const SurfaceAround&) = delete;
  SurfaceAround& operator=(const SurfaceAround&) = delete;

  //! patch_crosses(positions, patch, around): the same answer.
  bool crossed_by(std::span<const Triangle> patch);

 private:
  struct Index;
  const std::vector<Vec3>& positions_;
  std::span<const Triangle> around_;
  std::unique_ptr<Index> index_;
};

//! The indices of the triangles that cross another one or are degenerate
//! (by the same rules), testing only pairs with at least one triangle whose
//! `subject` entry is true (one entry per triangle), in increasing order.
//! `boxes`: empty, or the triangles' bounding_box each, which the caller
//! already has.
std::vector<std::size_t> crossing_triangles(const std::vector<Vec3>& positions,
                                            std::span<const Triangle> triangles,
                                            const std::vector<bool>& subject,
                                            std::span<const BoundingBox> boxes = {});

//! The crossing pairs behind crossing_triangles, each (i, k) with i <= k
//! (i == k for a degenerate triangle), in increasing order.
std::vector<std::pair<std::size_t, std::size_t>> crossing_pairs(const std::vector<Vec3>& positions,
                                                                std::span<const Triangle> triangles,
                                                                const std::vector<bool>& subject);

//! Calls found(i, k) for the pairs crossing_pairs finds, in no particular
//! order, until it returns true: whether it did. Lets a caller that only
//! needs to know whether some count is reached stop there.
bool find_crossing_pair(const std::vector<Vec3>& positions, std::span<const Triangle> triangles,
                        const std::vector<bool>& subject,
                        const std::function<bool(std::size_t, std::size_t)>& found,
                        std::span<const BoundingBox> boxes = {});

//! Where the surface crosses itself, for measuring rather than deciding: a
//! point of each crossing pair's intersection (the mean of the points where
//! an edge of one passes through the other; for a degenerate, a folded or a
//! corner-sharing pair without such a point, the middle of the centroids).
std::vector<Vec3> crossing_points(const std::vector<Vec3>& positions,
                                  std::span<const Triangle> triangles);

//! Where two parts of a surface nearly touch: the corners, edge middles and
//! centroids of triangles that lie within `gap` of a triangle of another
//! part (`part` holds one label per triangle), each point once. Surfaces
//! closer than the slices can resolve, like the faces of CAD parts that
//! meet, are where a decoded surface may cross without the original doing so.
std::vector<Vec3> contact_points(const std::vector<Vec3>& positions,
                                 std::span<const Triangle> triangles,
                                 const std::vector<std::uint32_t>& part, double gap);

//! Where `mesh` crosses itself or two of its components come within `gap`
//! of each other: its crossing_points, then the contact_points between its
//! connected components.
std::vector<Vec3> crossing_or_contact_points(const Mesh& mesh, double gap);

//! Where two of the closed polylines `loops` (in one plane) meet, or one
//! meets itself anywhere but where consecutive segments share a corner: the
//! middle of every segment that meets another, in loop order (empty when
//! none does). No surface through those loops is free of self-intersections
//! there. CGAL's box intersection finds the candidate segment pairs, its
//! exact predicates decide.
std::vector<std::array<double, 2>> loop_crossings(
    std::span<const std::vector<std::array<double, 2>>> loops);

}  // namespace ergc::decoder
