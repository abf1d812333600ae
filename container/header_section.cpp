#include "container/header_section.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "container/chunks.h"
#include "container/entropy_coder.h"
#include "container/format_bounds.h"
#include "container/grid_snap.h"
#include "core/byte_order.h"
#include "core/octahedral.h"
#include "core/quantization_grid.h"

namespace ergc::container {
namespace {

constexpr std::uint8_t kFlagDraco = 1;
// Version 2: the box is stored as f64 (else f32) because one of its values is
// not a float; the encoder rounds boxes outward to floats, so only sketches
// read from version 1 files need it.
constexpr std::uint8_t kFlagBoxF64 = 2;
// Version 2: the box is stored as the top three bytes of f32 values (their
// low mantissa byte is zero: the encoder rounds the box outward to such
// values when that grows it by at most 1e-4 of its diagonal).
constexpr std::uint8_t kFlagBoxF24 = 4;
// Version 2 keeps the level mode and the direction code in the flags byte.
constexpr int kLevelModeShift = 3;  // bits 3-4
constexpr int kDirectionShift = 5;  // bits 5-7

enum LevelMode : std::uint8_t { kQuantizedLevels = 0, kF64Levels = 1, kGapCodedLevels = 2 };
enum class BoxFormat { kF64, kF32, kF24 };
// The direction code of an axis not in the table: three f64 follow.
constexpr std::uint8_t kExplicitDirection = 6;
// Version 3: a direction on the octahedral grid (core/octahedral.h, the ones
// `--direction auto` chooses): two u16 follow.
constexpr std::uint8_t kOctahedralDirection = 7;

std::uint8_t direction_code(const Vec3& d) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = 0; sign < 2; ++sign) {
      Vec3 e;
      (axis == 0 ? e.x : axis == 1 ? e.y : e.z) = sign ? -1.0 : 1.0;
      if (d == e) return static_cast<std::uint8_t>(axis + 3 * sign);
    }
  }
  return kExplicitDirection;
}

Vec3 direction_of_code(std::uint8_t code) {
  Vec3 e;
  const double s = code >= 3 ? -1.0 : 1.0;
  const int axis = code % 3;
  (axis == 0 ? e.x : axis == 1 ? e.y : e.z) = s;
  return e;
}

//! The face count of a closed triangle mesh with the vertices and Euler
//! characteristic of `stats` (3F = 2E, so F = 2 (V - chi)): v2 stores the
//! face count as the difference from it, zero for every mesh ergc encodes.
//! Modulo 2^64, so that any value round-trips.
std::uint64_t closed_mesh_faces(const OriginalStats& stats) {
  return 2 * (stats.vertices - static_cast<std::uint64_t>(stats.euler));
}

// Version 3: the error record's values are stored in units of 1e-5 of the
// diagonal; the distances rounded up, so that a stored bound is never lower
// than the measured one.
constexpr double kErrorUnitsPerOne = 1e5;              // divided by, so 1976 reads as 0.01976
constexpr std::uint64_t kMaxErrorUnits = 100000;       // max_error < 1
constexpr std::uint64_t kMaxDistanceUnits = 1u << 30;  // 10^4 diagonals

std::uint64_t error_units(double value, bool round_up) {
  const double units = value * kErrorUnitsPerOne;
  // A value read back is units / kErrorUnitsPerOne, which may land a hair above the
  // integer: that must give the same integer again.
  const double rounded = round_up ? std::ceil(units - 1e-6) : std::round(units);
  return static_cast<std::uint64_t>(std::clamp(rounded, 0.0, double(kMaxDistanceUnits)));
}

void put_error_record(std::string& out, const ErrorRecord& e) {
  const std::uint64_t target = error_units(e.max_error, false);
  put_varint(out, target);
  if (target == 0) return;
  put_varint(out, error_units(e.hausdorff_rel, true));
  put_varint(out, error_units(e.mean_rel, true));
}

// Version 4: a chunk count no writer reaches (each chunk is a section of at
// least six bytes, and the reader compares the count with the sections).
constexpr std::uint64_t kMaxChunks = 1u << 24;

