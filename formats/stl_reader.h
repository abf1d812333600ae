// STL, ascii ("solid ... facet normal ... outer loop / vertex x y z ×3 /
// endloop / endfacet ... endsolid", several solids allowed) and binary (80-byte
// header, triangle count, 50 bytes per triangle). Corners are welded by exact
// position (formats/vertex_welding.h) into a shared-vertex mesh.
#pragma once

#include <string>
#include <string_view>

#include "ergc/mesh.h"
#include "ergc/status.h"
#include "ergc/mesh_io.h"

namespace ergc::formats {

//! True when `bytes` are a binary STL: 84 + 50 n == size for the stored count
//! n, and, when the header starts with "solid" like an ascii file, its first
//! 84 bytes are not all text. A file that starts with "solid" but is not
//! binary by this test is read as ascii.
bool is_binary_stl(std::string_view bytes);

//! Parses STL bytes. Fails with kBadInput on a binary file whose size does not
//! match its triangle count ("(byte N)"), on an ascii facet with other than 3
//! vertices, a malformed or non-finite coordinate, an unexpected keyword, or
//! an ascii file that ends before "endsolid" ("(line N)").
Expected<Mesh> read_stl(std::string_view bytes, const std::string& name, MeshReadInfo& info);

}  // namespace ergc::formats
