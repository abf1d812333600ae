// The mesh readers and writers behind ergc::read_mesh / write_mesh
// (include/ergc/mesh_io.h, where their contracts are): dispatch by extension,
// gzip, the untrusted-input guards.
#pragma once

#include <string>
#include <string_view>

#include "ergc/mesh_io.h"
#include "formats/sketch_glb.h"

namespace ergc::formats {

Expected<Mesh> read_mesh(const std::string& path, MeshReadInfo* info = nullptr);
Expected<Mesh> read_mesh_from_memory(std::string_view bytes, const std::string& name,
                                     MeshReadInfo* info = nullptr);
//! With settings.sketch_embedding other than kNone, `sketch` is what the
//! GLB carries (the caller has checked it and read its genus); the bytes in
//! settings.sketch are not used here.
Status write_mesh(const Mesh& mesh, const std::string& path, const WriteSettings& settings = {},
                  const GlbSketch* sketch = nullptr);

}  // namespace ergc::formats
