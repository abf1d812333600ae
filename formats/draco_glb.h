// GLB with the mesh compressed by Draco (KHR_draco_mesh_compression). Kept
// apart from gltf_io.h: Draco's headers and tinygltf's must never meet in one
// translation unit (libdraco exports an older tinygltf), so this GLB's JSON is
// assembled by hand.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ergc/mesh.h"
#include "ergc/status.h"
#include "formats/sketch_glb.h"

namespace ergc::formats {

//! The GLB bytes of `mesh` as one Draco-compressed triangle primitive:
//! positions quantized to `position_bits` bits (Draco's default 11 is coarse
//! for sketches; 14 keeps them within 1/16384 of the box), the POSITION and
//! index accessors declared without buffer views as the extension requires,
//! and the extension both used and required. With `normals`, the smooth
//! vertex normals of core/vertex_normals.h as a NORMAL attribute
//! (Draco's octahedral coding at kDracoNormalBits). With `sketch`, also
//! carries it (ERGC_sketch, formats/sketch_glb.h). Fails with kInternal when
//! Draco fails or the mesh breaks its invariant.
Expected<std::string> write_draco_glb(const Mesh& mesh, int position_bits = 14,
                                      bool normals = false, const GlbSketch* sketch = nullptr);

//! Bits of Draco's quantized normals, as for the meshopt GLB's octahedral
//! normals: within a degree, and 13 % smaller files than 10 bits on fertility.
inline constexpr int kDracoNormalBits = 8;

//! One triangle primitive as a KHR_draco_mesh_compression buffer holds it.
struct DracoPrimitive {
  std::vector<Vec3> positions;  //!< one per Draco point (the glTF's vertices)
  std::vector<Triangle> triangles;
};

//! Decodes the Draco mesh in `bytes` (a glTF buffer view), taking the
//! attribute whose Draco unique id is `position_id` as POSITION (three
//! components). `points` and `corners` are the counts the glTF's POSITION
//! and index accessors declare (at most 2^26 and 3 * 2^27); the decoded mesh
//! must have exactly those. Draco itself sizes its buffers by its own header,
//! within its own checks. Errors are plain messages for the caller to place
//! (kBadInput): not a Draco mesh, a count that disagrees, no such attribute.
Expected<DracoPrimitive> decode_draco_primitive(std::string_view bytes, int position_id,
                                                std::size_t points, std::size_t corners);

}  // namespace ergc::formats
