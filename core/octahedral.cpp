#include "core/octahedral.h"

#include <algorithm>
#include <cmath>

namespace ergc {
namespace {

// Even, so that 0 and the axes are on the grid.
constexpr double kSteps = 65534.0;

double sign_of(double v) { return v < 0 ? -1.0 : 1.0; }

std::uint16_t to_code(double v) {
  return static_cast<std::uint16_t>(std::lround((std::clamp(v, -1.0, 1.0) + 1) * 0.5 * kSteps));
}

double from_code(std::uint16_t c) { return static_cast<double>(c) / kSteps * 2 - 1; }

}  // namespace

std::array<std::uint16_t, 2> octahedral_code(const Vec3& d) {
  const double l1 = std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
  double u = d.x / l1, v = d.y / l1;
  if (d.z < 0) {
    const double fu = (1 - std::abs(v)) * sign_of(u), fv = (1 - std::abs(u)) * sign_of(v);
    u = fu;
    v = fv;
  }
  return {to_code(u), to_code(v)};
}

Vec3 octahedral_direction(const std::array<std::uint16_t, 2>& code) {
  double x = from_code(code[0]), y = from_code(code[1]);
  const double z = 1 - std::abs(x) - std::abs(y);
  if (z < 0) {
    const double fx = (1 - std::abs(y)) * sign_of(x), fy = (1 - std::abs(x)) * sign_of(y);
    x = fx;
    y = fy;
  }
  const double largest = std::max({std::abs(x), std::abs(y), std::abs(z)});
  const Vec3 scaled{x / largest, y / largest, z / largest};
  return scaled * (1.0 / norm(scaled));
}

}  // namespace ergc
