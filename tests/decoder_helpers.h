// What the decoder's unit tests share: crossings counted over a whole mesh,
// and rings laid into a surface under construction as the decoder lays them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/plane_frame.h"
#include "core/sketch.h"
#include "decoder/patch_context.h"
#include "decoder/rings.h"
#include "decoder/surface_under_construction.h"
#include "ergc/mesh.h"

namespace ergc::test {

//! A node with only its representative point set, at `representative`.
SketchNode node_at(const Vec3& representative);

//! One true entry per triangle of `mesh`.
std::vector<bool> everywhere(const Mesh& mesh);

//! How many triangles of `mesh` cross another or are degenerate
//! (decoder/patch_crossing.h).
std::size_t crossing_count(const Mesh& mesh);

//! `count` points evenly round the circle of `radius` about `center`,
//! counter-clockwise from angle `start` (radians).
std::vector<decoder::Point2> circle(decoder::Point2 center, double radius, int count,
                                    double start = 0);

//! Rings laid into a surface as reconstruct_surface lays them: fixed
//! vertices lifted to the ring's height in the frame of the direction +z.
struct LaidRings {
  decoder::SurfaceUnderConstruction surface;
  std::vector<decoder::Ring> rings;
  PlaneFrame frame = PlaneFrame::from_direction({0, 0, 1});

  //! Lays a ring through `uv` (as given, not resampled) at `height`;
  //! returns its contour index.
  std::uint32_t add_ring(const std::vector<decoder::Point2>& uv, double height);
  decoder::PatchContext context() { return {surface, rings, frame}; }
  //! The surface's positions and `tris`, for measuring a patch alone.
  Mesh mesh_of(const std::vector<Triangle>& tris) const;
};

}  // namespace ergc::test
