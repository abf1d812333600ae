// The .erg container: a Sketch as bytes and back (docs/FORMAT.md).
//
// Points are quantized to a grid of `bits` bits over the bounding box
// diagonal, predicted along each loop and entropy coded by an adaptive binary
// range coder (or, with `draco`, stored through a Draco point cloud). The
// reader treats every byte as untrusted: every section is length-prefixed and
// CRC-32 checked, every count is bounded by the bytes that remain, and any
// failure is a kBadInput Status "NAME: what (byte N)". Never throws, never
// asserts on input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/sketch.h"
#include "core/status.h"

namespace ergc::formats {

//! The container version this build writes; readers accept 1..kErgVersion.
inline constexpr std::uint8_t kErgVersion = 2;
//! The four magic bytes every .erg file starts with: "ERG" 0x1A.
inline constexpr char kErgMagic[4] = {'E', 'R', 'G', '\x1a'};

struct CodecOptions {
  int bits = 12;       //!< quantization bits per coordinate, 4..24, relative to the bbox diagonal
  bool draco = false;  //!< store the point stream through Draco instead of our range coder
};

//! One section of a container as stored (framing included: tag, length, CRC).
struct SectionSize {
  std::string name;  //!< "header", "graph", "contours" ("points" is the point stream)
  std::size_t bytes = 0;
};

//! What a container holds, besides the Sketch: for `ergc info` and `encode --json`.
struct SketchFileInfo {
  int version = 0;
  CodecOptions options;
  std::size_t total_bytes = 0;
  std::size_t contours = 0;
  std::size_t points = 0;
  std::vector<SectionSize> sections;  //!< in file order; bytes sum to total_bytes minus the prefix
};

//! The container bytes of `sketch`: points are quantized (so decode_sketch
//! returns them on the grid), and encode(decode(encode(s))) == encode(s).
//! Fails with kUsage for options out of range and kInternal for a sketch that
//! breaks its own invariants (an index out of range, a contour with fewer than
//! three points, levels not ascending, a non-finite coordinate, an empty box).
Expected<std::string> encode_sketch(const Sketch& sketch, const CodecOptions& options);
//! The same, also describing the result in `*info`.
Expected<std::string> encode_sketch(const Sketch& sketch, const CodecOptions& options,
                                    SketchFileInfo* info);

//! Parses container bytes; `name` names the input in messages. Accepts
//! versions 1..kErgVersion; any corruption (truncation, bit flip, bad CRC,
//! absurd count, index out of range, trailing bytes, wrong magic, a newer
//! version: "unsupported version N") is kBadInput "NAME: what (byte N)".
//! Allocates at most a bounded multiple of bytes.size().
Expected<Sketch> decode_sketch(std::string_view bytes, const std::string& name);
//! The same, also describing the container in `*info`.
Expected<Sketch> decode_sketch(std::string_view bytes, const std::string& name,
                               SketchFileInfo* info);

//! True when `bytes` starts with kErgMagic (for dispatch in `ergc info`).
bool has_erg_magic(std::string_view bytes);

//! encode_sketch, then write_file_atomically: on failure nothing is written.
Status write_sketch(const std::string& path, const Sketch& sketch, const CodecOptions& options,
                    SketchFileInfo* info = nullptr);
//! read_file_bytes, then decode_sketch with the path as the name.
Expected<Sketch> read_sketch(const std::string& path, SketchFileInfo* info = nullptr);

}  // namespace ergc::formats
