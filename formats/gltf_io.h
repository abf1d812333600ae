// glTF 2.0 in and out, through tinygltf compiled privately in gltf_io.cpp (in
// its own namespace, so that it cannot clash with the copy libdraco exports).
// Nothing of tinygltf appears in this header.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ergc/mesh.h"
#include "ergc/mesh_io.h"
#include "ergc/status.h"

namespace ergc::formats {

//! Linear RGBA in [0, 1].
using Rgba = std::array<float, 4>;

//! Line segments drawn as one LINES primitive (e.g. the arcs of a Reeb graph).
struct LineSet {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<std::array<VertexIndex, 2>> segments;  //!< indices into positions
  Rgba color{1, 1, 1, 1};
};

//! Points drawn as one POINTS primitive (e.g. the nodes of a Reeb graph).
struct PointSet {
  std::string name;
  std::vector<Vec3> positions;
  Rgba color{1, 1, 1, 1};
};

//! What a GLB holds: a triangle mesh (may be empty), optionally coloured per
//! vertex, plus any number of line and point sets, each its own node.
struct GlbScene {
  Mesh mesh;
  std::string mesh_name = "mesh";
  std::vector<Rgba> vertex_colors;  //!< empty, or one per mesh vertex (COLOR_0)
  std::vector<LineSet> lines;
  std::vector<PointSet> points;
};

//! True when `bytes` start with the GLB magic "glTF".
bool is_glb(std::string_view bytes);

//! Reads a .gltf (JSON; buffers as data URIs or files relative to the
//! directory of `name`, never outside it: no absolute path, no "..") or a GLB (detected by its
//! magic). Every triangle primitive (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN;
//! indexed or not) of every node of the default scene (of all scenes when none
//! is set; of all meshes when there are no nodes) is taken, with node transforms
//! (matrix or TRS) composed down the hierarchy and applied to the positions;
//! primitives under a mirroring transform have their winding flipped. Vertices
//! are welded by exact position (info.welded_vertices). Point and line
//! primitives are skipped. Positions may be quantized (KHR_mesh_quantization:
//! normalized or integer components, dequantized by the node transform),
//! primitives Draco-compressed (KHR_draco_mesh_compression) and buffer views
//! meshopt-compressed (EXT_ or KHR_meshopt_compression, decoded by
//! formats/meshopt_buffers.h only when a triangle needs them; fallback buffers
//! without data are never loaded). Fails with kBadInput on malformed JSON or
//! GLB chunks, out-of-range indices or accessors that overrun their buffers,
//! compressed views that are corrupt or claim more than their bytes can hold,
//! non-finite positions, cyclic node hierarchies, a required extension ergc
//! cannot read (named in the message: one that may change the triangles,
//! such as EXT_mesh_gpu_instancing), ERGC_sketch required (a GLB holding only
//! a sketch, which read_gltf_sketch reads), or scenes too large to instantiate.
Expected<Mesh> read_gltf(std::string_view bytes, const std::string& name, MeshReadInfo& info);

//! What the ERGC_sketch extension (formats/sketch_glb.h) of a glTF states,
//! with the bytes its buffer view holds.
struct GltfSketch {
  std::string bytes;  //!< the .erg file, unchecked
  long original_genus = 0;
  std::size_t original_components = 0;
  //! ERGC_sketch is in extensionsRequired: the mesh is a placeholder and
  //! read_gltf refuses the file.
  bool required = false;
};

//! The sketch carried by the first mesh of `bytes` (read as read_gltf reads
//! it, with the same container checks) that has the ERGC_sketch extension;
//! nothing when none has. Fails with kBadInput for what read_gltf refuses
//! before it reads geometry, for an extension object that is not an object
//! or lacks an integer bufferView, a positive byteLength or originalGenus /
//! originalComponents >= 0, for a buffer view that does not exist, is not of
//! buffer 0, has a stride, differs in length or overruns the buffer (checked
//! before the bytes are copied), and for a file that requires the extension
//! but carries no sketch. The sketch's own bytes are not checked here.
Expected<std::optional<GltfSketch>> read_gltf_sketch(std::string_view bytes,
                                                     const std::string& name);

//! The GLB bytes of `scene`: positions as float VEC3 with min/max, indices as
//! uint32, COLOR_0 as float VEC4, all in one binary buffer with 4-byte aligned
//! views. Fails with kInternal when the scene breaks the Mesh invariant
//! (index out of range, non-finite or beyond float range coordinate) or when
//! vertex_colors has the wrong size.
Expected<std::string> write_glb(const GlbScene& scene);
Expected<std::string> write_glb(const Mesh& mesh);

//! The same scene as a self-contained .gltf JSON document (buffer embedded as
//! a base64 data URI).
Expected<std::string> write_gltf_embedded(const GlbScene& scene);
Expected<std::string> write_gltf_embedded(const Mesh& mesh);

}  // namespace ergc::formats