//! v4: the chunk count, then with a target each prefix's distances but the
//! whole sketch's (the error record holds those).
void put_chunks(std::string& out, const Sketch& s, std::size_t chunks) {
  put_varint(out, chunks);
  for (const PrefixError& e : s.prefix_errors) {
    put_varint(out, error_units(e.hausdorff_rel, true));
    put_varint(out, error_units(e.mean_rel, true));
  }
}

Status read_chunks(ByteCursor& h, const FailAt& fail, Sketch* s, std::size_t* chunks) {
  std::uint64_t count = 0;
  if (!h.varint(&count) || count < 1 || count > kMaxChunks) {
    return fail("bad chunk count", h.offset());
  }
  *chunks = static_cast<std::size_t>(count);
  if (s->error.max_error == 0) return Status::ok();
  // Each prefix's record costs at least two bytes.
  if (count - 1 > h.remaining() / 2) return fail("bad chunk count", h.offset());
  for (std::uint64_t k = 0; k + 1 < count; ++k) {
    std::uint64_t hausdorff = 0, mean = 0;
    if (!h.varint(&hausdorff) || hausdorff > kMaxDistanceUnits || !h.varint(&mean) ||
        mean > hausdorff) {
      return fail("bad measured error of a prefix", h.offset());
    }
    s->prefix_errors.push_back({static_cast<double>(hausdorff) / kErrorUnitsPerOne,
                                static_cast<double>(mean) / kErrorUnitsPerOne});
  }
  return Status::ok();
}

Status read_error_record(ByteCursor& h, const FailAt& fail, ErrorRecord* e) {
  std::uint64_t target = 0, hausdorff = 0, mean = 0;
  if (!h.varint(&target) || target >= kMaxErrorUnits) return fail("bad error bound", h.offset());
  if (target == 0) return Status::ok();
  if (!h.varint(&hausdorff) || hausdorff > kMaxDistanceUnits || !h.varint(&mean) ||
      mean > hausdorff) {
    return fail("bad measured error", h.offset());
  }
  e->max_error = static_cast<double>(target) / kErrorUnitsPerOne;
  e->hausdorff_rel = static_cast<double>(hausdorff) / kErrorUnitsPerOne;
  e->mean_rel = static_cast<double>(mean) / kErrorUnitsPerOne;
  return Status::ok();
}

//! Levels mode 2: the quantized levels as (multiple, remainder) of their most
//! common gap, range coded.
struct LevelModels {
  IntegerModel first, first_remainder, multiple, remainder;
};

std::int64_t common_gap(const std::vector<std::int64_t>& q) {
  std::vector<std::int64_t> gaps;
  for (std::size_t i = 1; i < q.size(); ++i) gaps.push_back(q[i] - q[i - 1]);
  if (gaps.empty()) return 1;
  std::sort(gaps.begin(), gaps.end());
  std::int64_t best = gaps[0], best_run = 0;
  for (std::size_t i = 0; i < gaps.size();) {
    std::size_t j = i;
    while (j < gaps.size() && gaps[j] == gaps[i]) ++j;
    if (static_cast<std::int64_t>(j - i) > best_run) {
      best_run = static_cast<std::int64_t>(j - i);
      best = gaps[i];
    }
    i = j;
  }
  return best;
}

std::string gap_coded_levels(const std::vector<std::int64_t>& q) {
  std::string out;
  const std::int64_t gap = common_gap(q);
  put_varint(out, static_cast<std::uint64_t>(gap));
  LevelModels m;
  RangeEncoder rc;
  // v2: the first level as a multiple of the gap past half a gap (slice
  // levels sit half a spacing inside the range), so it costs a few bits.
  const std::int64_t first_multiple = q[0] / gap;  // the nearest to (q0 - gap/2) / gap
  m.first.encode_unsigned(rc, static_cast<std::uint64_t>(first_multiple));
  m.first_remainder.encode(rc, q[0] - gap / 2 - first_multiple * gap);
  std::int64_t previous_multiple = 1;
  for (std::size_t i = 1; i < q.size(); ++i) {
    const std::int64_t d = q[i] - q[i - 1];
    const std::int64_t multiple = (d + gap / 2) / gap;
    m.multiple.encode_unsigned(rc, static_cast<std::uint64_t>(multiple),
                               IntegerModel::bucket_after(previous_multiple));
    m.remainder.encode(rc, d - multiple * gap);
    previous_multiple = multiple;
  }
  return out + rc.finish();
}

