// The in-plane axes of a level plane, shared by the encoder (which stores
// contour points as 2D) and the decoder (which lifts them back to 3D).
#pragma once

#include <cmath>

#include "ergc/mesh.h"

namespace ergc {

//! Orthonormal axes (u, v) of the planes orthogonal to the unit direction d,
//! with u x v = d. Deterministic: the same d always gives the same frame.
struct PlaneFrame {
  Vec3 u, v, d;

  static PlaneFrame from_direction(const Vec3& d) {
    // Any vector not parallel to d seeds the frame.
    const Vec3 seed = std::abs(d.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    Vec3 u = cross(seed, d);
    u = u * (1.0 / norm(u));
    return {u, cross(d, u), d};
  }
  double to_u(const Vec3& p) const { return dot(p, u); }
  double to_v(const Vec3& p) const { return dot(p, v); }
  //! The 3D point at in-plane coordinates (a, b) on the level at `height`.
  Vec3 lift(double a, double b, double height) const { return u * a + v * b + d * height; }
};

}  // namespace ergc
