#include "erg/containment.h"

#include <cmath>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

namespace ergc::erg {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;

Point2 project(const Vec3& p, const PlaneFrame& frame) {
  return {dot(p, frame.u), dot(p, frame.v)};
}

double signed_area(const std::vector<Vec3>& loop, const PlaneFrame& frame) {
  double area = 0;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    area += dot(loop[j], frame.u) * dot(loop[i], frame.v) -
            dot(loop[i], frame.u) * dot(loop[j], frame.v);
  }
  return 0.5 * area;
}

}  // namespace

bool loop_contains(const std::vector<Vec3>& outer, const std::vector<Vec3>& inner,
                   const PlaneFrame& frame) {
  if (outer.size() < 3 || inner.empty()) return false;
  std::vector<Point2> polygon;
  polygon.reserve(outer.size());
  for (const Vec3& p : outer) polygon.push_back(project(p, frame));
  // Disjoint simple loops: any vertex of the inner loop decides. Try a few in
  // case the projection put one exactly on the outer boundary.
  const std::size_t step = std::max<std::size_t>(1, inner.size() / 5);
  for (std::size_t i = 0; i < inner.size(); i += step) {
    const auto side =
        CGAL::bounded_side_2(polygon.begin(), polygon.end(), project(inner[i], frame), Kernel());
    if (side == CGAL::ON_BOUNDED_SIDE) return true;
    if (side == CGAL::ON_UNBOUNDED_SIDE) return false;
  }
  return false;
}

bool one_loop_contains_the_others(const std::vector<Contour>& contours,
                                  const std::vector<std::uint32_t>& loops,
                                  const PlaneFrame& frame) {
  // A loop that contains the others encloses more area than each of them, so
  // only the widest (the first of equals) can be it.
  std::uint32_t widest = loops.front();
  double widest_area = -1;
  for (std::uint32_t c : loops) {
    const double area = std::abs(signed_area(contours[c].points, frame));
    if (area > widest_area) {
      widest_area = area;
      widest = c;
    }
  }
  for (std::uint32_t c : loops) {
    if (c != widest && !loop_contains(contours[widest].points, contours[c].points, frame)) {
      return false;
    }
  }
  return true;
}

}  // namespace ergc::erg
