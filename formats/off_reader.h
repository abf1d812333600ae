// Object File Format: "OFF" (or COFF, NOFF, CNOFF, STOFF, ... headers), then
// "nv nf ne", nv vertex lines and nf face lines "n i1 ... in [colour]".
// '#' starts a comment anywhere; extra values on a vertex or face line
// (normals, colours, texture coordinates) are skipped.
#pragma once

#include <string>
#include <string_view>

#include "ergc/mesh.h"
#include "ergc/status.h"
#include "ergc/mesh_io.h"

namespace ergc::formats {

//! Parses OFF text; polygons are triangulated. Fails with kBadInput
//! ("NAME: what (line N)") on a missing or unsupported header (4OFF, nOFF,
//! binary OFF), counts the remaining bytes cannot hold, a malformed or
//! non-integer number, a non-finite coordinate, a face with fewer than three
//! corners or an index out of range, and a file that ends early.
Expected<Mesh> read_off(std::string_view text, const std::string& name, MeshReadInfo& info);

}  // namespace ergc::formats
