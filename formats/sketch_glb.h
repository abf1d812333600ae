// The ERGC_sketch glTF extension on the writing side (docs/extensions/
// ERGC_sketch): the .erg bytes a GLB carries in a buffer view of its binary
// chunk, referenced from the mesh object. The reading side is in gltf_io.h,
// which owns the GLB parser.
#pragma once

#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

#include "ergc/status.h"

namespace ergc::formats {

//! The extension's name, as it appears in extensionsUsed and on the mesh.
inline constexpr const char* kSketchExtension = "ERGC_sketch";

//! A sketch to embed and what the extension states of it, so that a client
//! can show the genus before it decodes anything.
struct GlbSketch {
  std::string_view bytes;  //!< a whole .erg file
  long original_genus = 0;
  std::size_t original_components = 0;
};

//! Adds `sketch` to a glTF being written as a GLB: its bytes appended to
//! `bin` (the BIN chunk, buffer 0) at a 4-byte aligned offset as a new
//! buffer view without stride, the ERGC_sketch object on meshes[0], the
//! extension in extensionsUsed (not required: the mesh stays a mesh), and
//! buffers[0].byteLength set to the grown chunk. `gltf` must already have
//! its meshes, bufferViews and buffers arrays.
void embed_sketch(nlohmann::json& gltf, std::string& bin, const GlbSketch& sketch);

//! The smallest GLB that carries `sketch` and nothing else: one mesh whose
//! single primitive has no geometry (a POSITION accessor of three zero
//! vertices without a buffer view, min and max [0,0,0], which the Khronos
//! validator accepts), ERGC_sketch both used and required, so a client
//! without it refuses the file instead of showing a degenerate triangle.
//! The JSON holds no optional property (no generator, no names).
//! kInternal when the sketch is empty or 4 GiB or more.
Expected<std::string> write_sketch_only_glb(const GlbSketch& sketch);

}  // namespace ergc::formats
