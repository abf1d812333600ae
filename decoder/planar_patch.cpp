#include "decoder/planar_patch.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <list>

namespace ergc::decoder {
namespace {

constexpr std::uint32_t kUnset = std::numeric_limits<std::uint32_t>::max();

struct VertexInfo {
  std::uint32_t index = kUnset;
};
struct FaceInfo {
  int nesting = -1;
};

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Two loops that cross make the region fail (triangulate's intact check), so
// a crossing needing a new point throws at once rather than being computed:
// crossings of nearly overlapping loops otherwise cascade through hundreds of
// exact intersection tests (most of fertility's decode in the web build, where
// CGAL's exact fallback has no GMP). A loop passing through a point of another
// is still split as before, and the intact check still refuses it.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<
    K, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;

// Nesting depth of every face: flood fill from the infinite face, one more
// each time a constrained edge is crossed (CGAL's polygon_triangulation example).
void mark_nesting(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
  std::list<Cdt::Edge> border;
  const auto flood = [&](Cdt::Face_handle start, int level) {
    if (start->info().nesting != -1) return;
    std::list<Cdt::Face_handle> queue{start};
    while (!queue.empty()) {
      Cdt::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info().nesting != -1) continue;
      f->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          border.push_back(Cdt::Edge(f, i));
        } else {
          queue.push_back(n);
        }
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const Cdt::Edge e = border.front();
    border.pop_front();
    Cdt::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting == -1) flood(n, e.first->info().nesting + 1);
  }
}

double segment_distance(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a[0] + t * dx - p[0], ey = a[1] + t * dy - p[1];
  return std::sqrt(ex * ex + ey * ey);
}

// The loops' segments in runs of consecutive ones, each run with its box,
// so that a distance query skips the runs whose box is farther than the
// nearest segment found.
class LoopSegments {
 public:
  explicit LoopSegments(const std::vector<std::vector<Point2>>& loops) : loops_(loops) {
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const auto& ring = loops[l];
      for (std::size_t first = 0; first < ring.size(); first += kRun) {
        Run run{l,
                first,
                std::min(first + kRun, ring.size()),
                {HUGE_VAL, HUGE_VAL},
                {-HUGE_VAL, -HUGE_VAL}};
        for (std::size_t i = run.first; i <= run.last && i <= ring.size(); ++i) {
          const Point2& q = ring[i % ring.size()];
          for (int c = 0; c < 2; ++c) {
            run.lo[c] = std::min(run.lo[c], q[c]);
            run.hi[c] = std::max(run.hi[c], q[c]);
            scale_ = std::max(scale_, std::abs(q[c]));
          }
        }
        runs_.push_back(run);
      }
    }
    box_.resize(runs_.size());
  }

  // The distance from p to each of the loops: the least segment_distance
  // over its segments, as a scan of every segment finds it. A run is
  // skipped only when its box is farther than the nearest segment so far by
  // far more than rounding can move a computed distance.
  std::vector<double> distances(const Point2& p) const {
    std::vector<double> distance(loops_.size(), HUGE_VAL);
    const double scale = std::max({scale_, std::abs(p[0]), std::abs(p[1])});
    std::vector<double>& box = box_;  // squared distances to the runs' boxes
    for (std::size_t r = 0; r < runs_.size(); ++r) {
      const Run& run = runs_[r];
      const double dx = std::max({run.lo[0] - p[0], 0.0, p[0] - run.hi[0]});
      const double dy = std::max({run.lo[1] - p[1], 0.0, p[1] - run.hi[1]});
      box[r] = dx * dx + dy * dy;
    }
    const auto scan = [&](const Run& run) {
      const auto& ring = loops_[run.loop];
      double& d = distance[run.loop];
      for (std::size_t i = run.first; i < run.last; ++i)
        d = std::min(d, segment_distance(p, ring[i], ring[(i + 1) % ring.size()]));
    };
    std::size_t r = 0;
    while (r < runs_.size()) {
      // The nearest run of this loop first, so the others are judged by it.
      const std::size_t loop = runs_[r].loop;
      std::size_t end = r, nearest = r;
      for (; end < runs_.size() && runs_[end].loop == loop; ++end)
        if (box[end] < box[nearest]) nearest = end;
      scan(runs_[nearest]);
      for (std::size_t k = r; k < end; ++k) {
        const double bound = distance[loop] + 1e-9 * (scale + distance[loop]);
        if (k != nearest && !(box[k] > bound * bound)) scan(runs_[k]);
      }
      r = end;
    }
    return distance;
  }

 private:
  static constexpr std::size_t kRun = 8;
  struct Run {
    std::size_t loop, first, last;  // segments first..last-1 of the loop
    Point2 lo, hi;
  };
  const std::vector<std::vector<Point2>>& loops_;
  std::vector<Run> runs_;
  double scale_ = 0;
  mutable std::vector<double> box_;  // distances' scratch, one per run
};

