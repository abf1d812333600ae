// Serialising a Mesh to the bytes of each text or binary mesh format (the
// GLB/glTF writers live in formats/gltf_io.h). Writing the bytes to disk is
// formats/atomic_file.h's job.
#pragma once

#include <string>

#include "ergc/mesh.h"
#include "ergc/status.h"

namespace ergc::formats {

//! "v x y z" and "f a b c" lines (1-based), coordinates in the shortest form
//! that reads back to the same double.
Expected<std::string> write_obj_bytes(const Mesh& mesh);

//! "OFF", counts, vertices, "3 a b c" faces; exact doubles as for OBJ.
Expected<std::string> write_off_bytes(const Mesh& mesh);

//! Binary little-endian PLY with double x, y, z (lossless) and a
//! "list uchar uint vertex_indices" face element.
Expected<std::string> write_ply_bytes(const Mesh& mesh);

//! Binary STL: an 80-byte header that does not start with "solid", float
//! facet normals and corners. Coordinates are rounded to float.
Expected<std::string> write_stl_bytes(const Mesh& mesh);

//! Checks the Mesh invariant (finite coordinates, indices in range) that the
//! writers rely on; kInternal when it is broken (a bug upstream).
Status check_mesh_invariant(const Mesh& mesh);

}  // namespace ergc::formats
