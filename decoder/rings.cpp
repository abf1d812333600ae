#include "decoder/rings.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "decoder/loop_cuts.h"
#include "decoder/patch_crossing.h"

namespace ergc::decoder {
namespace {

//! How far a point that touches another contour's moves, in its shorter edges.
constexpr double kTouchSeparation = 0.01;
// Ring spacing, as a share of the original's diagonal: the finest (a sketch
// that records no error target, or a tight one) and the coarsest.
constexpr double kFinestRingShare = 1.0 / 500;
constexpr double kCoarsestRingShare = 1.0 / 50;

// The points without consecutive repeats, nor the first repeated at the end.
std::vector<Point2> without_repeats(const std::vector<Point2>& points) {
  std::vector<Point2> p;
  for (const Point2& q : points) {
    if (p.empty() || q != p.back()) p.push_back(q);
  }
  while (p.size() > 1 && p.back() == p.front()) p.pop_back();
  return p;
}

// `wanted` points `length` / `wanted` apart by arc length round the closed
// polyline through `p` (of that length), from its first point.
std::vector<Point2> resampled(const std::vector<Point2>& p, double length, std::size_t wanted) {
  std::vector<Point2> out;
  const double step = length / static_cast<double>(wanted);
  double walked = 0, next = 0;
  for (std::size_t i = 0; i < p.size() && out.size() < wanted; ++i) {
    const Point2& a = p[i];
    const Point2& b = p[(i + 1) % p.size()];
    const double seg = plane_length(b[0] - a[0], b[1] - a[1]);
    while (next <= walked + seg && out.size() < wanted) {
      const double t = seg > 0 ? (next - walked) / seg : 0.0;
      out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
      next += step;
    }
    walked += seg;
  }
  return out;
}

// Every edge of the closed polyline `p` split evenly into pieces no longer
// than `longest`.
std::vector<Point2> with_long_edges_split(const std::vector<Point2>& p, double longest) {
  std::vector<Point2> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& a = p[i];
    const Point2& b = p[(i + 1) % p.size()];
    const int pieces =
        static_cast<int>(std::ceil(plane_length(b[0] - a[0], b[1] - a[1]) / longest));
    for (int k = 0; k < std::max(pieces, 1); ++k) {
      const double t = static_cast<double>(k) / std::max(pieces, 1);
      out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
    }
  }
  return out;
}

// Three points round the centroid of the fewer than three `p`, at a
// distance of `length` (their loop's) or a hair more than the coordinates
// can resolve.
std::vector<Point2> triangle_around(const std::vector<Point2>& p, double length) {
  Point2 c{0, 0};
  for (const Point2& q : p)
    c[0] += q[0] / static_cast<double>(p.size()), c[1] += q[1] / static_cast<double>(p.size());
  const double r = std::max({length, std::abs(c[0]) * 1e-9, std::abs(c[1]) * 1e-9, 1e-12});
  // The unit vectors at 0, 120 and 240 degrees, written out: std::cos and
  // std::sin round differently in different C libraries (glibc, and musl in
  // the WebAssembly build, which must decode as the native build does).
  constexpr double kSin120 = 0.8660254037844386;
  const Point2 unit[3] = {{1, 0}, {-0.5, kSin120}, {-0.5, -kSin120}};
  std::vector<Point2> triangle;
  for (const Point2& u : unit) triangle.push_back({c[0] + r * u[0], c[1] + r * u[1]});
  return triangle;
}

}  // namespace

std::vector<std::vector<NodeLoop>> node_loops_of(const Sketch& sketch) {
  std::vector<std::vector<NodeLoop>> node_loops(sketch.nodes.size());
  for (const SketchArc& arc : sketch.arcs) {
    node_loops[arc.lower_node].push_back({arc.contours.front(), false});
    node_loops[arc.upper_node].push_back({arc.contours.back(), true});
  }
  return node_loops;
}

double loop_length(const std::vector<Point2>& points) {
  double length = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point2& a = points[i];
    const Point2& b = points[(i + 1) % points.size()];
    length += plane_length(b[0] - a[0], b[1] - a[1]);
  }
  return length;
}

void remove_spikes(std::vector<Point2>& points) {
  for (bool changed = true; changed && points.size() >= 3;) {
    changed = false;
    for (std::size_t i = 0; i < points.size() && points.size() >= 3; ++i) {
      const std::size_t before = (i + points.size() - 1) % points.size(),
                        after = (i + 1) % points.size();
      if (points[before] != points[after]) continue;
      // Erase the later index first so the earlier one stays valid.
      const std::size_t first = std::min(i, after), second = std::max(i, after);
      points.erase(points.begin() + static_cast<std::ptrdiff_t>(second));
      points.erase(points.begin() + static_cast<std::ptrdiff_t>(first));
      changed = true;
    }
  }
}

