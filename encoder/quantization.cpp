#include "encoder/quantization.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>

#include "core/plane_frame.h"
#include "encoder/contour_simplification.h"

namespace ergc::encoder {

std::size_t snap_to_grid(Sketch& sketch, int bits) {
  const BoundingBox& box = sketch.original.bounding_box;
  if (box.empty() || bits < 1 || bits > 30) return 0;
  const PlaneFrame frame = PlaneFrame::from_direction(sketch.direction);
  const double max_q = static_cast<double>((std::int64_t{1} << bits) - 1);
  const double step = box.diagonal() / max_q;
  if (!(step > 0)) return 0;
  double u_min = HUGE_VAL, v_min = HUGE_VAL;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p{(corner & 1) ? box.max.x : box.min.x, (corner & 2) ? box.max.y : box.min.y,
                 (corner & 4) ? box.max.z : box.min.z};
    u_min = std::min(u_min, frame.to_u(p));
    v_min = std::min(v_min, frame.to_v(p));
  }
  const auto snap = [&](double value, double origin) {
    const double q = std::clamp(std::nearbyint((value - origin) / step), 0.0, max_q);
    return origin + q * step;
  };
  std::size_t removed = 0;
  for (SketchContour& contour : sketch.contours) {
    std::vector<std::array<double, 2>> out;
    out.reserve(contour.points.size());
    for (const auto& p : contour.points) {
      const std::array<double, 2> q{snap(p[0], u_min), snap(p[1], v_min)};
      if (!out.empty() && out.back() == q) continue;
      out.push_back(q);
    }
    while (out.size() > 1 && out.back() == out.front()) out.pop_back();
    if (out.size() < 3) continue;  // a contour smaller than the grid: leave it, the codec snaps it
    removed += contour.points.size() - out.size();
    contour.points = std::move(out);
  }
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
  box.min = {down(box.min.x), down(box.min.y), down(box.min.z)};
  box.max = {up(box.max.x), up(box.max.y), up(box.max.z)};
  // Shorter still: floats whose low mantissa byte is zero (the container
  // stores those in three bytes), when that grows the box by at most
  // kShortBoxGrowth of its diagonal (the grid step grows by as little).
  constexpr double kShortBoxGrowth = 1e-4;
  const auto shorten = [](double v, bool outward_up) {
    const auto bits = std::bit_cast<std::uint32_t>(static_cast<float>(v));
    const std::uint32_t truncated = bits & ~0xffu;  // toward zero
    const bool away_from_zero = (bits & 0xffu) != 0 && (outward_up == (v > 0));
    return static_cast<double>(std::bit_cast<float>(truncated + (away_from_zero ? 0x100u : 0u)));
  };
  const BoundingBox short_box{
      {shorten(box.min.x, false), shorten(box.min.y, false), shorten(box.min.z, false)},
      {shorten(box.max.x, true), shorten(box.max.y, true), shorten(box.max.z, true)}};
  const double allowed = kShortBoxGrowth * box.diagonal();
  const double growth[6] = {box.min.x - short_box.min.x, box.min.y - short_box.min.y,
                            box.min.z - short_box.min.z, short_box.max.x - box.max.x,
                            short_box.max.y - box.max.y, short_box.max.z - box.max.z};
  if (std::all_of(std::begin(growth), std::end(growth),
                  [&](double g) { return g >= 0 && g <= allowed; })) {
    box = short_box;
  }
}

