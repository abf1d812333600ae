#include "encoder/reach_simplification.h"

#include <algorithm>
#include <cmath>

namespace ergc::encoder {
namespace {

using Point2 = std::array<double, 2>;

//! Whether `p` lies within `tolerance` of the segment a-b: whether
//! std::hypot of its offset is at most `tolerance`. The squared offset
//! decides unless it is within a relative 1e-12 of the squared tolerance,
//! far beyond either's rounding, or the squares are too small to be normal
//! numbers; only then is hypot called (5 % of an encode's time otherwise).
bool within_segment(const Point2& p, const Point2& a, const Point2& b, double tolerance) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double ox = p[0] - a[0] - t * dx, oy = p[1] - a[1] - t * dy;
  const double squared = ox * ox + oy * oy, limit = tolerance * tolerance;
  if (limit < 1e-290) return std::hypot(ox, oy) <= tolerance;
  if (squared < limit * (1 - 1e-12)) return true;
  if (squared > limit * (1 + 1e-12)) return false;
  return std::hypot(ox, oy) <= tolerance;
}

//! The kept vertex indices walking once around from `start`.
std::vector<std::size_t> walk_from(const std::vector<Point2>& polygon, std::size_t start,
                                   double tolerance) {
  const std::size_t n = polygon.size();
  const auto at = [&](std::size_t i) -> const Point2& { return polygon[(start + i) % n]; };
  std::vector<std::size_t> kept;
  std::size_t i = 0;
  while (i < n) {
    kept.push_back((start + i) % n);
    // Extend the shortcut i -> j (at most to n: back at the start) while it
    // stays within the tolerance of every vertex between.
    std::size_t reach = i + 1;
    for (std::size_t j = i + 2; j <= std::min(n, i + kMaxReach); ++j) {
      bool fits = true;
      for (std::size_t k = i + 1; k < j && fits; ++k) {
        fits = within_segment(at(k), at(i), at(j), tolerance);
      }
      if (!fits) break;
      reach = j;
    }
    i = reach;
  }
  return kept;
}

}  // namespace

std::vector<Point2> reach_simplify(const std::vector<Point2>& polygon, double tolerance) {
  const std::size_t n = polygon.size();
  if (n < 4 || !(tolerance > 0)) return polygon;
  constexpr std::size_t kStarts = 8;
  std::vector<std::size_t> best;
  for (std::size_t s = 0; s < std::min(n, kStarts); ++s) {
    std::vector<std::size_t> kept = walk_from(polygon, s * n / std::min(n, kStarts), tolerance);
    if (best.empty() || kept.size() < best.size()) best = std::move(kept);
  }
  if (best.size() < 3) return polygon;
  // Keep the input's cyclic order starting from its earliest kept vertex.
  std::rotate(best.begin(), std::min_element(best.begin(), best.end()), best.end());
  std::vector<Point2> out;
  out.reserve(best.size());
  for (std::size_t i : best) out.push_back(polygon[i]);
  return out;
}

}  // namespace ergc::encoder
