// Cutting a loop in two for a split (DESIGN "Reconstruction"): a saddle's
// single loop, or a macro-node's loops joined into one, is cut by a bridge
// so that each half lies near its own group of partner loops. These are the
// plane geometry of that choice; decoder/reconstruction lays the bridges and
// tiles the halves.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "decoder/planar_patch.h"

namespace ergc::decoder {

inline double squared_distance(const Point2& a, const Point2& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1];
  return dx * dx + dy * dy;
}

//! Points of the plane ordered by their first coordinate, for nearest-point
//! queries that give exactly what a scan of every point gives (the same
//! squared distances, the least of them) while looking only at the points
//! whose first coordinate is close enough to matter.
class PointsByU {
 public:
  explicit PointsByU(const std::vector<Point2>& points);
  //! The squared distance from `x` to the nearest point (infinite when none).
  double nearest_squared(const Point2& x) const;

 private:
  std::vector<Point2> sorted_;
};

//! The distance from `x` to the nearest point of `to` (infinite when empty).
double nearest_distance(const Point2& x, const std::vector<Point2>& to);

//! The sum over `from` of each point's distance to the nearest of `to`.
double nearest_sum(const std::vector<Point2>& from, const std::vector<Point2>& to);
//! The same, with `to`'s index already built.
double nearest_sum(const std::vector<Point2>& from, const PointsByU& to);

//! Halfway between the nearest points of two point sets.
Point2 midway(const std::vector<Point2>& a, const std::vector<Point2>& b);

//! Cuts (p < q) of a loop into the run p..q and the rest such that one run
//! lies near group a and the other near group b: the few best (at most 8)
//! by the sum of the loop's distances to its run's group, no two with both
//! ends close (within a sixteenth of the loop), best first.
std::vector<std::pair<std::size_t, std::size_t>> cut_candidates(const std::vector<Point2>& loop,
                                                                const std::vector<Point2>& a,
                                                                const std::vector<Point2>& b);

//! The two vertices of a loop nearest `pinch` on opposite sides of it (a
//! peanut's waist, a horseshoe's two tips): the shortest bridge through it
//! that cuts the loop into two halves of at least two edges each.
std::pair<std::size_t, std::size_t> closest_approach(const std::vector<Point2>& uv,
                                                     const Point2& pinch);

//! Two groups of loops by their `centroids`: ordered along the axis of the
//! two farthest apart and cut at the widest gap. Bit i is set when loop i
//! is past the gap.
std::uint32_t axis_grouping(const std::vector<Point2>& centroids);

//! The two loops a bridge (running from loop[p] to loop[q]) cuts `loop`
//! into: q..p then the bridge, and p..q then the bridge backward. Both keep
//! the loop's direction.
template <class T>
std::pair<std::vector<T>, std::vector<T>> halves(const std::vector<T>& loop,
                                                 const std::vector<T>& bridge, std::size_t p,
                                                 std::size_t q) {
  const std::size_t n = loop.size();
  std::vector<T> first, second;
  for (std::size_t i = q;; i = (i + 1) % n) {
    first.push_back(loop[i]);
    if (i == p) break;
  }
  first.insert(first.end(), bridge.begin(), bridge.end());
  for (std::size_t i = p;; i = (i + 1) % n) {
    second.push_back(loop[i]);
    if (i == q) break;
  }
  second.insert(second.end(), bridge.rbegin(), bridge.rend());
  return {std::move(first), std::move(second)};
}

}  // namespace ergc::decoder
