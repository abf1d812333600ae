#include "container/framing.h"

#include <zlib.h>

#include <bit>
#include <cmath>

#include "container/container.h"
#include "core/byte_order.h"
#include "core/parse_error.h"

namespace ergc::container {
namespace {

constexpr const char* kSectionNames[3] = {"header", "contours", "graph"};
// Version 1's section tags, in the fixed order.
constexpr char kSectionTags[3] = {'H', 'C', 'G'};

// Fuzz builds may skip the checksum so that mutations reach the parsers.
#ifdef ERGC_FUZZ_SKIP_CRC
constexpr bool kCheckCrc = false;
#else
constexpr bool kCheckCrc = true;
#endif

}  // namespace

Status FailAt::operator()(std::string_view what, std::size_t byte) const {
  return parse_error_at_byte(name_, what, byte);
}

void put_varint(std::string& out, std::uint64_t value) {
  while (value >= 0x80) {
    out.push_back(static_cast<char>((value & 0x7f) | 0x80));
    value >>= 7;
  }
  out.push_back(static_cast<char>(value));
}

std::uint64_t zigzag(std::int64_t v) {
  return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}

std::int64_t unzigzag(std::uint64_t v) {
  return static_cast<std::int64_t>(v >> 1) ^ -static_cast<std::int64_t>(v & 1);
}

void put_f64(std::string& out, double v) { append_le(out, v); }

bool ByteCursor::u8(std::uint8_t* v) {
  if (remaining() < 1) return false;
  *v = static_cast<std::uint8_t>(data_[position_++]);
  return true;
}

bool ByteCursor::varint(std::uint64_t* v) {
  std::uint64_t value = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    std::uint8_t byte;
    if (!u8(&byte)) return false;
    if (shift == 63 && byte > 1) return false;
    value |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
    if ((byte & 0x80) == 0) {
      // Only the shortest encoding is valid, so that bytes round-trip exactly.
      if (byte == 0 && shift > 0) return false;
      *v = value;
      return true;
    }
  }
  return false;
}

bool ByteCursor::f64(double* v) {
  if (remaining() < 8) return false;
  *v = load_le<double>(data_.data() + position_);
  position_ += 8;
  return std::isfinite(*v);
}

bool ByteCursor::f24(double* v) {
  if (remaining() < 3) return false;
  std::uint32_t top = 0;
  for (int k = 0; k < 3; ++k) {
    top |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(data_[position_ + k])) << (8 * k);
  }
  position_ += 3;
  *v = std::bit_cast<float>(top << 8);
  return std::isfinite(*v);
}

bool ByteCursor::f32(double* v) {
  if (remaining() < 4) return false;
  *v = load_le<float>(data_.data() + position_);
  position_ += 4;
  return std::isfinite(*v);
}

std::string_view ByteCursor::take(std::size_t n) {
  const std::string_view s = data_.substr(position_, n);
  position_ += n;
  return s;
}

std::uint32_t crc_of(std::string_view bytes, std::string_view covered) {
  const auto crc =
      crc32(0L, reinterpret_cast<const Bytef*>(covered.data()), static_cast<uInt>(covered.size()));
  return static_cast<std::uint32_t>(
      crc32(crc, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

void put_section(std::string& out, std::string_view payload, std::string_view covered) {
  const std::size_t start = out.size();
  put_varint(out, payload.size());
  out += payload;
  append_le(out, crc_of(std::string_view(out).substr(start), covered));
}

Expected<int> read_prefix(std::string_view bytes, const FailAt& fail) {
  if (bytes.size() < 4 || !has_erg_magic(bytes)) {
    return fail(bytes.size() < 4 ? "truncated: no .erg magic" : "not an .erg file (bad magic)", 0);
  }
  if (bytes.size() < kPrefixBytes) return fail("truncated: no version", 4);
  const int version = static_cast<std::uint8_t>(bytes[4]);
  if (version < 1 || version > kErgVersion) {
    return fail("unsupported version " + std::to_string(version) + " (this reader accepts 1 to " +
                    std::to_string(kErgVersion) + ")",
                4);
  }
  return version;
}

namespace {

//! The section at `*position` (advanced past it), checking its framing and
//! CRC (of `covered` and the section); `tag` is version 1's tag byte (0: none).
Expected<Section> read_section(std::string_view bytes, const std::string& name, char tag,
                               std::string_view covered, const FailAt& fail,
                               std::size_t* position) {
  const std::size_t start = *position;
  const std::size_t tag_bytes = tag != 0 ? 1 : 0;
  if (start >= bytes.size()) return fail("truncated: missing the " + name + " section", start);
  if (tag != 0 && bytes[start] != tag) return fail("expected the " + name + " section", start);
  ByteCursor cursor(bytes.substr(start + tag_bytes), start + tag_bytes);
  std::uint64_t length = 0;
  if (!cursor.varint(&length)) return fail("truncated or bad section length", start + tag_bytes);
  // Compared without adding to `length`: a 10-byte varint near 2^64 would wrap.
  if (cursor.remaining() < 4 || length > cursor.remaining() - 4) {
    return fail("truncated " + name + " section", start);
  }
  const std::size_t payload_start = cursor.offset();
  const std::size_t end = payload_start + static_cast<std::size_t>(length);
  const std::uint32_t stored = load_le<std::uint32_t>(bytes.data() + end);
  if (kCheckCrc && stored != crc_of(bytes.substr(start, end - start), covered)) {
    return fail("checksum mismatch in the " + name + " section", end);
  }
  *position = end + 4;
  return Section{bytes.substr(payload_start, static_cast<std::size_t>(length)), payload_start};
}

}  // namespace

Expected<Sections> read_sections(std::string_view bytes, int version, const FailAt& fail) {
  const bool tagged = version == 1;
  Sections sections;
  Section* in_order[3] = {&sections.header, &sections.contours, &sections.graph};
  std::size_t position = kPrefixBytes;
  for (int k = 0; k < 3; ++k) {
    const std::size_t start = position;
    const std::string_view covered =
        k == 0 ? header_crc_prefix(bytes, version) : std::string_view();
    auto section = read_section(bytes, kSectionNames[k], tagged ? kSectionTags[k] : 0, covered,
                                fail, &position);
    if (!section) return section.status();
    *in_order[k] = *section;
    sections.sizes.push_back({kSectionNames[k], position - start});
  }
  while (version >= 4 && position < bytes.size()) {
    const std::size_t start = position;
    const std::string name = "chunk " + std::to_string(sections.chunks.size() + 1);
    auto section = read_section(bytes, name, 0, {}, fail, &position);
    if (!section) return section.status();
    sections.chunks.push_back(*section);
    sections.sizes.push_back({name, position - start});
  }
  if (position != bytes.size()) return fail("trailing bytes after the last section", position);
  return sections;
}

}  // namespace ergc::container