std::vector<Point2> ring_points(const std::vector<Point2>& input, double spacing,
                                double split_spacing, int max_points) {
  std::vector<Point2> p = without_repeats(input);
  remove_spikes(p);
  const double length = loop_length(p);
  std::size_t wanted = static_cast<std::size_t>(std::ceil(length / std::max(spacing, 1e-300)));
  wanted = std::clamp<std::size_t>(wanted, 8, static_cast<std::size_t>(std::max(max_points, 8)));
  if (p.size() >= 3 && p.size() > wanted && length > 0)
    p = without_repeats(resampled(p, length, wanted));
  // Long edges (a coarse original) are split so the tiling can pair points
  // that face each other; a band between two long edges folds at corners.
  const double longest = std::max(4 * split_spacing, 4 * length / std::max(max_points, 8));
  if (p.size() >= 3 && length > 0) p = with_long_edges_split(p, longest);
  // A contour collapsed by quantization: a tiny triangle around it.
  if (p.size() < 3) p = triangle_around(p, length);
  return p;
}

void separate_touching_points(std::vector<Ring>& rings) {
  std::map<std::tuple<double, double, double>, std::vector<std::pair<std::size_t, std::size_t>>> at;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    for (std::size_t i = 0; i < rings[r].uv.size(); ++i)
      at[{rings[r].height, rings[r].uv[i][0], rings[r].uv[i][1]}].push_back({r, i});
  }
  const auto neighbour_middle = [&](std::size_t r, std::size_t i) {
    const std::vector<Point2>& uv = rings[r].uv;
    const Point2& a = uv[(i + uv.size() - 1) % uv.size()];
    const Point2& b = uv[(i + 1) % uv.size()];
    return Point2{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
  };
  for (const auto& [key, points] : at) {
    if (points.size() < 2) continue;
    std::vector<Point2> middles;
    for (const auto& [r, i] : points) middles.push_back(neighbour_middle(r, i));
    for (std::size_t k = 0; k < points.size(); ++k) {
      const auto [r, i] = points[k];
      Point2 others{0, 0};
      for (std::size_t o = 0; o < points.size(); ++o) {
        if (o == k) continue;
        others[0] += middles[o][0] / static_cast<double>(points.size() - 1);
        others[1] += middles[o][1] / static_cast<double>(points.size() - 1);
      }
      const double dx = middles[k][0] - others[0], dy = middles[k][1] - others[1];
      const double length = plane_length(dx, dy);
      std::vector<Point2>& uv = rings[r].uv;
      const Point2 p = uv[i];
      const double shorter =
          std::sqrt(std::min(squared_distance(p, uv[(i + 1) % uv.size()]),
                             squared_distance(p, uv[(i + uv.size() - 1) % uv.size()])));
      if (!(length > 0) || !(shorter > 0)) continue;
      const double step = kTouchSeparation * shorter / length;
      uv[i] = {p[0] + dx * step, p[1] + dy * step};
    }
  }
}

double ring_spacing(const Sketch& sketch, const DecodeSettings& options) {
  double spacing = options.ring_spacing;
  if (spacing <= 0) spacing = sketch.original.bounding_box.diagonal() * kFinestRingShare;
  if (!(spacing > 0)) spacing = 1e-3;
  return spacing;
}

double split_spacing(const Sketch& sketch, const DecodeSettings& options) {
  const double spacing = ring_spacing(sketch, options);
  if (options.ring_spacing > 0 || !sketch.split_rings_at_target || !(sketch.error.max_error > 0))
    return spacing;
  // Edges are split where longer than the error the sketch was made for:
  // more points add triangles, not shape (the encoder measured its error
  // on this decode). A quarter of it halved the default decode's triangles
  // for sketches a median 4 % larger on the corpus (docs/FORMAT.md, v5).
  const double share = std::min(sketch.error.max_error / 4, kCoarsestRingShare);
  return std::max(spacing, sketch.original.bounding_box.diagonal() * share);
}

std::vector<Ring> build_rings(const Sketch& sketch, const DecodeSettings& options) {
  const double spacing = ring_spacing(sketch, options);
  const double split = split_spacing(sketch, options);
  std::vector<Ring> rings;
  for (const SketchContour& c : sketch.contours) {
    Ring ring;
    ring.height = sketch.levels[c.level];
    ring.uv = ring_points(c.points, spacing, split, options.max_ring_points);
    rings.push_back(std::move(ring));
  }
  separate_touching_points(rings);
  return rings;
}

std::vector<Vec3> contour_crossings(const Sketch& sketch, const std::vector<Ring>& rings,
                                    const PlaneFrame& frame, std::size_t& crossing_levels) {
  std::map<std::uint32_t, std::vector<std::vector<Point2>>> by_level;
  for (std::size_t c = 0; c < rings.size(); ++c)
    by_level[sketch.contours[c].level].push_back(rings[c].uv);
  std::vector<Vec3> crossings;
  for (const auto& [level, loops] : by_level) {
    const std::vector<Point2> at = loop_crossings(loops);
    for (const Point2& p : at) crossings.push_back(frame.lift(p[0], p[1], sketch.levels[level]));
    crossing_levels += at.empty() ? 0 : 1;
  }
  return crossings;
}

std::vector<VertexIndex> patch_boundary(const std::vector<Ring>& rings, const NodeLoop& loop) {
  std::vector<VertexIndex> v = rings[loop.contour].vertices;
  if (!loop.node_above) std::reverse(v.begin(), v.end());
  return v;
}

}  // namespace ergc::decoder
