// The grid quantized GLB positions lie on (KHR_mesh_quantization): one step
// for the three axes, the box's largest side over 2^bits - 1, counted from
// the box's minimum. The GLB writer quantizes with it and the decoder picks
// its bits with it, so both see the same grid points.
#pragma once

#include <array>
#include <cstdint>

#include "ergc/mesh.h"

namespace ergc {

struct PositionGrid {
  Vec3 min;
  double step = 1;
  long max_q = 0;  //!< 2^bits - 1

  PositionGrid(const BoundingBox& box, int bits);
  std::array<std::uint16_t, 3> point_of(const Vec3& p) const;
};

//! The fewest bits per coordinate, from `bits` up to 16, whose grid keeps
//! every vertex of `mesh` on its own point: two vertices rounded together
//! would be one vertex to a reader that welds by position, and the surface
//! would stop being a manifold there. 16 when none does.
int distinct_position_bits(const Mesh& mesh, int bits);

}  // namespace ergc
