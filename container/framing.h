// The framing of the .erg container (docs/FORMAT.md, "File layout"): the
// magic and version prefix, each section's length, payload and CRC-32, the
// plain-byte encodings (varint, zigzag, floats) and the bounded cursor the
// section readers read untrusted bytes with. Offsets in messages are file
// offsets.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ergc/sketch_info.h"
#include "ergc/status.h"

namespace ergc::container {

inline constexpr std::size_t kPrefixBytes = 5;  // magic + version

//! Makes a reader's errors: kBadInput "NAME: what (byte N)", NAME the input.
class FailAt {
 public:
  //! `name` must outlive this (so a temporary is refused).
  explicit FailAt(const std::string& name) : name_(name) {}
  explicit FailAt(std::string&&) = delete;
  Status operator()(std::string_view what, std::size_t byte) const;

 private:
  const std::string& name_;
};

void put_varint(std::string& out, std::uint64_t value);
std::uint64_t zigzag(std::int64_t v);
std::int64_t unzigzag(std::uint64_t v);
void put_f64(std::string& out, double v);

//! A cursor over one section's payload (untrusted bytes). Every read checks
//! the bytes left and returns false when it cannot be done or gives a value
//! no writer makes (a non-minimal varint, a non-finite float).
class ByteCursor {
 public:
  //! `data` starts at file offset `base`.
  ByteCursor(std::string_view data, std::size_t base) : data_(data), base_(base) {}
  //! The file offset of the next byte.
  std::size_t offset() const { return base_ + position_; }
  //! The file offset of the first byte.
  std::size_t base() const { return base_; }
  std::size_t remaining() const { return data_.size() - position_; }
  bool u8(std::uint8_t* v);
  //! Unsigned LEB128 in its shortest form (so that bytes round-trip exactly).
  bool varint(std::uint64_t* v);
  bool f64(double* v);
  //! The top three bytes of an f32 (its low mantissa byte zero).
  bool f24(double* v);
  bool f32(double* v);
  //! The next `n` bytes, or as many as remain.
  std::string_view take(std::size_t n);

 private:
  std::string_view data_;
  std::size_t base_;
  std::size_t position_ = 0;
};

//! What the header section's CRC covers before the section itself, given the
//! file's first bytes: from version 5 its magic and version (kPrefixBytes),
//! so a flipped version cannot pass for the other of two same-layout
//! versions; nothing before.
inline std::string_view header_crc_prefix(std::string_view file, int version) {
  return version >= 5 ? file.substr(0, kPrefixBytes) : std::string_view();
}

//! zlib's CRC-32 of `covered` followed by `bytes`.
std::uint32_t crc_of(std::string_view bytes, std::string_view covered = {});

//! Appends a version 2 section: varint length, payload, CRC of both, with
//! `covered` before them (header_crc_prefix).
//! (Version 1 led with a tag byte; the order is fixed, so the tag only
//! repeated what the reader knew.)
void put_section(std::string& out, std::string_view payload, std::string_view covered = {});

//! One section's payload, where it starts in the file.
struct Section {
  std::string_view payload;
  std::size_t offset = 0;
  ByteCursor cursor() const { return ByteCursor(payload, offset); }
};

//! The sections of a container, in file order.
struct Sections {
  Section header, contours, graph;
  //! v4: the refinement chunks that follow, each one section.
  std::vector<Section> chunks;
  //! Each section's bytes as stored (framing included), for ContainerInfo.
  std::vector<SectionSize> sizes;
};

//! The version byte of `bytes`, after checking the magic: errors
//! "truncated: no .erg magic" or "not an .erg file (bad magic)" at byte 0,
//! "truncated: no version" or "unsupported version N (this reader accepts
//! 1 to kErgVersion)" at byte 4.
Expected<int> read_prefix(std::string_view bytes, const FailAt& fail);

//! Splits the bytes after the prefix into the three sections (version 4:
//! and any number of refinement chunks after them, one section each),
//! checking every section's framing (version 1: its tag) and CRC before any
//! payload is parsed, and that no byte follows the last section.
Expected<Sections> read_sections(std::string_view bytes, int version, const FailAt& fail);

}  // namespace ergc::container
