// Buffer views compressed by EXT_meshopt_compression (and KHR_meshopt_
// compression, its ratified successor with the same layout), decoded with
// meshoptimizer's own decoders. No tinygltf type appears here: gltf_io.cpp
// reads the extension object and hands over the numbers.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "ergc/status.h"

namespace ergc::formats {

//! The extension's `mode`: which bitstream the compressed bytes hold.
enum class MeshoptMode { kAttributes, kTriangles, kIndices };

//! The extension's `filter`, applied to ATTRIBUTES after decoding.
enum class MeshoptFilter { kNone, kOctahedral, kQuaternion, kExponential };

//! The mode spelled `text` in the JSON ("ATTRIBUTES", "TRIANGLES", "INDICES"),
//! or nothing for any other spelling.
std::optional<MeshoptMode> meshopt_mode(std::string_view text);

//! The filter spelled `text` ("NONE", "OCTAHEDRAL", "QUATERNION",
//! "EXPONENTIAL"), or nothing; KHR's "COLOR" is nothing too, since the
//! meshoptimizer ergc is built with has no decoder for it.
std::optional<MeshoptFilter> meshopt_filter(std::string_view text);

//! One compressed buffer view, as its extension object describes it.
struct MeshoptView {
  std::string_view compressed;  //!< the extension's [byteOffset, byteOffset + byteLength)
  std::size_t count = 0;        //!< elements (indices for TRIANGLES and INDICES)
  std::size_t byte_stride = 0;  //!< bytes per element
  MeshoptMode mode = MeshoptMode::kAttributes;
  MeshoptFilter filter = MeshoptFilter::kNone;
};

//! The most decoded bytes one compressed byte can stand for: the attribute
//! bitstream spends at least 2 header bits on each group of 16 bytes, the
//! triangle bitstream a code byte per triangle (12 bytes of 32-bit indices),
//! the index sequence a byte per index.
constexpr std::size_t kMeshoptMaxExpansion = 64;

//! Decodes `view` into count * byte_stride bytes, filter applied, with
//! meshopt_decodeVertexBuffer / meshopt_decodeIndexBuffer /
//! meshopt_decodeIndexSequence and meshopt_decodeFilterOct/Quat/Exp.
//! The compressed bytes are untrusted: the extension's rules (ATTRIBUTES
//! stride a multiple of 4 up to 256; TRIANGLES count a multiple of 3;
//! TRIANGLES and INDICES stride 2 or 4 and no filter; OCTAHEDRAL stride 4 or
//! 8, QUATERNION 8, EXPONENTIAL a multiple of 4), which meshoptimizer only
//! asserts, are checked first, and a count the compressed bytes cannot hold
//! (past the bitstream's expansion bound, or more than `max_bytes` decoded)
//! is refused before anything is allocated. A vertex stream of a codec
//! version newer than the linked meshoptimizer decodes is named as such.
//! Errors are kBadInput with a plain message for the caller to place.
Expected<std::vector<unsigned char>> decode_meshopt_view(const MeshoptView& view,
                                                         std::size_t max_bytes);

}  // namespace ergc::formats