// ---------------------------------------------------------------------------
// Reading, in the order of the fields.

Status check_bits(std::uint8_t bits, const ByteCursor& h, const FailAt& fail) {
  if (bits < kMinBits || bits > kMaxBits) {
    return fail("quantization bits out of range", h.base() + 1);
  }
  return Status::ok();
}

Status read_genus(ByteCursor& h, const FailAt& fail, OriginalStats* original) {
  std::uint64_t components = 0;
  if (!h.varint(&components) || components > h.remaining()) {
    return fail("bad component count", h.offset());
  }
  for (std::uint64_t i = 0; i < components; ++i) {
    std::uint64_t value = 0;
    if (!h.varint(&value) || unzigzag(value) < 0 || unzigzag(value) > (std::int64_t{1} << 31) - 1) {
      return fail("bad genus", h.offset());
    }
    original->genus_per_component.push_back(static_cast<std::int32_t>(unzigzag(value)));
  }
  return Status::ok();
}

Status read_box(ByteCursor& h, BoxFormat format, const FailAt& fail, BoundingBox* box) {
  double* values[6] = {&box->min.x, &box->min.y, &box->min.z,
                       &box->max.x, &box->max.y, &box->max.z};
  for (double* v : values) {
    const bool read = format == BoxFormat::kF24   ? h.f24(v)
                      : format == BoxFormat::kF64 ? h.f64(v)
                                                  : h.f32(v);
    if (!read) return fail("bad bounding box", h.offset());
  }
  if (box->empty() || !(box->min.y <= box->max.y) || !(box->min.z <= box->max.z) ||
      !(box->diagonal() > 0) || !std::isfinite(box->diagonal())) {
    return fail("degenerate bounding box", h.offset());
  }
  return Status::ok();
}

Status read_direction(ByteCursor& h, std::uint8_t code, bool octahedral, const FailAt& fail,
                      Vec3* direction) {
  if (code == kOctahedralDirection && octahedral) {
    std::uint8_t b[4] = {};
    for (std::uint8_t& v : b) {
      if (!h.u8(&v)) return fail("bad direction", h.offset());
    }
    *direction = octahedral_direction({static_cast<std::uint16_t>(b[0] | (b[1] << 8)),
                                       static_cast<std::uint16_t>(b[2] | (b[3] << 8))});
    return Status::ok();
  }
  if (code > kExplicitDirection) return fail("bad direction", h.offset());
  if (code != kExplicitDirection) {
    *direction = direction_of_code(code);
    return Status::ok();
  }
  if (!h.f64(&direction->x) || !h.f64(&direction->y) || !h.f64(&direction->z) ||
      std::abs(norm(*direction) - 1) > 1e-9) {
    return fail("bad direction", h.offset());
  }
  return Status::ok();
}

//! Whether `count` levels of `mode` can be in the bytes left: a plain level
//! costs at least a byte, a gap-coded one at least two binary decisions.
bool level_count_fits(std::uint64_t count, std::uint8_t mode, const ByteCursor& h) {
  return mode <= kGapCodedLevels && (mode == kGapCodedLevels || count <= h.remaining());
}

Status append_level(double level, std::size_t at, const FailAt& fail, std::vector<double>* levels) {
  if (!levels->empty() && !(level > levels->back())) return fail("levels not ascending", at);
  levels->push_back(level);
  return Status::ok();
}

Status read_quantized_levels(ByteCursor& h, std::uint64_t count, const QuantizationGrid& grid,
                             const FailAt& fail, std::vector<double>* levels) {
  std::int64_t previous_q = -1;
  for (std::uint64_t i = 0; i < count; ++i) {
    std::uint64_t value = 0;
    if (!h.varint(&value) || value > static_cast<std::uint64_t>(kTopLevel)) {
      return fail("bad level", h.offset());
    }
    previous_q += static_cast<std::int64_t>(value) + 1;
    if (previous_q > kTopLevel) return fail("bad level", h.offset());
    const double level = grid.h_min + static_cast<double>(previous_q) * level_step(grid);
    ERGC_RETURN_IF_ERROR(append_level(level, h.offset(), fail, levels));
  }
  return Status::ok();
}