// Splits at its middle every edge of the region between two loop points that
// `taken` names, until none is left (each split can make the Delaunay
// flips join two other loop points). False when a middle falls on a point.
bool split_taken_chords(Cdt& cdt, std::uint32_t total, const LoopSegments& loops,
                        const ChordTaken& taken, PlanarDomain& domain) {
  constexpr int kRounds = 8;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<Point2> middles;
    for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
      const Cdt::Face_handle f = e->first;
      if (cdt.is_constrained(*e) || f->info().nesting % 2 != 1) continue;
      const std::uint32_t a = f->vertex(Cdt::cw(e->second))->info().index;
      const std::uint32_t b = f->vertex(Cdt::ccw(e->second))->info().index;
      if (a >= total || b >= total || !taken(a, b)) continue;
      const K::Point_2 m = CGAL::midpoint(f->vertex(Cdt::cw(e->second))->point(),
                                          f->vertex(Cdt::ccw(e->second))->point());
      middles.push_back({m.x(), m.y()});
    }
    if (middles.empty()) return true;
    // CGAL lists an edge with whichever of its two faces sits first in
    // memory, so its order changes from run to run: the points are numbered
    // in an order of their own, and the domain is the same every run.
    std::sort(middles.begin(), middles.end());
    for (const Point2& p : middles) {
      Cdt::Vertex_handle v = cdt.insert(K::Point_2(p[0], p[1]));
      if (v->info().index != kUnset) return false;
      v->info().index = total + static_cast<std::uint32_t>(domain.steiner.size());
      domain.steiner.push_back(p);
      const std::vector<double> distance = loops.distances(p);
      domain.loop_distance.insert(domain.loop_distance.end(), distance.begin(), distance.end());
    }
    mark_nesting(cdt);
  }
  return false;
}

std::optional<PlanarDomain> triangulate(const std::vector<std::vector<Point2>>& loops,
                                        double spacing, std::size_t max_steiner,
                                        const ChordTaken& taken) {
  Cdt cdt;
  std::uint32_t total = 0;
  std::vector<std::vector<Cdt::Vertex_handle>> handles(loops.size());
  double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
  for (std::size_t l = 0; l < loops.size(); ++l) {
    if (loops[l].size() < 3) return std::nullopt;
    for (const Point2& p : loops[l]) {
      Cdt::Vertex_handle v = cdt.insert(K::Point_2(p[0], p[1]));
      if (v->info().index != kUnset) return std::nullopt;  // two loop points coincide
      v->info().index = total++;
      handles[l].push_back(v);
      for (int c = 0; c < 2; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
    }
  }
  for (const auto& ring : handles) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      cdt.insert_constraint(ring[i], ring[(i + 1) % ring.size()]);
    }
  }
  const auto intact = [&] {
    if (cdt.number_of_vertices() != total) return false;  // crossings added vertices
    for (const auto& ring : handles) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        if (!cdt.is_edge(ring[i], ring[(i + 1) % ring.size()])) return false;  // split
      }
    }
    return true;
  };
  if (!intact()) return std::nullopt;
  mark_nesting(cdt);

  PlanarDomain domain;
  const LoopSegments segments(loops);
  const double area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
  if (spacing > 0 && max_steiner > 0) {
    spacing = std::max(spacing, std::sqrt(area / static_cast<double>(max_steiner)));
    std::vector<Point2> candidates;
    for (double x = lo[0] + 0.5 * spacing; x < hi[0]; x += spacing) {
      for (double y = lo[1] + 0.5 * spacing; y < hi[1]; y += spacing) {
        Cdt::Face_handle f = cdt.locate(K::Point_2(x, y));
        if (cdt.is_infinite(f) || f->info().nesting % 2 != 1) continue;
        candidates.push_back({x, y});
      }
    }
    for (const Point2& p : candidates) {
      const std::vector<double> distance = segments.distances(p);
      if (*std::min_element(distance.begin(), distance.end()) < 0.5 * spacing) continue;
      domain.steiner.push_back(p);
      domain.loop_distance.insert(domain.loop_distance.end(), distance.begin(), distance.end());
    }
    for (std::size_t k = 0; k < domain.steiner.size(); ++k) {
      Cdt::Vertex_handle v = cdt.insert(K::Point_2(domain.steiner[k][0], domain.steiner[k][1]));
      if (v->info().index != kUnset) return std::nullopt;
      v->info().index = total + static_cast<std::uint32_t>(k);
    }
    if (cdt.number_of_vertices() != total + domain.steiner.size()) return std::nullopt;
    mark_nesting(cdt);
  }
  if (taken && !split_taken_chords(cdt, total, segments, taken, domain)) return std::nullopt;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    std::array<std::uint32_t, 3> t{};
    for (int i = 0; i < 3; ++i) {
      t[i] = f->vertex(i)->info().index;
      if (t[i] == kUnset) return std::nullopt;
    }
    domain.triangles.push_back(t);  // CGAL's faces are counter-clockwise
  }
  return domain;
}

}  // namespace

std::optional<PlanarDomain> triangulate_domain(const std::vector<std::vector<Point2>>& loops,
                                               double spacing, std::size_t max_steiner,
                                               const ChordTaken& taken) {
  try {
    return triangulate(loops, spacing, max_steiner, taken);
  } catch (const std::exception&) {
    return std::nullopt;  // CGAL precondition or intersection failures
  }
}

}  // namespace ergc::decoder
