#include "erg/containment.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

namespace ergc::erg {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;

Point2 project(const Vec3& p, const PlaneFrame& frame) {
  return {dot(p, frame.u), dot(p, frame.v)};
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

}  // namespace ergc::erg
