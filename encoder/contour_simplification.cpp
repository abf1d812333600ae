#include "encoder/contour_simplification.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polyline_simplification_2/simplify.h>
#include <CGAL/box_intersection_d.h>

#include <exception>
#include <map>
#include <set>
#include <vector>

#include "encoder/reach_simplification.h"

namespace ergc::encoder {
namespace {

namespace PS = CGAL::Polyline_simplification_2;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Vb = PS::Vertex_base_2<Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Contours of one level never meet, so any intersection between constraints
// is an error (an exception) rather than a constructed point.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<
    Kernel, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;
using Ct = CGAL::Constrained_triangulation_plus_2<Cdt>;

double signed_area(const std::vector<Point>& polygon) {
  double a = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point& p = polygon[i];
    const Point& q = polygon[(i + 1) % polygon.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a / 2;
}

std::vector<Point> to_points(const SketchContour& contour) {
  std::vector<Point> out;
  out.reserve(contour.points.size());
  for (const auto& p : contour.points) out.emplace_back(p[0], p[1]);
  return out;
}

//! A simplified copy of one contour, or the contour itself when CGAL refuses
//! it or the result is too small, flipped or not simple.
std::vector<Point> simplify_contour(const SketchContour& contour, double tolerance) {
  std::vector<Point> original = to_points(contour);
  try {
    if (!CGAL::is_simple_2(original.begin(), original.end(), Kernel())) return original;
    Ct ct;
    const Ct::Constraint_id id = ct.insert_constraint(original.begin(), original.end(), true);
    PS::simplify(ct, PS::Squared_distance_cost(),
                 PS::Stop_above_cost_threshold(tolerance * tolerance));
    std::vector<Point> polygon;
    for (auto it = ct.vertices_in_constraint_begin(id); it != ct.vertices_in_constraint_end(id);
         ++it) {
      polygon.push_back((*it)->point());
    }
    if (polygon.size() > 1 && polygon.front() == polygon.back()) polygon.pop_back();
    const double before = signed_area(original), after = signed_area(polygon);
    if (polygon.size() < 3 || (before > 0) != (after > 0) ||
        !CGAL::is_simple_2(polygon.begin(), polygon.end(), Kernel())) {
      return original;
    }
    return polygon;
  } catch (const std::exception&) {
    return original;
  }
}

using StrictCdt =
    CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;

std::vector<Point> to_points(const std::vector<std::array<double, 2>>& points) {
  std::vector<Point> out;
  out.reserve(points.size());
  for (const auto& p : points) out.emplace_back(p[0], p[1]);
  return out;
}

}  // namespace

bool level_stays_consistent(const std::vector<const SketchContour*>& before,
                            const std::vector<std::vector<std::array<double, 2>>>& after) {
  if (before.size() != after.size()) return false;
  std::vector<std::vector<Point>> old_polygons, new_polygons;
  for (std::size_t k = 0; k < before.size(); ++k) {
    old_polygons.push_back(to_points(*before[k]));
    new_polygons.push_back(to_points(after[k]));
    const auto& p = new_polygons.back();
    if (p.size() < 3 || !CGAL::is_simple_2(p.begin(), p.end(), Kernel())) return false;
    if ((signed_area(old_polygons.back()) > 0) != (signed_area(p) > 0)) return false;
  }
  std::set<std::pair<double, double>> seen;
  std::size_t total = 0;
  for (const auto& p : after) {
    total += p.size();
    for (const auto& q : p) seen.insert({q[0], q[1]});
  }
  if (seen.size() != total) return false;  // a vertex shared by two polygons (or repeated)
  const std::size_t n = before.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const auto side = [&](const std::vector<std::vector<Point>>& polygons) {
        return CGAL::bounded_side_2(polygons[j].begin(), polygons[j].end(), polygons[i].front(),
                                    Kernel());
      };
      const auto was = side(old_polygons), is = side(new_polygons);
      if (is == CGAL::ON_BOUNDARY || was != is) return false;
    }
  }
  if (n < 2) return true;
  try {
    StrictCdt cdt;
    for (const auto& p : new_polygons) cdt.insert_constraint(p.begin(), p.end(), true);
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

bool pair_stays_apart(const SketchContour& a_before, const SketchContour& b_before,
                      const std::vector<std::array<double, 2>>& a,
                      const std::vector<std::array<double, 2>>& b) {
  const std::vector<Point> pa = to_points(a), pb = to_points(b);
  std::set<std::pair<double, double>> points_a;
  for (const auto& q : a) points_a.insert({q[0], q[1]});
  for (const auto& q : b) {
    if (points_a.count({q[0], q[1]}) > 0) return false;
  }
  const auto side = [](const std::vector<Point>& polygon, const Point& p) {
    return CGAL::bounded_side_2(polygon.begin(), polygon.end(), p, Kernel());
  };
  const std::vector<Point> was_a = to_points(a_before), was_b = to_points(b_before);
  const auto a_in_b = side(pb, pa.front()), b_in_a = side(pa, pb.front());
  if (a_in_b == CGAL::ON_BOUNDARY || a_in_b != side(was_b, was_a.front())) return false;
  if (b_in_a == CGAL::ON_BOUNDARY || b_in_a != side(was_a, was_b.front())) return false;
  // Every side of `a` against every side of `b` whose box meets its own.
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  const auto sides = [](const std::vector<Point>& polygon) {
    std::vector<Box> out;
    out.reserve(polygon.size());
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const CGAL::Bbox_2 box = polygon[i].bbox() + polygon[(i + 1) % polygon.size()].bbox();
      out.emplace_back(box, i);
    }
    return out;
  };
  std::vector<Box> sides_a = sides(pa), sides_b = sides(pb);
  bool meet = false;
  CGAL::box_intersection_d(sides_a.begin(), sides_a.end(), sides_b.begin(), sides_b.end(),
                           [&](const Box& x, const Box& y) {
                             if (meet) return;
                             const std::size_t i = x.info(), j = y.info();
                             meet = CGAL::do_intersect(
                                 Kernel::Segment_2(pa[i], pa[(i + 1) % pa.size()]),
                                 Kernel::Segment_2(pb[j], pb[(j + 1) % pb.size()]));
                           });
  return !meet;
}

SimplificationReport simplify_contours(Sketch& sketch, double tolerance) {
  SimplificationReport report;
  for (const SketchContour& c : sketch.contours) report.points_before += c.points.size();
  if (tolerance > 0) {
    std::map<std::uint32_t, std::vector<std::size_t>> by_level;
    for (std::size_t i = 0; i < sketch.contours.size(); ++i) {
      by_level[sketch.contours[i].level].push_back(i);
    }
    for (const auto& [level, indices] : by_level) {
      std::vector<const SketchContour*> contours;
      for (std::size_t i : indices) contours.push_back(&sketch.contours[i]);
      // One contour per triangulation: CGAL orders the constraints of a
      // shared one by handle address, so a joint simplification differs from
      // run to run. The level is then checked as a whole (simple, oriented,
      // disjoint, same nesting) and kept as it was if the contours met.
      std::vector<std::vector<std::array<double, 2>>> simplified, reached;
      std::size_t simplified_points = 0, reached_points = 0;
      for (const SketchContour* c : contours) {
        auto& out = simplified.emplace_back();
        for (const Point& p : simplify_contour(*c, tolerance)) out.push_back({p.x(), p.y()});
        simplified_points += out.size();
        reached_points += reached.emplace_back(reach_simplify(c->points, tolerance)).size();
      }
      // The greedy reach keeps fewer, more even vertices on smooth contours;
      // the least-cost removal is the fallback when the reach's shortcuts
      // would make the level's contours meet.
      if (reached_points < simplified_points && level_stays_consistent(contours, reached)) {
        simplified = std::move(reached);
      } else if (!level_stays_consistent(contours, simplified)) {
        ++report.levels_left_as_is;
        continue;
      }
      for (std::size_t k = 0; k < indices.size(); ++k) {
        sketch.contours[indices[k]].points = std::move(simplified[k]);
      }
    }
  }
  for (const SketchContour& c : sketch.contours) report.points_after += c.points.size();
  return report;
}

}  // namespace ergc::encoder
