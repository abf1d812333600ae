// Mesh files in and out: OBJ, OFF, PLY, STL, glTF and GLB, each optionally gzip
// compressed. Every reader treats its input as untrusted: counts are checked
// against the file size before anything is allocated, and every failure is a
// kBadInput Status whose message reads "FILE: what (where)".
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "ergc/export.h"
#include "ergc/mesh.h"
#include "ergc/status.h"

namespace ergc {

//! What a reader saw besides the mesh itself.
struct MeshReadInfo {
  std::string format;                       //!< e.g. "OFF", "binary little-endian PLY"
  std::size_t polygons = 0;                 //!< faces as stored (before triangulation)
  std::size_t triangulated_polygons = 0;    //!< stored faces with more than three corners
  std::size_t welded_vertices = 0;          //!< duplicate positions merged (STL, glTF)
  std::size_t dropped_strip_triangles = 0;  //!< degenerate stitching triangles of strips
  bool compressed = false;                  //!< read through gzip
  bool all_triangles() const { return triangulated_polygons == 0; }
};

//! Reads the mesh at `path`, choosing the format by extension (.obj .off .ply
//! .stl .gltf .glb, case-insensitive, each optionally followed by .gz).
//! Polygons are triangulated; STL and glTF vertices are welded by exact position.
//! Every failure is kBadInput: a missing, unreadable or empty file, an unknown
//! extension, corrupt gzip, malformed or truncated content, a non-finite
//! coordinate or one beyond kMaxCoordinate (core/mesh.h), an index out of range, counts the file
//! cannot hold, or a mesh without faces. No exception escapes.
ERGC_API Expected<Mesh> read_mesh(const std::string& path, MeshReadInfo* info = nullptr);

//! Reads a mesh held in memory; `name` picks the format by extension and names
//! the input in messages. For tests and fuzzing.
ERGC_API Expected<Mesh> read_mesh_from_memory(std::string_view bytes, const std::string& name,
                                              MeshReadInfo* info = nullptr);

//! How a .glb's buffers are compressed.
enum class GlbCompression {
  kNone,     //!< stored as they are
  kMeshopt,  //!< EXT_meshopt_compression (meshoptimizer's vertex and index codecs)
  kDraco,    //!< KHR_draco_mesh_compression
};

//! Whether a .glb also carries the .erg sketch it was decoded from, in the
//! ERGC_sketch extension (docs/extensions/ERGC_sketch).
enum class SketchEmbedding {
  kNone,
  //! The mesh as usual plus the sketch, the extension used but not
  //! required: every viewer shows the mesh, a client with the extension can
  //! rebuild the surface from the sketch.
  kWithMesh,
  //! The sketch alone (no geometry; the extension required): about the
  //! .erg's size plus 400 bytes of glTF JSON.
  kSketchOnly,
};

//! How write_mesh encodes what the extension leaves open. The defaults write
//! the plain GLB of ergc 0.4 (float positions, no normals); `ergc decode`
//! asks for the compact one (docs/glb.md). Any setting other than the
//! defaults needs a .glb output (else kUsage).
struct WriteSettings {
  //! The same as compression = kDraco (the spelling of ergc 0.4).
  bool draco = false;
  GlbCompression compression = GlbCompression::kNone;
  //! Bits per quantized position coordinate, 1 to 16 (KHR_mesh_quantization
  //! for none and meshopt, Draco's own for Draco, which takes 14 for 0);
  //! 0 keeps float positions.
  int position_bits = 0;
  //! Smooth (area-weighted) vertex normals as normalized signed bytes
  //! (Draco: its 10-bit octahedral normals).
  bool normals = false;
  //! With kWithMesh or kSketchOnly (a .glb only), `sketch` must hold a whole
  //! .erg file, which is checked (as ergc::inspect does) and stored byte for
  //! byte with the genus and components it records. With kSketchOnly the
  //! mesh, compression, bits and normals are not used. The bytes are not
  //! copied into the settings: they must outlive the write_mesh call.
  SketchEmbedding sketch_embedding = SketchEmbedding::kNone;
  std::string_view sketch;
  bool is_plain() const {
    return !draco && compression == GlbCompression::kNone && position_bits == 0 && !normals &&
           sketch_embedding == SketchEmbedding::kNone;
  }
};

//! Writes `mesh` to `path` by extension (.obj .off .ply .stl .glb, and .gltf
//! with its buffer embedded), atomically: a temporary file beside it, then a
//! rename; on failure nothing is left (formats/atomic_file.h). OBJ, OFF and PLY
//! (binary, double) are lossless; STL and glTF store floats.
//! Errors: kUsage for an unknown extension, an unwritable path, or settings
//! a format cannot hold (position_bits outside 0 to 16, compression,
//! normals or a sketch for a format other than .glb), kBadInput for a
//! sketch to embed that is not a valid .erg file, kInternal
//! for a mesh breaking its invariant or a failed write.
ERGC_API Status write_mesh(const Mesh& mesh, const std::string& path,
                           const WriteSettings& settings = {});

}  // namespace ergc
