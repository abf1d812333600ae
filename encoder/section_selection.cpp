#include "encoder/section_selection.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/plane_frame.h"

namespace ergc::encoder {
namespace {

struct Shape {
  double height = 0;
  double cx = 0, cy = 0;  // centroid in the level plane
  double radius = 0;      // sqrt(|area| / pi)
};

Shape shape_of(const Contour& contour, const PlaneFrame& frame) {
  Shape s;
  s.height = contour.height;
  double area2 = 0, sx = 0, sy = 0, mx = 0, my = 0;
  const std::size_t n = contour.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = contour.points[i];
    const Vec3& b = contour.points[(i + 1) % n];
    const double ax = frame.to_u(a), ay = frame.to_v(a), bx = frame.to_u(b), by = frame.to_v(b);
    const double w = ax * by - bx * ay;
    area2 += w;
    sx += (ax + bx) * w;
    sy += (ay + by) * w;
    mx += ax;
    my += ay;
  }
  if (std::abs(area2) > 1e-300) {
    s.cx = sx / (3 * area2);
    s.cy = sy / (3 * area2);
  } else if (n > 0) {
    s.cx = mx / static_cast<double>(n);
    s.cy = my / static_cast<double>(n);
  }
  s.radius = std::sqrt(std::abs(area2) / 2 / std::numbers::pi);
  return s;
}

double deviation(const Shape& s, const Shape& a, const Shape& b) {
  const double span = b.height - a.height;
  const double t = span != 0 ? (s.height - a.height) / span : 0.5;
  const double cx = a.cx + t * (b.cx - a.cx), cy = a.cy + t * (b.cy - a.cy);
  const double r = a.radius + t * (b.radius - a.radius);
  return std::hypot(s.cx - cx, s.cy - cy) + std::abs(s.radius - r);
}

}  // namespace

std::vector<std::size_t> even_sections(std::size_t chain_length, int count) {
  std::vector<std::size_t> out;
  if (chain_length < 3 || count <= 0) return out;
  const int wanted = std::min<int>(count, static_cast<int>(chain_length) - 2);
  for (int k = 1; k <= wanted; ++k) {
    const std::size_t i =
        static_cast<std::size_t>(k) * (chain_length - 1) / static_cast<std::size_t>(wanted + 1);
    if (i > 0 && i + 1 < chain_length && (out.empty() || out.back() != i)) out.push_back(i);
  }
  return out;
}

std::vector<std::size_t> shape_sections(const ReebGraph& graph,
                                        const std::vector<std::uint32_t>& chain, double tolerance) {
  std::vector<std::size_t> out;
  const std::size_t n = chain.size();
  if (n < 3) return out;
  const PlaneFrame frame = PlaneFrame::from_direction(graph.direction);
  std::vector<Shape> shapes;
  shapes.reserve(n);
  for (std::uint32_t c : chain) shapes.push_back(shape_of(graph.contours[c], frame));
  // Douglas-Peucker along the chain, in shape space.
  std::vector<bool> kept(n, false);
  kept.front() = kept.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    double worst = tolerance;
    std::size_t at = 0;
    for (std::size_t i = lo + 1; i < hi; ++i) {
      const double d = deviation(shapes[i], shapes[lo], shapes[hi]);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (at == 0) continue;
    kept[at] = true;
    stack.push_back({lo, at});
    stack.push_back({at, hi});
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (kept[i]) out.push_back(i);
  }
  return out;
}

}  // namespace ergc::encoder
