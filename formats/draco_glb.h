// GLB with the mesh compressed by Draco (KHR_draco_mesh_compression). Kept
// apart from gltf_io.h: Draco's headers and tinygltf's must never meet in one
// translation unit (libdraco exports an older tinygltf), so this GLB's JSON is
// assembled by hand.
#pragma once

#include <string>

#include "core/mesh.h"
#include "core/status.h"

namespace ergc::formats {

//! The GLB bytes of `mesh` as one Draco-compressed triangle primitive:
//! positions quantized to `position_bits` bits (Draco's default 11 is coarse
//! for sketches; 14 keeps them within 1/16384 of the box), the POSITION and
//! index accessors declared without buffer views as the extension requires,
//! and the extension both used and required. Fails with kInternal when Draco
//! fails or the mesh breaks its invariant.
Expected<std::string> write_draco_glb(const Mesh& mesh, int position_bits = 14);

}  // namespace ergc::formats
