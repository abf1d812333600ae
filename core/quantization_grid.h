// The .erg container's quantization grid (docs/FORMAT.md). The encoder
// snaps contours onto it before simplifying, so that what it checks is what
// the codec stores, and the codec's writer and reader quantize with it: all
// three must agree bit for bit, so there is one definition.
#pragma once

#include <cstdint>

#include "core/plane_frame.h"
#include "ergc/mesh.h"

namespace ergc {

//! The grid of `bits` bits for a sketch's box and direction: step
//! diagonal / (2^bits - 1); contour points count from the smallest plane
//! coordinates of the box's corners, representatives from the box's minimum,
//! levels span the box's extent along the direction.
struct QuantizationGrid {
  PlaneFrame frame;
  Vec3 box_min;
  double step = 1;
  double u_min = 0, v_min = 0;
  double h_min = 0, h_max = 0;
  std::int64_t max_q = 0;

  QuantizationGrid(const BoundingBox& box, const Vec3& direction, int bits);

  //! The grid value nearest `value` counted from `origin`, within 0..max_q.
  std::int64_t quantize(double value, double origin) const;
  double dequantize(std::int64_t q, double origin) const {
    return origin + static_cast<double>(q) * step;
  }
  //! `value` on the sub-grid of 2^s steps from `origin`, as the codec
  //! dequantizes a grid value k * 2^s.
  double snap(double value, double origin, int s) const;
};

}  // namespace ergc
