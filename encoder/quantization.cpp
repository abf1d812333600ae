#include "encoder/quantization.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "core/quantization_grid.h"
#include "encoder/contour_simplification.h"

namespace ergc::encoder {
namespace {

using Grid = QuantizationGrid;
using Loop = std::vector<std::array<double, 2>>;

//! A contour's points on the codec's sub-grid of 2^s steps, repeats dropped
//! (cyclically).
Loop snap_loop(const Grid& grid, const Loop& points, int s) {
  Loop out;
  out.reserve(points.size());
  for (const auto& p : points) {
    const std::array<double, 2> q{grid.snap(p[0], grid.u_min, s), grid.snap(p[1], grid.v_min, s)};
    if (!out.empty() && out.back() == q) continue;
    out.push_back(q);
  }
  while (out.size() > 1 && out.back() == out.front()) out.pop_back();
  return out;
}

//! The codec's grid for `sketch`, or none for an empty box, a degenerate
//! step or bits outside 1..30.
std::optional<Grid> grid_of(const Sketch& sketch, int bits) {
  const BoundingBox& box = sketch.original.bounding_box;
  if (box.empty() || bits < 1 || bits > 30) return std::nullopt;
  const Grid grid(box, sketch.direction, bits);
  if (!(grid.step > 0)) return std::nullopt;
  return grid;
}

//! `points` on the fine grid, or as they are where that would keep fewer
//! than 3 (a contour smaller than the grid: left for the codec to snap).
Loop on_fine_grid(const Grid& grid, const Loop& points) {
  Loop out = snap_loop(grid, points, 0);
  return out.size() < 3 ? points : out;
}

//! Moves `contour` onto the fine grid (on_fine_grid). Returns the number of
//! points removed.
std::size_t snap_contour(SketchContour& contour, const Grid& grid) {
  Loop out = on_fine_grid(grid, contour.points);
  const std::size_t removed = contour.points.size() - out.size();
  contour.points = std::move(out);
  return removed;
}

//! A loop's bounding box: min x, min y, max x, max y.
using Box2 = std::array<double, 4>;

Box2 box_of(const Loop& loop) {
  Box2 out{HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const auto& q : loop) {
    out[0] = std::min(out[0], q[0]), out[1] = std::min(out[1], q[1]);
    out[2] = std::max(out[2], q[0]), out[3] = std::max(out[3], q[1]);
  }
  return out;
}

//! Whether two boxes overlap or touch.
bool boxes_meet(const Box2& x, const Box2& y) {
  return x[0] <= y[2] && y[0] <= x[2] && x[1] <= y[3] && y[1] <= x[3];
}

}  // namespace

std::size_t snap_to_grid(Sketch& sketch, int bits) {
  sketch.bits = bits;
  const std::optional<Grid> grid = grid_of(sketch, bits);
  if (!grid) return 0;
  std::size_t removed = 0;
  for (SketchContour& contour : sketch.contours) removed += snap_contour(contour, *grid);
  return removed;
}

void round_box_to_float(Sketch& sketch) {
  BoundingBox& box = sketch.original.bounding_box;
  if (box.empty()) return;
  const auto down = [](double v) {
    float f = static_cast<float>(v);
    if (static_cast<double>(f) > v) f = std::nextafter(f, -HUGE_VALF);
    return static_cast<double>(f);
  };
  const auto up = [](double v) {
    float f = static_cast<float>(v);
    if (static_cast<double>(f) < v) f = std::nextafter(f, HUGE_VALF);
    return static_cast<double>(f);
  };
  // Each rounding may grow the box by at most kBoxGrowth of its diagonal (the
  // grid step grows by as little).
  constexpr double kBoxGrowth = 1e-4;
  const auto grows_little = [](const BoundingBox& from, const BoundingBox& to) {
    const double allowed = kBoxGrowth * from.diagonal();
    const double growth[6] = {from.min.x - to.min.x, from.min.y - to.min.y, from.min.z - to.min.z,
                              to.max.x - from.max.x, to.max.y - from.max.y, to.max.z - from.max.z};
    return std::all_of(std::begin(growth), std::end(growth),
                       [&](double g) { return g >= 0 && g <= allowed; });
  };
  const BoundingBox float_box{{down(box.min.x), down(box.min.y), down(box.min.z)},
                              {up(box.max.x), up(box.max.y), up(box.max.z)}};
  if (!grows_little(box, float_box)) return;  // kept exact, stored as f64
  box = float_box;
  // Shorter still: floats whose low mantissa byte is zero (the container
  // stores those in three bytes).
  const auto shorten = [](double v, bool outward_up) {
    const auto bits = std::bit_cast<std::uint32_t>(static_cast<float>(v));
    const std::uint32_t truncated = bits & ~0xffu;  // toward zero
    const bool away_from_zero = (bits & 0xffu) != 0 && (outward_up == (v > 0));
    return static_cast<double>(std::bit_cast<float>(truncated + (away_from_zero ? 0x100u : 0u)));
  };
  const BoundingBox short_box{
      {shorten(box.min.x, false), shorten(box.min.y, false), shorten(box.min.z, false)},
      {shorten(box.max.x, true), shorten(box.max.y, true), shorten(box.max.z, true)}};
  if (grows_little(box, short_box)) box = short_box;
}

std::size_t snap_representatives(Sketch& sketch, int bits, int shift) {
  const std::optional<Grid> grid = grid_of(sketch, bits);
  if (!grid || shift < 0 || shift >= bits) return 0;
  const Vec3& origin = sketch.original.bounding_box.min;
  const auto snapped = [&](const Vec3& p, int s) {
    return Vec3{grid->snap(p.x, origin.x, s), grid->snap(p.y, origin.y, s),
                grid->snap(p.z, origin.z, s)};
  };
  std::size_t fine = 0;
  for (SketchNode& node : sketch.nodes) {
    const Vec3 coarse = snapped(node.representative, shift);
    bool keeps_sides = true;
    for (std::uint32_t c : node.contours) {
      const double level = sketch.levels[sketch.contours[c].level];
      const double before = dot(node.representative, sketch.direction) - level;
      const double after = dot(coarse, sketch.direction) - level;
      if (after == 0 || (before < 0) != (after < 0)) keeps_sides = false;
    }
    if (!keeps_sides) ++fine;
    node.representative = keeps_sides ? coarse : snapped(node.representative, 0);
  }
  return fine;
}

int coarse_shift_for(const Sketch& sketch, int bits, double max_step) {
  const std::optional<Grid> grid = grid_of(sketch, bits);
  if (!grid || !(max_step > 0)) return 0;
  const double step = grid->step;
  int shift = 0;
  while (shift + 1 < bits && step * static_cast<double>(std::int64_t{1} << (shift + 1)) <= max_step)
    ++shift;
  return shift;
}

std::size_t snap_to_coarse_grid(Sketch& sketch, int bits, int shift) {
  const std::optional<Grid> grid = grid_of(sketch, bits);
  if (!grid || shift <= 0 || shift >= bits) {
    snap_to_grid(sketch, bits);
    return 0;
  }
  std::map<std::uint32_t, std::vector<std::size_t>> by_level;
  for (std::size_t i = 0; i < sketch.contours.size(); ++i) {
    by_level[sketch.contours[i].level].push_back(i);
  }
  std::size_t fine_levels = 0;
  for (const auto& [level, indices] : by_level) {
    const std::size_t n = indices.size();
    std::vector<const SketchContour*> before;
    std::vector<Box2> before_box;
    for (std::size_t i : indices) {
      before.push_back(&sketch.contours[i]);
      before_box.push_back(box_of(sketch.contours[i].points));
    }
    // Each contour's points on sub-grid s (0: the fine grid) with their box,
    // and whether the contour alone stays a simple loop of its orientation
    // there, found when first asked for.
    std::vector<std::vector<std::optional<Loop>>> on(n,
                                                     std::vector<std::optional<Loop>>(shift + 1));
    std::vector<std::vector<Box2>> on_box(n, std::vector<Box2>(shift + 1));
    std::vector<std::vector<signed char>> valid(n, std::vector<signed char>(shift + 1, -1));
    const auto points_at = [&](std::size_t k, int s) -> const Loop& {
      std::optional<Loop>& points = on[k][s];
      if (!points) {
        points = s == 0 ? on_fine_grid(*grid, before[k]->points)
                        : snap_loop(*grid, before[k]->points, s);
        on_box[k][s] = box_of(*points);
      }
      return *points;
    };
    const auto valid_at = [&](std::size_t k, int s) {
      if (valid[k][s] < 0) {
        valid[k][s] = s == 0 || level_stays_consistent({before[k]}, {points_at(k, s)});
      }
      return valid[k][s] == 1;
    };
    const auto level_at = [&](const std::vector<int>& at) {
      std::vector<Loop> after;
      for (std::size_t k = 0; k < n; ++k) after.push_back(points_at(k, at[k]));
      return after;
    };
    // The coarsest sub-grids, at most t, that keep the level's topology, for
    // t from `shift` down. When the whole level cannot go onto t, each
    // contour goes onto the coarsest one at most t it stays a loop on, and
    // two contours that cross, touch or swap containment there go one
    // sub-grid finer each until no pair does: one contour too small for a
    // sub-grid, or two a thin gap apart, no longer keep every other contour
    // of their level on a finer grid (bones.off at 2 %: 2,511 -> 2,169 B).
    bool snapped = false;
    for (int t = shift; t >= 1 && !snapped; --t) {
      std::vector<int> at(n, t);
      std::vector<Loop> after = level_at(at);
      if (!level_stays_consistent(before, after)) {
        const auto lower = [&](std::size_t k) {
          if (at[k] == 0) return false;
          --at[k];
          while (at[k] > 0 && !valid_at(k, at[k])) --at[k];
          return true;
        };
        for (std::size_t k = 0; k < n; ++k) {
          if (!valid_at(k, at[k])) lower(k);
        }
        // Contours whose boxes are apart before and after snapping cannot
        // meet.
        for (bool changed = true; changed;) {
          changed = false;
          for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = i + 1; j < n; ++j) {
              if (at[i] == 0 && at[j] == 0) continue;
              const Loop &a = points_at(i, at[i]), &b = points_at(j, at[j]);
              if (!boxes_meet(before_box[i], before_box[j]) &&
                  !boxes_meet(on_box[i][at[i]], on_box[j][at[j]])) {
                continue;
              }
              if (pair_stays_apart(*before[i], *before[j], a, b)) continue;
              changed = lower(i) | lower(j) | changed;
            }
          }
        }
        if (std::all_of(at.begin(), at.end(), [](int s) { return s == 0; })) break;
        after = level_at(at);
        if (!level_stays_consistent(before, after)) continue;
      }
      for (std::size_t k = 0; k < n; ++k) sketch.contours[indices[k]].points = std::move(after[k]);
      snapped = true;
    }
    if (!snapped) {
      ++fine_levels;
      for (std::size_t i : indices) snap_contour(sketch.contours[i], *grid);
    }
  }
  return fine_levels;
}

}  // namespace ergc::encoder
