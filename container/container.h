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
#include "ergc/sketch_info.h"
#include "ergc/status.h"

namespace ergc::container {

//! The container version this build writes; readers accept 1..kErgVersion.
inline constexpr std::uint8_t kErgVersion = 5;
//! The four magic bytes every .erg file starts with: "ERG" 0x1A.
inline constexpr char kErgMagic[4] = {'E', 'R', 'G', '\x1a'};

//! The container bytes of `sketch`, its points on the grid of sketch.bits
//! (so decode_sketch returns them there), the point streams range coded or,
//! with `draco`, Draco point clouds; encode(decode(encode(s))) == encode(s).
//! Its contours go into chunks as their tags say (SketchContour::chunk), in
//! file order: chunk 0's as the sketch lists them, each later chunk's by arc
//! and level. `info`, when given, describes the result. `version` is
//! kErgVersion or 3 (the layout before chunks, for a sketch of one chunk);
//! kErgVersion writes version 4 (the same layout) for a sketch whose
//! split_rings_at_target is false, which version 5 would change.
//! Fails with kUsage for sketch.bits outside 4..24 or another version, and
//! kInternal for a sketch that breaks its own invariants (an index out of
//! range, a contour with fewer than three points, levels not ascending, a
//! non-finite coordinate, an empty box, chunk tags check_chunks refuses).
Expected<std::string> encode_sketch(const Sketch& sketch, bool draco = false,
                                    ContainerInfo* info = nullptr, int version = kErgVersion);

//! Parses container bytes; `name` names the input in messages. Accepts
//! versions 1..kErgVersion; any corruption (truncation, bit flip, bad CRC,
//! absurd count, index out of range, trailing bytes, wrong magic, a newer
//! version: "unsupported version N") is kBadInput "NAME: what (byte N)".
//! Allocates at most a bounded multiple of bytes.size().
Expected<Sketch> decode_sketch(std::string_view bytes, const std::string& name);
//! The same, also describing the container in `*info`.
Expected<Sketch> decode_sketch(std::string_view bytes, const std::string& name,
                               ContainerInfo* info);
//! The same with a byte budget: when `max_bytes` > 0, the sketch of the
//! longest prefix of whole chunks within the file's first `max_bytes` bytes
//! (its error record and prefix errors those of that prefix). The whole file
//! is still framed and checksummed, so a file cut short is refused as
//! always; the chunks beyond the budget are not parsed. kUsage when even
//! chunk 0 does not fit.
Expected<Sketch> decode_sketch(std::string_view bytes, const std::string& name, ContainerInfo* info,
                               std::size_t max_bytes);

//! True when `bytes` starts with kErgMagic (for dispatch in `ergc info`).
bool has_erg_magic(std::string_view bytes);

}  // namespace ergc::container