Status read_f64_levels(ByteCursor& h, std::uint64_t count, const FailAt& fail,
                       std::vector<double>* levels) {
  for (std::uint64_t i = 0; i < count; ++i) {
    double level = 0;
    if (!h.f64(&level)) return fail("bad level", h.offset());
    ERGC_RETURN_IF_ERROR(append_level(level, h.offset(), fail, levels));
  }
  return Status::ok();
}

//! The first gap-coded level's grid value, false when out of range.
using FirstLevelReader = bool (*)(RangeDecoder& rc, LevelModels& m, std::uint64_t gap,
                                  std::int64_t* q0);

//! v1: q_0 itself.
bool read_first_level_v1(RangeDecoder& rc, LevelModels& m, std::uint64_t, std::int64_t* q0) {
  std::uint64_t value = 0;
  if (!m.first.decode_unsigned(rc, &value) || value > static_cast<std::uint64_t>(kTopLevel)) {
    return false;
  }
  *q0 = static_cast<std::int64_t>(value);
  return true;
}

//! v2: q_0 = k G + floor(G / 2) + r.
bool read_first_level_v2(RangeDecoder& rc, LevelModels& m, std::uint64_t gap, std::int64_t* q0) {
  std::uint64_t multiple = 0;
  std::int64_t remainder = 0;
  if (!m.first.decode_unsigned(rc, &multiple) || multiple > static_cast<std::uint64_t>(kTopLevel) ||
      !m.first_remainder.decode(rc, &remainder)) {
    return false;
  }
  const auto half = static_cast<std::int64_t>(gap / 2);
  *q0 = static_cast<std::int64_t>(multiple) * static_cast<std::int64_t>(gap) + half + remainder;
  return *q0 >= 0 && *q0 <= kTopLevel;
}

//! Mode 2: the common gap, then a range-coded stream to the end of the header.
Status read_gap_coded_levels(ByteCursor& h, std::uint64_t count, const QuantizationGrid& grid,
                             StreamEnd stream_end, FirstLevelReader read_first, const FailAt& fail,
                             std::vector<double>* levels) {
  std::uint64_t gap = 0;
  if (!h.varint(&gap) || gap < 1 || gap > static_cast<std::uint64_t>(kTopLevel)) {
    return fail("bad level gap", h.offset());
  }
  const std::size_t stream_offset = h.offset();
  const std::string_view bytes = h.take(h.remaining());
  LevelModels m;
  RangeDecoder rc(bytes, stream_end);
  std::int64_t previous_q = -1, previous_multiple = 1;
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::size_t at = stream_offset + rc.position();
    if (i == 0) {
      if (!read_first(rc, m, gap, &previous_q)) return fail("bad level", at);
    } else {
      std::uint64_t multiple = 0;
      std::int64_t remainder = 0;
      if (!m.multiple.decode_unsigned(rc, &multiple,
                                      IntegerModel::bucket_after(previous_multiple)) ||
          multiple > static_cast<std::uint64_t>(kTopLevel) || !m.remainder.decode(rc, &remainder)) {
        return fail("bad level", at);
      }
      previous_multiple = static_cast<std::int64_t>(multiple);
      const std::int64_t d =
          static_cast<std::int64_t>(multiple) * static_cast<std::int64_t>(gap) + remainder;
      if (d < 1 || d > kTopLevel) return fail("levels not ascending", at);
      previous_q += d;
      if (previous_q > kTopLevel) return fail("bad level", at);
    }
    const double level = grid.h_min + static_cast<double>(previous_q) * level_step(grid);
    ERGC_RETURN_IF_ERROR(append_level(level, h.offset(), fail, levels));
  }
  if (rc.overrun()) return fail("truncated levels", stream_offset + bytes.size());
  return Status::ok();
}

//! How a version codes its gap-coded levels.
struct GapCoding {
  StreamEnd stream_end;
  FirstLevelReader read_first;
};

