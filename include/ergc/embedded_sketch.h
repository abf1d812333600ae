// The sketch a GLB carries in the ERGC_sketch extension
// (docs/extensions/ERGC_sketch): written by write_mesh with
// WriteSettings::sketch_embedding, read back here.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "ergc/export.h"
#include "ergc/mesh.h"
#include "ergc/mesh_io.h"
#include "ergc/status.h"

namespace ergc {

//! What a GLB's ERGC_sketch extension holds.
struct EmbeddedSketch {
  std::string bytes;  //!< the .erg file, byte for byte as it was embedded
  //! What the extension states of the original, checked against the sketch.
  long original_genus = 0;
  std::size_t original_components = 0;
  //! The extension is required and the file holds no mesh (--sketch-only).
  bool sketch_only = false;
};

//! The sketch carried by a glTF or GLB in memory (the first mesh with an
//! ERGC_sketch extension); nothing when the file has no such mesh. The file
//! is read with the same checks as read_mesh_from_memory, the extension's
//! buffer view is checked against the binary chunk before anything is
//! copied, and the sketch is checked as ergc::inspect does. `name` names
//! the input in messages. Errors (kBadInput): a file read_mesh refuses
//! before geometry, an extension object that is malformed or points outside
//! the buffer, "NAME: embedded sketch: what (byte N)" for a corrupt sketch,
//! and a stated genus or component count that differs from the sketch's.
ERGC_API Expected<std::optional<EmbeddedSketch>> read_embedded_sketch(std::string_view bytes,
                                                                      const std::string& name);

//! True when `bytes` start with the GLB magic "glTF".
ERGC_API bool is_glb(std::string_view bytes);

//! The .erg bytes that ergc::decode reads of `bytes` under a byte budget
//! (DecodeSettings::max_bytes): `bytes` themselves when the budget is 0 or
//! every chunk fits, else the sketch of the longest prefix of whole chunks
//! written as a file of its own (format version 4 with that many chunks, its
//! error record that of the prefix), which decodes to the same surface as
//! `bytes` under the budget. A prefix of the file's bytes would not do: its
//! header counts every chunk, so readers refuse it as truncated. Errors:
//! those of ergc::decode's reading (kBadInput, kUsage below the first chunk).
ERGC_API Expected<std::string> sketch_within_budget(std::string_view bytes, const std::string& name,
                                                    std::size_t max_bytes);

//! A surface from a mesh file: what read_mesh reads, or, for a GLB holding
//! only a sketch (ERGC_sketch required), the surface ergc::decode rebuilds
//! from it with default settings (kTopology when it does not keep the
//! original's topology). Errors as read_mesh's and ergc::decode's.
ERGC_API Expected<Mesh> read_surface(const std::string& path, MeshReadInfo* info = nullptr);

}  // namespace ergc
