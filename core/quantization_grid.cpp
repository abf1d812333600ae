#include "core/quantization_grid.h"

#include <algorithm>
#include <cmath>

namespace ergc {

QuantizationGrid::QuantizationGrid(const BoundingBox& box, const Vec3& direction, int bits)
    : frame(PlaneFrame::from_direction(direction)), box_min(box.min) {
  max_q = (std::int64_t{1} << bits) - 1;
  step = box.diagonal() / static_cast<double>(max_q);
  u_min = v_min = h_min = HUGE_VAL;
  h_max = -HUGE_VAL;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p{(corner & 1) ? box.max.x : box.min.x, (corner & 2) ? box.max.y : box.min.y,
                 (corner & 4) ? box.max.z : box.min.z};
    u_min = std::min(u_min, frame.to_u(p));
    v_min = std::min(v_min, frame.to_v(p));
    h_min = std::min(h_min, dot(p, direction));
    h_max = std::max(h_max, dot(p, direction));
  }
}

std::int64_t QuantizationGrid::quantize(double value, double origin) const {
  const double q = std::nearbyint((value - origin) / step);
  return static_cast<std::int64_t>(std::clamp(q, 0.0, static_cast<double>(max_q)));
}

double QuantizationGrid::snap(double value, double origin, int s) const {
  const double scale = std::ldexp(1.0, s);
  const double k = std::clamp(std::nearbyint((value - origin) / (step * scale)), 0.0,
                              static_cast<double>(max_q >> s));
  return origin + k * scale * step;
}

}  // namespace ergc