//! The levels after their count and mode; then the header must end.
Status read_levels(ByteCursor& h, std::uint64_t count, std::uint8_t mode, const Sketch& sketch,
                   const GapCoding& coding, const FailAt& fail, std::vector<double>* levels) {
  const QuantizationGrid grid(sketch.original.bounding_box, sketch.direction, sketch.bits);
  if (mode == kGapCodedLevels) {
    ERGC_RETURN_IF_ERROR(
        read_gap_coded_levels(h, count, grid, coding.stream_end, coding.read_first, fail, levels));
  } else if (mode == kQuantizedLevels) {
    ERGC_RETURN_IF_ERROR(read_quantized_levels(h, count, grid, fail, levels));
  } else {
    ERGC_RETURN_IF_ERROR(read_f64_levels(h, count, fail, levels));
  }
  if (h.remaining() != 0) return fail("unexpected bytes in the header", h.offset());
  return Status::ok();
}

}  // namespace

std::string write_header(const Sketch& s, const std::vector<std::int64_t>& levels_on_grid,
                         bool draco_points, int version) {
  std::string header;
  const BoundingBox& box = s.original.bounding_box;
  const double box_values[6] = {box.min.x, box.min.y, box.min.z, box.max.x, box.max.y, box.max.z};
  const bool box_is_float = std::all_of(std::begin(box_values), std::end(box_values), [](double v) {
    return static_cast<double>(static_cast<float>(v)) == v;
  });
  const bool box_is_short =
      box_is_float && std::all_of(std::begin(box_values), std::end(box_values), [](double v) {
        return (std::bit_cast<std::uint32_t>(static_cast<float>(v)) & 0xffu) == 0;
      });
  std::uint8_t dcode = direction_code(s.direction);
  const std::array<std::uint16_t, 2> octahedral = octahedral_code(s.direction);
  if (dcode == kExplicitDirection && octahedral_direction(octahedral) == s.direction) {
    dcode = kOctahedralDirection;
  }
  const std::uint8_t level_mode = s.levels.empty()          ? kQuantizedLevels
                                  : !levels_on_grid.empty() ? kGapCodedLevels
                                                            : kF64Levels;
  header.push_back(static_cast<char>((draco_points ? kFlagDraco : 0) |
                                     (box_is_float ? 0 : kFlagBoxF64) |
                                     (box_is_short ? kFlagBoxF24 : 0) |
                                     (level_mode << kLevelModeShift) | (dcode << kDirectionShift)));
  header.push_back(static_cast<char>(s.bits));
  put_error_record(header, s.error);
  if (version >= 4) put_chunks(header, s, chunk_count(s));
  put_varint(header, s.original.vertices);
  put_varint(header, zigzag(s.original.euler));
  put_varint(header,
             zigzag(static_cast<std::int64_t>(s.original.faces - closed_mesh_faces(s.original))));
  put_varint(header, s.original.genus_per_component.size());
  for (std::int32_t g : s.original.genus_per_component) put_varint(header, zigzag(g));
  for (double v : box_values) {
    if (box_is_short) {
      const std::uint32_t top = std::bit_cast<std::uint32_t>(static_cast<float>(v)) >> 8;
      for (int k = 0; k < 3; ++k) header.push_back(static_cast<char>((top >> (8 * k)) & 0xffu));
    } else if (box_is_float) {
      append_le(header, static_cast<float>(v));
    } else {
      put_f64(header, v);
    }
  }
  if (dcode == kExplicitDirection) {
    for (double v : {s.direction.x, s.direction.y, s.direction.z}) put_f64(header, v);
  } else if (dcode == kOctahedralDirection) {
    for (std::uint16_t v : octahedral) append_le(header, v);
  }
  put_varint(header, s.levels.size());
  if (level_mode == kGapCodedLevels) {
    header += gap_coded_levels(levels_on_grid);
  } else if (level_mode == kF64Levels) {
    for (double h : s.levels) put_f64(header, h);
  }
  return header;
}

