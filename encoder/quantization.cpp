#include "encoder/quantization.h"

#include <algorithm>
#include <cmath>

#include "core/plane_frame.h"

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

}  // namespace ergc::encoder
