// Wavefront OBJ: "v x y z" and "f a b c ..." statements; corners may be
// written "v", "v/vt", "v//vn" or "v/vt/vn", with negative (relative) indices.
// Every other statement (vt, vn, g, o, s, usemtl, mtllib, l, p, ...) is skipped.
#pragma once

#include <string>
#include <string_view>

#include "ergc/mesh.h"
#include "ergc/status.h"
#include "ergc/mesh_io.h"

namespace ergc::formats {

//! Parses OBJ text; polygons are triangulated (formats/polygon_triangulation.h).
//! Fails with kBadInput ("NAME: what (line N)") on a malformed number, a
//! non-finite coordinate, a vertex with fewer than three coordinates, a face
//! with fewer than three corners, an index of 0 or out of range. A file
//! without faces is not an error here (the dispatcher refuses empty meshes).
Expected<Mesh> read_obj(std::string_view text, const std::string& name, MeshReadInfo& info);

}  // namespace ergc::formats