Expected<Header> read_header_v1(const Section& section, const FailAt& fail, Sketch* s) {
  ByteCursor h = section.cursor();
  std::uint8_t flags = 0, bits = 0;
  if (!h.u8(&flags) || !h.u8(&bits)) return fail("truncated header", h.offset());
  if ((flags & ~kFlagDraco) != 0) return fail("unknown flags", h.base());
  ERGC_RETURN_IF_ERROR(check_bits(bits, h, fail));
  std::uint64_t euler = 0;
  if (!h.varint(&s->original.vertices) || !h.varint(&s->original.faces) || !h.varint(&euler)) {
    return fail("bad mesh statistics", h.offset());
  }
  s->original.euler = unzigzag(euler);
  ERGC_RETURN_IF_ERROR(read_genus(h, fail, &s->original));
  ERGC_RETURN_IF_ERROR(read_box(h, BoxFormat::kF64, fail, &s->original.bounding_box));
  std::uint8_t direction = 0;
  if (!h.u8(&direction)) return fail("bad direction", h.offset());
  ERGC_RETURN_IF_ERROR(read_direction(h, direction, false, fail, &s->direction));
  s->bits = bits;
  std::uint64_t level_count = 0;
  std::uint8_t level_mode = 0;
  if (!h.varint(&level_count) || level_count > kMaxPointsPerByte * (h.remaining() + 1) ||
      !h.u8(&level_mode) || !level_count_fits(level_count, level_mode, h)) {
    return fail("bad level count", h.offset());
  }
  ERGC_RETURN_IF_ERROR(read_levels(h, level_count, level_mode, *s,
                                   {StreamEnd::kComplete, read_first_level_v1}, fail, &s->levels));
  return Header{(flags & kFlagDraco) != 0};
}

namespace {

//! Versions 2 to 4: v3 adds the error record after the bits and the
//! octahedral direction code, v4 the chunks after the error record.
Expected<Header> read_header_v2_to_v4(const Section& section, const FailAt& fail, int version,
                                      Sketch* s) {
  const bool version3 = version >= 3;
  ByteCursor h = section.cursor();
  std::uint8_t flags = 0, bits = 0;
  if (!h.u8(&flags) || !h.u8(&bits)) return fail("truncated header", h.offset());
  if ((flags & kFlagBoxF64) != 0 && (flags & kFlagBoxF24) != 0) {
    return fail("unknown flags", h.base());
  }
  ERGC_RETURN_IF_ERROR(check_bits(bits, h, fail));
  if (version3) ERGC_RETURN_IF_ERROR(read_error_record(h, fail, &s->error));
  std::size_t chunks = 1;
  if (version >= 4) ERGC_RETURN_IF_ERROR(read_chunks(h, fail, s, &chunks));
  std::uint64_t euler = 0, face_excess = 0;
  if (!h.varint(&s->original.vertices) || !h.varint(&euler) || !h.varint(&face_excess)) {
    return fail("bad mesh statistics", h.offset());
  }
  s->original.euler = unzigzag(euler);
  s->original.faces =
      closed_mesh_faces(s->original) + static_cast<std::uint64_t>(unzigzag(face_excess));
  ERGC_RETURN_IF_ERROR(read_genus(h, fail, &s->original));
  const BoxFormat box_format = (flags & kFlagBoxF24) != 0   ? BoxFormat::kF24
                               : (flags & kFlagBoxF64) != 0 ? BoxFormat::kF64
                                                            : BoxFormat::kF32;
  ERGC_RETURN_IF_ERROR(read_box(h, box_format, fail, &s->original.bounding_box));
  ERGC_RETURN_IF_ERROR(read_direction(h, static_cast<std::uint8_t>(flags >> kDirectionShift),
                                      version3, fail, &s->direction));
  s->bits = bits;
  std::uint64_t level_count = 0;
  const auto level_mode = static_cast<std::uint8_t>((flags >> kLevelModeShift) & 3u);
  if (!h.varint(&level_count) || level_count > kMaxPointsPerByte * (h.remaining() + 1) ||
      !level_count_fits(level_count, level_mode, h)) {
    return fail("bad level count", h.offset());
  }
  ERGC_RETURN_IF_ERROR(read_levels(h, level_count, level_mode, *s,
                                   {StreamEnd::kTrimmed, read_first_level_v2}, fail, &s->levels));
  return Header{(flags & kFlagDraco) != 0, chunks};
}

}  // namespace

Expected<Header> read_header_v2(const Section& section, const FailAt& fail, Sketch* s) {
  return read_header_v2_to_v4(section, fail, 2, s);
}

Expected<Header> read_header_v3(const Section& section, const FailAt& fail, Sketch* s) {
  return read_header_v2_to_v4(section, fail, 3, s);
}

Expected<Header> read_header_v4(const Section& section, const FailAt& fail, Sketch* s) {
  return read_header_v2_to_v4(section, fail, 4, s);
}

}  // namespace ergc::container