std::size_t snap_representatives(Sketch& sketch, int bits, int shift) {
  const BoundingBox& box = sketch.original.bounding_box;
  if (box.empty() || bits < 1 || bits > 30 || shift < 0 || shift >= bits) return 0;
  const std::int64_t max_q = (std::int64_t{1} << bits) - 1;
  const double step = box.diagonal() / static_cast<double>(max_q);
  const auto snap = [&](double value, double origin, int s) {
    const double k = std::clamp(std::nearbyint((value - origin) / (step * std::ldexp(1.0, s))), 0.0,
                                static_cast<double>(max_q >> s));
    // k * 2^s grid steps, computed as the codec dequantizes grid values.
    return origin + k * std::ldexp(1.0, s) * step;
  };
  const auto snapped = [&](const Vec3& p, int s) {
    return Vec3{snap(p.x, box.min.x, s), snap(p.y, box.min.y, s), snap(p.z, box.min.z, s)};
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
  const BoundingBox& box = sketch.original.bounding_box;
  if (box.empty() || bits < 1 || bits > 30) return 0;
  const double step = box.diagonal() / static_cast<double>((std::int64_t{1} << bits) - 1);
  if (!(step > 0) || !(max_step > 0)) return 0;
  int shift = 0;
  while (shift + 1 < bits && step * static_cast<double>(std::int64_t{1} << (shift + 1)) <= max_step)
    ++shift;
  return shift;
}

std::size_t snap_to_coarse_grid(Sketch& sketch, int bits, int shift) {
  const BoundingBox& box = sketch.original.bounding_box;
  if (shift <= 0 || box.empty() || bits < 1 || bits > 30 || shift >= bits) {
    snap_to_grid(sketch, bits);
    return 0;
  }
  const PlaneFrame frame = PlaneFrame::from_direction(sketch.direction);
  const std::int64_t max_q = (std::int64_t{1} << bits) - 1;
  const double step = box.diagonal() / static_cast<double>(max_q);
  double u_min = HUGE_VAL, v_min = HUGE_VAL;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p{(corner & 1) ? box.max.x : box.min.x, (corner & 2) ? box.max.y : box.min.y,
                 (corner & 4) ? box.max.z : box.min.z};
    u_min = std::min(u_min, frame.to_u(p));
    v_min = std::min(v_min, frame.to_v(p));
  }
  const auto snap = [&](double value, double origin, int s) {
    const double scale = static_cast<double>(std::int64_t{1} << s);
    const double k = std::clamp(std::nearbyint((value - origin) / (step * scale)), 0.0,
                                static_cast<double>(max_q >> s));
    // k * 2^s grid steps, computed as the codec dequantizes grid values.
    return origin + k * scale * step;
  };
  std::map<std::uint32_t, std::vector<std::size_t>> by_level;
  for (std::size_t i = 0; i < sketch.contours.size(); ++i) {
    by_level[sketch.contours[i].level].push_back(i);
  }
  std::size_t fine_levels = 0;
  for (const auto& [level, indices] : by_level) {
    std::vector<const SketchContour*> before;
    for (std::size_t i : indices) before.push_back(&sketch.contours[i]);
    // The coarsest sub-grid, at most `shift`, that keeps the level's topology:
    // a level with a thin gap still saves bits on a grid finer than `shift`.
    bool snapped = false;
    for (int s = shift; s >= 1 && !snapped; --s) {
      std::vector<std::vector<std::array<double, 2>>> after;
      for (std::size_t i : indices) {
        std::vector<std::array<double, 2>> out;
        for (const auto& p : sketch.contours[i].points) {
          const std::array<double, 2> q{snap(p[0], u_min, s), snap(p[1], v_min, s)};
          if (!out.empty() && out.back() == q) continue;
          out.push_back(q);
        }
        while (out.size() > 1 && out.back() == out.front()) out.pop_back();
        after.push_back(std::move(out));
      }
      if (level_stays_consistent(before, after)) {
        for (std::size_t k = 0; k < indices.size(); ++k) {
          sketch.contours[indices[k]].points = std::move(after[k]);
        }
        snapped = true;
      }
    }
    if (!snapped) {
      ++fine_levels;
      Sketch one;
      one.original = sketch.original;
      one.direction = sketch.direction;
      for (std::size_t i : indices) one.contours.push_back(sketch.contours[i]);
      snap_to_grid(one, bits);
      for (std::size_t k = 0; k < indices.size(); ++k) {
        sketch.contours[indices[k]].points = std::move(one.contours[k].points);
      }
    }
  }
  return fine_levels;
}

}  // namespace ergc::encoder
