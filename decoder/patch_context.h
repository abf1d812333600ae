// What every node patch is built from and into (DESIGN "Reconstruction").
#pragma once

#include <vector>

#include "core/plane_frame.h"
#include "decoder/rings.h"
#include "decoder/surface_under_construction.h"

namespace ergc::decoder {

//! The surface a patch adds its vertices to (its triangles are for the
//! caller to commit), the rings laid in it (one per contour, with their
//! vertices), and the frame of the level planes.
struct PatchContext {
  SurfaceUnderConstruction& surface;
  const std::vector<Ring>& rings;
  const PlaneFrame& frame;
};

}  // namespace ergc::decoder
