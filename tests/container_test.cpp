// The .erg container (container/): its framing, each section's writer and
// its reader per format version, round trips and byte-exact re-encoding,
// golden files of format versions 1 and 2, and untrusted input in both
// versions (every truncation, a flip of every bit, wrong magic, future
// versions, absurd counts, forged payloads with valid checksums), with the
// exact messages and byte offsets readers give.
#include "container/container.h"
#include "core/octahedral.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

#include <unistd.h>

#include "container/chunks.h"
#include "container/contour_section.h"
#include "container/framing.h"
#include "container/graph_section.h"
#include "container/grid_snap.h"
#include "container/header_section.h"
#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "formats/gzip_input.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

using test::read_bytes;

using container::FailAt;
using container::Section;

Sketch sketch_of(const Mesh& mesh, int slices, int sections = 0) {
  auto prepared = erg::prepare_mesh(mesh);
  EXPECT_TRUE(prepared.has_value());
  GraphSettings options;
  options.slices = slices;
  auto graph = erg::build_erg(*prepared, options);
  EXPECT_TRUE(graph.has_value());
  EncodeSettings encode;
  encode.sections.sections_per_arc = sections;
  return encoder::encode_graph(*graph, prepared->topology, encode);
}

//! A standing torus at 12 slices with three sections per arc, the i-th
//! section of each arc in refinement chunk i, with an error record and the
//! distances of each prefix: a progressive sketch of four chunks.
Sketch chunked_sketch() {
  Sketch s = sketch_of(test::make_torus(1.0, 0.35, 48, 24, {1, 0, 0}), 12, 3);
  for (const SketchArc& a : s.arcs) {
    for (std::size_t i = 1; i + 1 < a.contours.size(); ++i) {
      s.contours[a.contours[i]].chunk = static_cast<std::uint32_t>(std::min<std::size_t>(i, 3));
    }
  }
  s.error = {0.02, 0.015, 0.004};
  s.prefix_errors = {{0.2, 0.05}, {0.08, 0.02}, {0.03, 0.008}};
  return s;
}

std::string golden(const std::string& file) {
  return read_bytes(std::string(ERGC_TEST_DATA) + "/" + file);
}

//! The golden files of every version, Draco and range coded.
const char* const kGoldenFiles[] = {
    "sphere_v1.erg", "torus_v1.erg", "fertility_v1.erg", "fertility_draco_v1.erg",
    "sphere_v2.erg", "torus_v2.erg", "fertility_v2.erg", "fertility_draco_v2.erg",
    "sphere_v3.erg", "torus_v3.erg", "fertility_v3.erg", "fertility_draco_v3.erg",
    "sphere_v4.erg", "torus_v4.erg", "fertility_v4.erg", "fertility_draco_v4.erg",
    "sphere_v5.erg", "torus_v5.erg", "fertility_v5.erg", "fertility_draco_v5.erg"};

void expect_same_sketch(const Sketch& a, const Sketch& b, const std::string& what) {
  EXPECT_EQ(a.bits, b.bits) << what;
  EXPECT_EQ(a.original.vertices, b.original.vertices) << what;
  EXPECT_EQ(a.original.faces, b.original.faces) << what;
  EXPECT_EQ(a.original.euler, b.original.euler) << what;
  EXPECT_EQ(a.original.genus_per_component, b.original.genus_per_component) << what;
  EXPECT_EQ(a.original.bounding_box.min, b.original.bounding_box.min) << what;
  EXPECT_EQ(a.original.bounding_box.max, b.original.bounding_box.max) << what;
  EXPECT_EQ(a.direction, b.direction) << what;
  EXPECT_EQ(a.levels, b.levels) << what;
  ASSERT_EQ(a.contours.size(), b.contours.size()) << what;
  for (std::size_t c = 0; c < a.contours.size(); ++c) {
    EXPECT_EQ(a.contours[c].level, b.contours[c].level) << what << " contour " << c;
    EXPECT_EQ(a.contours[c].points, b.contours[c].points) << what << " contour " << c;
    EXPECT_EQ(a.contours[c].chunk, b.contours[c].chunk) << what << " contour " << c;
  }
  EXPECT_EQ(a.error.max_error, b.error.max_error) << what;
  EXPECT_EQ(a.error.hausdorff_rel, b.error.hausdorff_rel) << what;
  EXPECT_EQ(a.error.mean_rel, b.error.mean_rel) << what;
  ASSERT_EQ(a.prefix_errors.size(), b.prefix_errors.size()) << what;
  for (std::size_t k = 0; k < a.prefix_errors.size(); ++k) {
    EXPECT_EQ(a.prefix_errors[k].hausdorff_rel, b.prefix_errors[k].hausdorff_rel) << what << k;
    EXPECT_EQ(a.prefix_errors[k].mean_rel, b.prefix_errors[k].mean_rel) << what << k;
  }
  ASSERT_EQ(a.nodes.size(), b.nodes.size()) << what;
  for (std::size_t n = 0; n < a.nodes.size(); ++n) {
    EXPECT_EQ(a.nodes[n].type, b.nodes[n].type) << what << " node " << n;
    EXPECT_EQ(a.nodes[n].extremum, b.nodes[n].extremum) << what << " node " << n;
    EXPECT_EQ(a.nodes[n].contours, b.nodes[n].contours) << what << " node " << n;
    EXPECT_EQ(a.nodes[n].representative, b.nodes[n].representative) << what << " node " << n;
    EXPECT_EQ(a.nodes[n].component, b.nodes[n].component) << what << " node " << n;
  }
  ASSERT_EQ(a.arcs.size(), b.arcs.size()) << what;
  for (std::size_t k = 0; k < a.arcs.size(); ++k) {
    EXPECT_EQ(a.arcs[k].lower_node, b.arcs[k].lower_node) << what << " arc " << k;
    EXPECT_EQ(a.arcs[k].upper_node, b.arcs[k].upper_node) << what << " arc " << k;
    EXPECT_EQ(a.arcs[k].contours, b.arcs[k].contours) << what << " arc " << k;
  }
}

//! The message of a failed Expected, or "ok".
template <typename T>
std::string message_of(const Expected<T>& e) {
  return e.has_value() ? "ok" : e.status().message();
}
std::string message_of(const Status& s) { return s.is_ok() ? "ok" : s.message(); }

//! The sections of a file: (start of its framing, start of the payload,
//! payload length) each; version 1 sections start with their tag.
std::vector<std::array<std::size_t, 3>> section_layout(const std::string& bytes) {
  std::vector<std::array<std::size_t, 3>> sections;
  const std::size_t tag = bytes[4] == 1 ? 1 : 0;
  std::size_t position = 5;
  while (position < bytes.size()) {
    std::size_t length = 0, shift = 0, i = position + tag;
    for (;; ++i, shift += 7) {
      length |= static_cast<std::size_t>(bytes[i] & 0x7f) << shift;
      if ((bytes[i] & 0x80) == 0) break;
    }
    sections.push_back({position, i + 1, length});
    position = i + 1 + length + 4;
  }
  return sections;
}

//! `bytes` with every section's CRC recomputed for the layout of `original`,
//! as a forger (or erg_payload_fuzz) would.
std::string with_fixed_checksums(std::string bytes, const std::string& original) {
  for (const auto& [start, payload, length] : section_layout(original)) {
    // As the reader: by the version byte of `bytes`.
    const std::string_view covered =
        start == container::kPrefixBytes
            ? container::header_crc_prefix(bytes, static_cast<std::uint8_t>(bytes[4]))
            : std::string_view();
    const std::uint32_t crc =
        container::crc_of(std::string_view(bytes).substr(start, payload + length - start), covered);
    std::memcpy(bytes.data() + payload + length, &crc, 4);
  }
  return bytes;
}

// ---------------------------------------------------------------------------
// Framing.

TEST(Framing, VarintsRoundTripInTheirShortestFormOnly) {
  const std::uint64_t values[] = {
      0, 1, 127, 128, 300, std::uint64_t{1} << 35, std::numeric_limits<std::uint64_t>::max()};
  std::string bytes;
  for (std::uint64_t v : values) container::put_varint(bytes, v);
  container::ByteCursor cursor(bytes, 100);
  for (std::uint64_t expected : values) {
    std::uint64_t v = 0;
    ASSERT_TRUE(cursor.varint(&v));
    EXPECT_EQ(v, expected);
  }
  EXPECT_EQ(cursor.remaining(), 0u);
  EXPECT_EQ(cursor.offset(), 100 + bytes.size());
  std::uint64_t v = 0;
  EXPECT_FALSE(cursor.varint(&v));  // nothing left
  // 0 as two bytes, and a value past 2^64, are no writer's output.
  EXPECT_FALSE(container::ByteCursor(std::string("\x80\x00", 2), 0).varint(&v));
  EXPECT_FALSE(container::ByteCursor(std::string(9, '\xff') + '\x02', 0).varint(&v));
  EXPECT_FALSE(container::ByteCursor(std::string("\x80", 1), 0).varint(&v));
  for (std::int64_t s :
       {std::int64_t{0}, std::int64_t{-1}, std::int64_t{1},
        std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max()}) {
    EXPECT_EQ(container::unzigzag(container::zigzag(s)), s);
  }
  EXPECT_EQ(container::zigzag(-1), 1u);
  EXPECT_EQ(container::zigzag(1), 2u);
}

TEST(Framing, FloatsMustBeFiniteAndF24IsTheTopOfAnF32) {
  std::string bytes;
  container::put_f64(bytes, 2.5);
  container::put_f64(bytes, std::numeric_limits<double>::quiet_NaN());
  const float f = 1.5f;
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, 4);
  for (int k = 1; k < 4; ++k) bytes.push_back(static_cast<char>((bits >> (8 * k)) & 0xff));
  const float inf = std::numeric_limits<float>::infinity();
  bytes.append(reinterpret_cast<const char*>(&inf), 4);
  container::ByteCursor cursor(bytes, 0);
  double v = 0;
  EXPECT_TRUE(cursor.f64(&v));
  EXPECT_EQ(v, 2.5);
  EXPECT_FALSE(cursor.f64(&v));
  EXPECT_TRUE(cursor.f24(&v));
  EXPECT_EQ(v, 1.5);
  EXPECT_FALSE(cursor.f32(&v));
  std::uint8_t byte = 0;
  EXPECT_FALSE(cursor.u8(&byte));
}

TEST(Framing, PrefixErrorsNameTheByte) {
  const std::string name = "p.erg";
  const FailAt fail(name);
  EXPECT_EQ(message_of(container::read_prefix("ER", fail)),
            "p.erg: truncated: no .erg magic (byte 0)");
  EXPECT_EQ(message_of(container::read_prefix("ERGX\x02", fail)),
            "p.erg: not an .erg file (bad magic) (byte 0)");
  EXPECT_EQ(message_of(container::read_prefix("ERG\x1a", fail)),
            "p.erg: truncated: no version (byte 4)");
  EXPECT_EQ(message_of(container::read_prefix(std::string("ERG\x1a\x00", 5), fail)),
            "p.erg: unsupported version 0 (this reader accepts 1 to 5) (byte 4)");
  EXPECT_EQ(message_of(container::read_prefix("ERG\x1a\x06", fail)),
            "p.erg: unsupported version 6 (this reader accepts 1 to 5) (byte 4)");
  for (int version : {1, 2, 3, 4, 5}) {
    const auto read =
        container::read_prefix(std::string("ERG\x1a") + static_cast<char>(version), fail);
    ASSERT_TRUE(read.has_value());
    EXPECT_EQ(*read, version);
  }
}

//! A file of `version` with the three payloads, correctly framed.
std::string framed(int version, const std::string& header, const std::string& contours,
                   const std::string& graph) {
  std::string out = std::string(container::kErgMagic, 4) + static_cast<char>(version);
  const char tags[3] = {'H', 'C', 'G'};
  const std::string* payloads[3] = {&header, &contours, &graph};
  for (int k = 0; k < 3; ++k) {
    if (version == 2) {
      container::put_section(out, *payloads[k]);
      continue;
    }
    std::string section(1, tags[k]);
    container::put_varint(section, payloads[k]->size());
    section += *payloads[k];
    const std::uint32_t crc = container::crc_of(section);
    out += section;
    out.append(reinterpret_cast<const char*>(&crc), 4);
  }
  return out;
}

TEST(Framing, SectionsSplitWithTheirOffsetsAndSizes) {
  const std::string name = "s.erg";
  const FailAt fail(name);
  for (int version : {1, 2}) {
    const std::size_t tag = version == 1 ? 1 : 0;
    const std::string bytes = framed(version, "hh", std::string(200, 'c'), "g");
    const auto sections = container::read_sections(bytes, version, fail);
    ASSERT_TRUE(sections.has_value()) << message_of(sections);
    EXPECT_EQ(sections->header.payload, "hh");
    EXPECT_EQ(sections->header.offset, 5 + tag + 1);
    EXPECT_EQ(sections->contours.payload, std::string(200, 'c'));
    // 200 takes a two-byte length.
    EXPECT_EQ(sections->contours.offset, 5 + tag + 1 + 2 + 4 + tag + 2);
    EXPECT_EQ(sections->graph.payload, "g");
    ASSERT_EQ(sections->sizes.size(), 3u);
    EXPECT_EQ(sections->sizes[0].name, "header");
    EXPECT_EQ(sections->sizes[1].name, "contours");
    EXPECT_EQ(sections->sizes[2].name, "graph");
    EXPECT_EQ(sections->sizes[0].bytes + sections->sizes[1].bytes + sections->sizes[2].bytes,
              bytes.size() - container::kPrefixBytes);
    EXPECT_EQ(sections->sizes[1].bytes, tag + 2 + 200 + 4);
  }
}

TEST(Framing, EveryFramingErrorNamesItsByte) {
  const std::string name = "f.erg";
  const FailAt fail(name);
  // v2: header at 5 (length 2, payload 6..7, CRC 8..11), contours at 12.
  const std::string v2 = framed(2, "hh", "ccc", "g");
  std::string flipped = v2;
  flipped[7] ^= 1;
  EXPECT_EQ(message_of(container::read_sections(flipped, 2, fail)),
            "f.erg: checksum mismatch in the header section (byte 8)");
  flipped = v2;
  flipped[10] ^= 1;  // the CRC itself
  EXPECT_EQ(message_of(container::read_sections(flipped, 2, fail)),
            "f.erg: checksum mismatch in the header section (byte 8)");
  EXPECT_EQ(
      message_of(container::read_sections(v2 + "x", 2, fail)),
      "f.erg: trailing bytes after the last section (byte " + std::to_string(v2.size()) + ")");
  EXPECT_EQ(message_of(container::read_sections(v2.substr(0, 12), 2, fail)),
            "f.erg: truncated: missing the contours section (byte 12)");
  EXPECT_EQ(message_of(container::read_sections(v2.substr(0, 14), 2, fail)),
            "f.erg: truncated contours section (byte 12)");
  std::string long_length = v2.substr(0, 5) + "\x80";  // a length varint that never ends
  EXPECT_EQ(message_of(container::read_sections(long_length, 2, fail)),
            "f.erg: truncated or bad section length (byte 5)");
  // v1 leads each section with its tag, in the fixed order.
  const std::string v1 = framed(1, "hh", "ccc", "g");
  std::string wrong_tag = v1;
  wrong_tag[13] = 'G';  // the contours section, after H, length, payload, CRC
  EXPECT_EQ(message_of(container::read_sections(wrong_tag, 1, fail)),
            "f.erg: expected the contours section (byte 13)");
  EXPECT_EQ(message_of(container::read_sections(v1.substr(0, 6), 1, fail)),
            "f.erg: truncated or bad section length (byte 6)");
  // The same bytes read as the other version fail.
  EXPECT_FALSE(container::read_sections(v1, 2, fail).has_value());
  EXPECT_FALSE(container::read_sections(v2, 1, fail).has_value());
}

// ---------------------------------------------------------------------------
// Header section.

//! The header payload of `s` as the writer makes it, then read back.
Expected<container::Header> header_round_trip(const Sketch& s, bool draco, Sketch* back) {
  const QuantizationGrid grid(s.original.bounding_box, s.direction, s.bits);
  const auto levels = container::quantized_levels(s.levels, grid);
  std::vector<container::point_prediction::QuantizedContour> quantized;
  const Sketch snapped = container::snap_to_grid(s, grid, levels, &quantized);
  const std::string payload = container::write_header(snapped, levels, draco, 4);
  const std::string name = "h.erg";
  return container::read_header_v4(Section{payload, 6}, FailAt(name), back);
}

TEST(HeaderSection, Version4RoundTripsEveryBoxDirectionLevelFormAndChunkRecord) {
  Sketch base;
  base.original.vertices = 100;
  base.original.euler = 0;
  base.original.faces = 200;
  base.original.genus_per_component = {1};
  base.original.bounding_box.min = {-1, -2, -3};
  base.original.bounding_box.max = {1, 2, 3};
  base.direction = {0, 0, -1};
  for (int k = 0; k < 9; ++k) base.levels.push_back(-2.5 + 5.0 * (k + 0.5) / 9);

  std::vector<std::pair<std::string, Sketch>> variants;
  variants.push_back({"f24 box, gap-coded levels", base});
  Sketch s = base;
  s.original.bounding_box.max.x = 1.1f;  // an f32 with a low byte
  variants.push_back({"f32 box", s});
  s = base;
  s.original.bounding_box.max.x = 1.1;  // not a float
  variants.push_back({"f64 box", s});
  s = base;
  s.direction = Vec3{0.6, 0, 0.8};
  variants.push_back({"explicit direction", s});
  s = base;
  s.direction = octahedral_direction({12345, 54321});
  variants.push_back({"octahedral direction", s});
  s = base;
  s.error = {0.02, 0.01234, 0.00321};
  variants.push_back({"error record", s});
  s = base;
  // Three chunks (the header counts them from the contours' tags) with the
  // distances of the two prefixes before the whole.
  for (std::uint32_t chunk : {0u, 1u, 2u}) {
    s.contours.push_back({0, {{0, 0}, {1, 0}, {0, 1}}, chunk});
  }
  s.error = {0.02, 0.01234, 0.00321};
  s.prefix_errors = {{0.09, 0.02}, {0.03, 0.008}};
  variants.push_back({"chunk record", s});
  s = base;
  s.levels = {-1.0, -1.0 + 1e-12, 0.5};  // too close for the level grid
  variants.push_back({"f64 levels", s});
  s = base;
  s.levels.clear();
  variants.push_back({"no levels", s});
  s = base;
  s.original.faces = 7;  // not a closed mesh's count
  s.original.euler = -4;
  s.original.genus_per_component = {0, 3, 0};
  s.bits = 24;
  variants.push_back({"other statistics", s});
  for (const auto& [what, sketch] : variants) {
    for (bool draco : {false, true}) {
      Sketch back;
      const auto header = header_round_trip(sketch, draco, &back);
      ASSERT_TRUE(header.has_value()) << what << ": " << message_of(header);
      EXPECT_EQ(header->draco_points, draco) << what;
      EXPECT_EQ(back.bits, sketch.bits) << what;
      EXPECT_EQ(back.original.vertices, sketch.original.vertices) << what;
      EXPECT_EQ(back.original.faces, sketch.original.faces) << what;
      EXPECT_EQ(back.original.euler, sketch.original.euler) << what;
      EXPECT_EQ(back.original.genus_per_component, sketch.original.genus_per_component) << what;
      EXPECT_EQ(back.original.bounding_box.min, sketch.original.bounding_box.min) << what;
      EXPECT_EQ(back.original.bounding_box.max, sketch.original.bounding_box.max) << what;
      EXPECT_EQ(back.direction, sketch.direction) << what;
      EXPECT_EQ(back.error.max_error, sketch.error.max_error) << what;
      EXPECT_EQ(back.error.hausdorff_rel, sketch.error.hausdorff_rel) << what;
      EXPECT_EQ(back.error.mean_rel, sketch.error.mean_rel) << what;
      EXPECT_EQ(header->chunks, std::max<std::size_t>(1, sketch.contours.size())) << what;
      ASSERT_EQ(back.prefix_errors.size(), sketch.prefix_errors.size()) << what;
      for (std::size_t k = 0; k < back.prefix_errors.size(); ++k) {
        EXPECT_EQ(back.prefix_errors[k].hausdorff_rel, sketch.prefix_errors[k].hausdorff_rel);
        EXPECT_EQ(back.prefix_errors[k].mean_rel, sketch.prefix_errors[k].mean_rel);
      }
      ASSERT_EQ(back.levels.size(), sketch.levels.size()) << what;
      for (std::size_t i = 0; i < back.levels.size(); ++i) {
        EXPECT_NEAR(back.levels[i], sketch.levels[i], 1e-6) << what;
      }
    }
  }
}

TEST(HeaderSection, ErrorsNameTheField) {
  const std::string name = "h.erg";
  const FailAt fail(name);
  Sketch sketch;
  sketch.original.bounding_box.min = {0, 0, 0};
  sketch.original.bounding_box.max = {1, 1, 1};
  sketch.levels = {0.25, 0.5, 0.75};
  const QuantizationGrid grid(sketch.original.bounding_box, sketch.direction, sketch.bits);
  const std::string v3 =
      container::write_header(sketch, container::quantized_levels(sketch.levels, grid), false, 3);
  // Version 2 is version 3 without the error record (here its empty target).
  std::string good = v3;
  good.erase(2, 1);
  const auto read_v3 = [&](const std::string& payload) {
    Sketch s;
    return message_of(container::read_header_v3(Section{payload, 10}, fail, &s));
  };
  EXPECT_EQ(read_v3(v3), "ok");
  std::string q = v3.substr(0, 2) + '\x7f';  // a target but no measured values
  EXPECT_EQ(read_v3(q), "h.erg: bad measured error (byte 13)");
  q = v3.substr(0, 25);  // up to the end of the box
  q[0] |= 7 << 5;        // direction code 7: four bytes of octahedral code
  EXPECT_EQ(read_v3(q), "h.erg: bad direction (byte 35)");
  // Version 4 is version 3 with the chunk count after the error record.
  const std::string v4 =
      container::write_header(sketch, container::quantized_levels(sketch.levels, grid), false, 4);
  EXPECT_EQ(v4.substr(0, 3) + v4.substr(4), v3);
  const auto read_v4 = [&](const std::string& payload) {
    Sketch s;
    return message_of(container::read_header_v4(Section{payload, 10}, fail, &s));
  };
  EXPECT_EQ(read_v4(v4), "ok");
  q = v4;
  q[3] = 0;  // no chunk
  EXPECT_EQ(read_v4(q), "h.erg: bad chunk count (byte 14)");
  q = v4.substr(0, 3);
  container::put_varint(q, (std::uint64_t{1} << 24) + 1);
  EXPECT_EQ(read_v4(q + v4.substr(4)), "h.erg: bad chunk count (byte 17)");
  const auto read_v2 = [&](const std::string& payload) {
    Sketch s;
    return message_of(container::read_header_v2(Section{payload, 10}, fail, &s));
  };
  const auto read_v1 = [&](const std::string& payload) {
    Sketch s;
    return message_of(container::read_header_v1(Section{payload, 10}, fail, &s));
  };
  EXPECT_EQ(read_v2(good), "ok");
  EXPECT_EQ(read_v2(good.substr(0, 1)), "h.erg: truncated header (byte 11)");
  std::string p = good;
  p[0] |= 2 | 4;  // f64 and f24 box at once
  EXPECT_EQ(read_v2(p), "h.erg: unknown flags (byte 10)");
  p = good;
  p[1] = 3;
  EXPECT_EQ(read_v2(p), "h.erg: quantization bits out of range (byte 11)");
  p = good;
  p[1] = 25;
  EXPECT_EQ(read_v2(p), "h.erg: quantization bits out of range (byte 11)");
  p = good;
  p[0] |= 7 << 5;  // direction code 7
  // After flags, bits, three statistics, no components and an f24 box.
  EXPECT_EQ(read_v2(p), "h.erg: bad direction (byte 34)");
  p = good;
  p[0] |= 3 << 3;  // level mode 3
  EXPECT_EQ(read_v2(p), "h.erg: bad level count (byte 35)");
  Sketch no_levels = sketch;
  no_levels.levels.clear();
  EXPECT_EQ(read_v3(container::write_header(no_levels, {}, false, 3) + '\0'),
            "h.erg: unexpected bytes in the header (byte 36)");
  // v1 has no flags but Draco's, and stores the direction and level mode
  // in bytes of their own.
  EXPECT_EQ(read_v1(good), "h.erg: unknown flags (byte 10)");
  std::string v1("\x01\x0c", 2);  // Draco, 12 bits
  container::put_varint(v1, 10);  // vertices
  container::put_varint(v1, 16);  // faces
  container::put_varint(v1, container::zigzag(2));
  container::put_varint(v1, 1);  // one component
  container::put_varint(v1, 0);  // of genus 0
  for (double v : {0.0, 0.0, 0.0, 1.0, 1.0, 1.0}) container::put_f64(v1, v);
  v1.push_back(2);  // +z
  container::put_varint(v1, 2);
  v1.push_back(1);  // f64 levels
  container::put_f64(v1, 0.25);
  container::put_f64(v1, 0.75);
  Sketch s;
  const auto header = container::read_header_v1(Section{v1, 10}, fail, &s);
  ASSERT_TRUE(header.has_value()) << message_of(header);
  EXPECT_TRUE(header->draco_points);
  EXPECT_EQ(s.original.faces, 16u);
  EXPECT_EQ(s.original.euler, 2);
  EXPECT_EQ(s.direction, (Vec3{0, 0, 1}));
  EXPECT_EQ(s.levels, (std::vector<double>{0.25, 0.75}));
  std::string descending = v1.substr(0, v1.size() - 8);
  container::put_f64(descending, 0.125);
  EXPECT_EQ(read_v1(descending),
            "h.erg: levels not ascending (byte " + std::to_string(10 + descending.size()) + ")");
  std::string bad_direction = v1;
  bad_direction[2 + 3 + 2 + 48] = 7;
  EXPECT_EQ(read_v1(bad_direction), "h.erg: bad direction (byte 66)");
}

// ---------------------------------------------------------------------------
// Contour and graph sections.

//! A sketch's sections as the writer makes them, read back by the
//! version 2 readers one by one.
struct SectionRoundTrip {
  Sketch snapped;
  std::vector<container::point_prediction::QuantizedContour> quantized;
  Expected<container::ContourPayload> contour_payload = internal_error("unset");
  Expected<container::DecodedContours> contours = internal_error("unset");
  Sketch read;
  Status graph;
};

SectionRoundTrip round_trip_sections(const Sketch& input, bool draco) {
  SectionRoundTrip t;
  const QuantizationGrid grid(input.original.bounding_box, input.direction, input.bits);
  const auto levels = container::quantized_levels(input.levels, grid);
  t.snapped = container::snap_to_grid(input, grid, levels, &t.quantized);
  t.contour_payload = container::write_contours(t.quantized, grid, input.bits, draco);
  if (!t.contour_payload) return t;
  const std::string name = "r.erg";
  const FailAt fail(name);
  t.read = t.snapped;
  t.read.contours.clear();
  t.read.nodes.clear();
  t.read.arcs.clear();
  t.contours = container::read_contours_v2(Section{t.contour_payload->bytes, 50}, t.read,
                                           container::Header{draco}, fail);
  if (!t.contours) return t;
  t.read.contours = t.contours->contours;
  const std::string graph = container::write_graph(t.snapped, grid, t.quantized);
  t.graph = container::read_graph_v2(Section{graph, 500}, t.contours->grid_values, fail, &t.read);
  return t;
}

TEST(ContourSection, Version2RoundTripsExactlyRangeCodedAndDraco) {
  const Sketch sketch = sketch_of(test::make_torus(1.0, 0.35, 48, 24), 12, 2);
  for (bool draco : {false, true}) {
    const SectionRoundTrip t = round_trip_sections(sketch, draco);
    ASSERT_TRUE(t.contour_payload.has_value()) << message_of(t.contour_payload);
    ASSERT_TRUE(t.contours.has_value()) << message_of(t.contours);
    const container::DecodedContours& c = *t.contours;
    ASSERT_EQ(c.contours.size(), t.quantized.size());
    std::size_t points = 0;
    for (std::size_t k = 0; k < t.quantized.size(); ++k) {
      EXPECT_EQ(c.grid_values[k], t.quantized[k].xy) << k;
      EXPECT_EQ(c.contours[k].level, t.snapped.contours[k].level) << k;
      EXPECT_EQ(c.contours[k].points, t.snapped.contours[k].points) << k;
      points += t.quantized[k].xy.size() / 2;
    }
    EXPECT_EQ(c.points, points);
    EXPECT_EQ(c.point_stream_bytes, t.contour_payload->point_stream_bytes);
    EXPECT_GT(c.point_stream_bytes, 0u);
    EXPECT_LT(c.point_stream_bytes, t.contour_payload->bytes.size());
  }
}

TEST(ContourSection, CountsBeyondTheStreamAreAbsurd) {
  const std::string name = "c.erg";
  const FailAt fail(name);
  Sketch header;
  header.original.bounding_box.max = {1, 1, 1};
  header.levels = {0.5};
  std::string payload;
  container::put_varint(payload, 1000);  // contours
  container::put_varint(payload, 3000);  // points
  payload += std::string(4, '\0');
  for (auto read : {container::read_contours_v1, container::read_contours_v2}) {
    EXPECT_EQ(message_of(read(Section{payload, 30}, header, container::Header{}, fail)),
              "c.erg: absurd contour or point count (byte 30)");
  }
  // A v1 section whose meta stream is empty: its first value is missing.
  std::string v1;
  container::put_varint(v1, 1);  // contours
  container::put_varint(v1, 4);  // points
  container::put_varint(v1, 0);  // meta stream length
  EXPECT_EQ(
      message_of(container::read_contours_v1(Section{v1, 30}, header, container::Header{}, fail)),
      "c.erg: truncated contour stream (byte 33)");
}

TEST(GraphSection, Version2RoundTripsImpliedAndExplicitArcs) {
  const Sketch sketch = sketch_of(test::make_genus_chain(3), 16);
  ASSERT_GE(sketch.arcs.size(), 3u);
  Sketch reordered = sketch;
  std::reverse(reordered.arcs.begin(), reordered.arcs.end());
  for (const Sketch* s : std::array<const Sketch*, 2>{&sketch, &reordered}) {
    const SectionRoundTrip t = round_trip_sections(*s, false);
    ASSERT_TRUE(t.contours.has_value()) << message_of(t.contours);
    ASSERT_TRUE(t.graph.is_ok()) << t.graph.message();
    expect_same_sketch(t.read, t.snapped, s == &sketch ? "implied" : "explicit");
  }
}

TEST(GraphSection, CountsBeyondTheStreamAreAbsurd) {
  const std::string name = "g.erg";
  const FailAt fail(name);
  Sketch sketch;
  sketch.original.bounding_box.max = {1, 1, 1};
  std::string payload;
  container::put_varint(payload, 65);  // nodes, for a stream of 0 bytes
  container::put_varint(payload, 0);
  for (auto read : {container::read_graph_v1, container::read_graph_v2}) {
    Sketch s = sketch;
    EXPECT_EQ(message_of(read(Section{payload, 40}, {}, fail, &s)),
              "g.erg: absurd node or arc count (byte 40)");
  }
  // v2's implied arcs allow more arcs per byte than v1's explicit ones.
  payload.clear();
  container::put_varint(payload, 0);
  container::put_varint(payload, 100);
  Sketch v1 = sketch, v2 = sketch;
  EXPECT_EQ(message_of(container::read_graph_v1(Section{payload, 40}, {}, fail, &v1)),
            "g.erg: absurd node or arc count (byte 40)");
  EXPECT_NE(message_of(container::read_graph_v2(Section{payload, 40}, {}, fail, &v2)),
            "g.erg: absurd node or arc count (byte 40)");
}

// Each version's section readers, called one by one on a golden file,
// give what decode_sketch gives.
TEST(SectionReaders, EachVersionsReadersRebuildTheGoldenSketches) {
  using HeaderReader = Expected<container::Header> (*)(const Section&, const FailAt&, Sketch*);
  using ContourReader = Expected<container::DecodedContours> (*)(
      const Section&, const Sketch&, const container::Header&, const FailAt&);
  using GraphReader = Status (*)(const Section&, const std::vector<std::vector<std::int32_t>>&,
                                 const FailAt&, Sketch*);
  const HeaderReader headers[5] = {container::read_header_v1, container::read_header_v2,
                                   container::read_header_v3, container::read_header_v4,
                                   container::read_header_v4};
  // Versions 3 and 4 changed the header, and 4 added chunks after the graph;
  // 5 has 4's layout.
  const ContourReader contours[5] = {container::read_contours_v1, container::read_contours_v2,
                                     container::read_contours_v2, container::read_contours_v2,
                                     container::read_contours_v2};
  const GraphReader graphs[5] = {container::read_graph_v1, container::read_graph_v2,
                                 container::read_graph_v2, container::read_graph_v2,
                                 container::read_graph_v2};
  static_assert(std::size(headers) == container::kErgVersion);
  for (const char* file : kGoldenFiles) {
    const std::string bytes = golden(file);
    const std::string name = file;
    const FailAt fail(name);
    const auto version = container::read_prefix(bytes, fail);
    ASSERT_TRUE(version.has_value()) << file;
    const auto sections = container::read_sections(bytes, *version, fail);
    ASSERT_TRUE(sections.has_value()) << file;
    const int v = *version - 1;
    Sketch s;
    const auto header = headers[v](sections->header, fail, &s);
    ASSERT_TRUE(header.has_value()) << file << ": " << message_of(header);
    const auto c = contours[v](sections->contours, s, *header, fail);
    ASSERT_TRUE(c.has_value()) << file << ": " << message_of(c);
    s.contours = c->contours;
    ASSERT_TRUE(graphs[v](sections->graph, c->grid_values, fail, &s).is_ok()) << file;
    // The three sections are chunk 0: what a budget at the graph's end reads,
    // with the distances of that prefix.
    if (header->chunks > 1 && s.error.max_error > 0) {
      s.error.hausdorff_rel = s.prefix_errors[0].hausdorff_rel;
      s.error.mean_rel = s.prefix_errors[0].mean_rel;
      s.prefix_errors.clear();
    }
    const std::size_t chunk0 = sections->graph.offset + sections->graph.payload.size() + 4;
    const auto decoded = container::decode_sketch(bytes, file, nullptr, chunk0);
    ASSERT_TRUE(decoded.has_value()) << file;
    expect_same_sketch(s, *decoded, file);
  }
}

// ---------------------------------------------------------------------------
// The whole container.

TEST(Container, RoundTripIsOnTheGridAndByteExact) {
  const Sketch sketch = sketch_of(test::make_torus(1.0, 0.35, 48, 24), 12, 2);
  for (bool draco : {false, true}) {
    ContainerInfo info;
    auto bytes = container::encode_sketch(sketch, draco, &info);
    ASSERT_TRUE(bytes.has_value()) << bytes.status().message();
    EXPECT_EQ(info.total_bytes, bytes->size());
    std::size_t sum = 5;
    for (const auto& s : info.sections) sum += s.bytes;
    EXPECT_EQ(sum, bytes->size());
    ContainerInfo read_info;
    auto decoded = container::decode_sketch(*bytes, "t.erg", &read_info);
    ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
    EXPECT_EQ(read_info.version, info.version);
    EXPECT_EQ(read_info.draco, draco);
    EXPECT_EQ(read_info.points, info.points);
    ASSERT_EQ(read_info.sections.size(), info.sections.size());
    for (std::size_t k = 0; k < info.sections.size(); ++k) {
      EXPECT_EQ(read_info.sections[k].name, info.sections[k].name);
      EXPECT_EQ(read_info.sections[k].bytes, info.sections[k].bytes);
    }
    const Sketch& d = *decoded;
    ASSERT_EQ(d.contours.size(), sketch.contours.size());
    ASSERT_EQ(d.nodes.size(), sketch.nodes.size());
    ASSERT_EQ(d.arcs.size(), sketch.arcs.size());
    EXPECT_EQ(d.original.genus_per_component, sketch.original.genus_per_component);
    EXPECT_EQ(d.original.euler, sketch.original.euler);
    EXPECT_EQ(d.original.vertices, sketch.original.vertices);
    const double step = sketch.original.bounding_box.diagonal() / 4095;
    for (std::size_t c = 0; c < d.contours.size(); ++c) {
      EXPECT_EQ(d.contours[c].level, sketch.contours[c].level);
      ASSERT_EQ(d.contours[c].points.size(), sketch.contours[c].points.size());
      for (std::size_t i = 0; i < d.contours[c].points.size(); ++i) {
        EXPECT_NEAR(d.contours[c].points[i][0], sketch.contours[c].points[i][0], 0.51 * step);
        EXPECT_NEAR(d.contours[c].points[i][1], sketch.contours[c].points[i][1], 0.51 * step);
      }
    }
    for (std::size_t n = 0; n < d.nodes.size(); ++n) {
      EXPECT_EQ(d.nodes[n].type, sketch.nodes[n].type);
      EXPECT_EQ(d.nodes[n].contours, sketch.nodes[n].contours);
      EXPECT_LT(norm(d.nodes[n].representative - sketch.nodes[n].representative), step);
    }
    for (std::size_t a = 0; a < d.arcs.size(); ++a) {
      EXPECT_EQ(d.arcs[a].lower_node, sketch.arcs[a].lower_node);
      EXPECT_EQ(d.arcs[a].upper_node, sketch.arcs[a].upper_node);
      EXPECT_EQ(d.arcs[a].contours, sketch.arcs[a].contours);
    }
    for (std::size_t i = 0; i < d.levels.size(); ++i) {
      EXPECT_NEAR(d.levels[i], sketch.levels[i], 1e-6);
    }
    auto again = container::encode_sketch(d, draco);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(*again, *bytes) << "draco " << draco;
  }
}

TEST(Container, CoarseSubGridContoursCostFewerBytesAndRoundTripExactly) {
  const Mesh torus = test::make_torus(1.0, 0.35, 48, 24);
  auto prepared = erg::prepare_mesh(torus);
  ASSERT_TRUE(prepared.has_value());
  GraphSettings erg_options;
  erg_options.slices = 12;
  auto graph = erg::build_erg(*prepared, erg_options);
  ASSERT_TRUE(graph.has_value());
  std::size_t sizes[2] = {};
  for (int coarse = 0; coarse < 2; ++coarse) {
    EncodeSettings encode;
    encode.grid_fraction = coarse ? 1.0 : 0.0;
    encoder::SketchReport report;
    const Sketch sketch = encoder::encode_graph(*graph, prepared->topology, encode, &report);
    EXPECT_EQ(report.grid_shift > 0, coarse == 1);
    auto bytes = container::encode_sketch(sketch, {});
    ASSERT_TRUE(bytes.has_value());
    sizes[coarse] = bytes->size();
    auto decoded = container::decode_sketch(*bytes, "t.erg");
    ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
    ASSERT_EQ(decoded->contours.size(), sketch.contours.size());
    const double step = sketch.original.bounding_box.diagonal() / 4095;
    for (std::size_t c = 0; c < sketch.contours.size(); ++c) {
      ASSERT_EQ(decoded->contours[c].points.size(), sketch.contours[c].points.size());
      for (std::size_t i = 0; i < sketch.contours[c].points.size(); ++i) {
        EXPECT_NEAR(decoded->contours[c].points[i][0], sketch.contours[c].points[i][0],
                    1e-9 * step);
        EXPECT_NEAR(decoded->contours[c].points[i][1], sketch.contours[c].points[i][1],
                    1e-9 * step);
      }
    }
    auto again = container::encode_sketch(*decoded, {});
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(*again, *bytes);
  }
  EXPECT_LT(sizes[1], sizes[0]);
}

TEST(Container, IrregularAndSparseLevelsRoundTrip) {
  Sketch sketch = sketch_of(test::make_torus(1.0, 0.35, 48, 24), 12, 2);
  ASSERT_GE(sketch.levels.size(), 4u);
  // Gaps of 1, 2, 4, ... times a spacing, plus an irregular nudge.
  const double lo = sketch.levels.front(), hi = sketch.levels.back();
  const std::size_t n = sketch.levels.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i * i) / static_cast<double>((n - 1) * (n - 1));
    sketch.levels[i] = lo + (hi - lo) * t + (i == 2 ? 1e-4 : 0.0);
  }
  auto bytes = container::encode_sketch(sketch, {});
  ASSERT_TRUE(bytes.has_value());
  auto decoded = container::decode_sketch(*bytes, "t.erg");
  ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
  ASSERT_EQ(decoded->levels.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(decoded->levels[i], sketch.levels[i], 1e-6);
  auto again = container::encode_sketch(*decoded, {});
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(*again, *bytes);
}

TEST(Container, MoreBitsMeanFinerPointsAndMoreBytes) {
  Sketch sketch = sketch_of(test::make_sphere(), 8);
  std::size_t previous = 0;
  for (int bits : {6, 10, 14, 18}) {
    sketch.bits = bits;
    auto bytes = container::encode_sketch(sketch);
    ASSERT_TRUE(bytes.has_value());
    EXPECT_GT(bytes->size(), previous);
    previous = bytes->size();
  }
  // The library names no command-line flag: the CLI adds its own.
  for (int bits : {3, 25, 30}) {
    sketch.bits = bits;
    const auto refused = container::encode_sketch(sketch);
    ASSERT_FALSE(refused.has_value());
    EXPECT_EQ(refused.status().code(), StatusCode::kUsage);
    EXPECT_EQ(refused.status().message(), "quantization bits must be between 4 and 24");
  }
}

// The arcs of a graph-built sketch follow from its nodes and are not stored;
// arcs in any other order are stored one by one and still round-trip.
TEST(Container, ArcsInAnotherOrderAreStoredExplicitlyAndRoundTrip) {
  const Sketch sketch = sketch_of(test::make_genus_chain(3), 16);
  ASSERT_GE(sketch.arcs.size(), 3u);
  Sketch reordered = sketch;
  std::reverse(reordered.arcs.begin(), reordered.arcs.end());
  std::size_t sizes[2] = {};
  for (const Sketch* s : std::array<const Sketch*, 2>{&sketch, &reordered}) {
    auto bytes = container::encode_sketch(*s, {});
    ASSERT_TRUE(bytes.has_value());
    sizes[s == &reordered] = bytes->size();
    auto decoded = container::decode_sketch(*bytes, "a.erg");
    ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
    ASSERT_EQ(decoded->arcs.size(), s->arcs.size());
    for (std::size_t k = 0; k < s->arcs.size(); ++k) {
      EXPECT_EQ(decoded->arcs[k].lower_node, s->arcs[k].lower_node) << k;
      EXPECT_EQ(decoded->arcs[k].upper_node, s->arcs[k].upper_node) << k;
      EXPECT_EQ(decoded->arcs[k].contours, s->arcs[k].contours) << k;
    }
    auto again = container::encode_sketch(*decoded, {});
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(*again, *bytes);
  }
  EXPECT_LT(sizes[0], sizes[1]);
}

TEST(Container, InvalidSketchIsRefusedByTheWriter) {
  Sketch sketch = sketch_of(test::make_sphere(), 4);
  Sketch broken = sketch;
  broken.nodes[0].contours.push_back(999);
  EXPECT_EQ(container::encode_sketch(broken, {}).status().code(), StatusCode::kInternal);
  broken = sketch;
  broken.contours[0].points.resize(2);
  EXPECT_EQ(container::encode_sketch(broken, {}).status().code(), StatusCode::kInternal);
  broken = sketch;
  broken.levels[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(container::encode_sketch(broken, {}).status().code(), StatusCode::kInternal);
  broken = sketch;
  broken.direction = {0, 0, 2};
  EXPECT_EQ(container::encode_sketch(broken, {}).status().code(), StatusCode::kInternal);
}

TEST(GridSnap, LevelsTooCloseForTheLevelGridStayF64) {
  BoundingBox box;
  box.min = {0, 0, 0};
  box.max = {1, 1, 1};
  const QuantizationGrid grid(box, {0, 0, 1}, 12);
  const auto spaced = container::quantized_levels({0.25, 0.5, 0.75}, grid);
  ASSERT_EQ(spaced.size(), 3u);
  EXPECT_LT(spaced[0], spaced[1]);
  EXPECT_LT(spaced[1], spaced[2]);
  EXPECT_TRUE(container::quantized_levels({0.5, 0.5 + 1e-12}, grid).empty());
  EXPECT_TRUE(container::quantized_levels({-5.0}, grid).empty());  // off the box
}

// ---------------------------------------------------------------------------
// Golden files.

struct Golden {
  const char* file;
  std::size_t nodes, arcs;
  std::int64_t genus;
  bool draco;
};

//! Decodes a golden file and checks what it pins: version, counts, and the
//! graph invariants (one component in each file).
Sketch decode_golden(const Golden& g, int version, std::string* bytes, ContainerInfo* info) {
  const std::string path = std::string(ERGC_TEST_DATA) + "/" + g.file;
  *bytes = read_bytes(path);
  auto sketch = container::decode_sketch(*bytes, path, info);
  EXPECT_TRUE(sketch.has_value()) << sketch.status().message();
  if (!sketch) return {};
  EXPECT_EQ(info->version, version) << g.file;
  EXPECT_EQ(info->draco, g.draco) << g.file;
  EXPECT_EQ(sketch->nodes.size(), g.nodes) << g.file;
  EXPECT_EQ(sketch->arcs.size(), g.arcs) << g.file;
  EXPECT_EQ(sketch->original.genus(), g.genus) << g.file;
  EXPECT_EQ(static_cast<std::int64_t>(sketch->arcs.size()) -
                static_cast<std::int64_t>(sketch->nodes.size()) + 1,
            g.genus);
  std::int64_t node_sum = 0;
  for (const SketchNode& n : sketch->nodes) {
    node_sum += 2 - static_cast<std::int64_t>(n.contours.size());
  }
  EXPECT_EQ(node_sum, sketch->original.euler) << g.file;
  return *sketch;
}

//! Writes `sketch` (read from an older file) in the current version (4,
//! the same layout, for a sketch decoded by version 4's ring rule) and
//! checks that it decodes to the same sketch and re-encodes to the same
//! bytes; returns those bytes (empty after a failure).
std::string expect_carries_over(const Sketch& sketch, bool draco, const std::string& file) {
  auto current = container::encode_sketch(sketch, draco);
  EXPECT_TRUE(current.has_value()) << file;
  if (!current) return {};
  EXPECT_EQ((*current)[4], sketch.split_rings_at_target ? container::kErgVersion : 4) << file;
  auto back = container::decode_sketch(*current, file);
  EXPECT_TRUE(back.has_value()) << back.status().message();
  if (!back) return {};
  expect_same_sketch(*back, sketch, file);
  EXPECT_EQ(back->split_rings_at_target, sketch.split_rings_at_target) << file;
  auto again = container::encode_sketch(*back, draco);
  EXPECT_TRUE(again.has_value()) << file;
  if (again) {
    EXPECT_EQ(*again, *current) << file;
  }
  return *current;
}

// Version 1 is no longer written, but its files keep decoding, and the
// current writer carries their sketch over without loss (the f64 box flag),
// writing bytes that re-encode exactly.
TEST(GoldenFiles, Version1FilesDecodeAndCarryOverToTheCurrentVersionLosslessly) {
  const Golden goldens[] = {{"sphere_v1.erg", 2, 1, 0, false},
                            {"torus_v1.erg", 4, 4, 1, false},
                            {"fertility_v1.erg", 11, 14, 4, false},
                            {"fertility_draco_v1.erg", 11, 14, 4, true}};
  for (const Golden& g : goldens) {
    std::string bytes;
    ContainerInfo info;
    const Sketch sketch = decode_golden(g, 1, &bytes, &info);
    expect_carries_over(sketch, info.draco, g.file);
  }
}

// Version 2 files carry over to version 4 as version 1 files do: the same
// sketch, no error record, two bytes more (the record's empty target and
// the chunk count, 1).
TEST(GoldenFiles, Version2FilesDecodeAndCarryOverToTheCurrentVersionLosslessly) {
  const Golden goldens[] = {{"sphere_v2.erg", 2, 1, 0, false},
                            {"torus_v2.erg", 4, 4, 1, false},
                            {"fertility_v2.erg", 11, 14, 4, false},
                            {"fertility_draco_v2.erg", 11, 14, 4, true}};
  for (const Golden& g : goldens) {
    std::string bytes;
    ContainerInfo info;
    const Sketch sketch = decode_golden(g, 2, &bytes, &info);
    EXPECT_EQ(sketch.error.max_error, 0) << g.file;
    EXPECT_EQ(expect_carries_over(sketch, info.draco, g.file).size(), bytes.size() + 2) << g.file;
  }
}

// Written by `ergc encode` of version 0.4.0 at its default (--max-error
// 0.02): the error record holds the target and the measured distances. The
// writer still writes version 3 when asked, byte for byte; in the current
// version the sketch is one chunk, one byte more (the chunk count).
TEST(GoldenFiles, Version3FilesDecodeReencodeByteExactlyAndCarryOver) {
  const Golden goldens[] = {{"sphere_v3.erg", 2, 1, 0, false},
                            {"torus_v3.erg", 2, 2, 1, false},
                            {"fertility_v3.erg", 14, 17, 4, false},
                            {"fertility_draco_v3.erg", 14, 17, 4, true}};
  for (const Golden& g : goldens) {
    std::string bytes;
    ContainerInfo info;
    const Sketch sketch = decode_golden(g, 3, &bytes, &info);
    EXPECT_DOUBLE_EQ(sketch.error.max_error, 0.02) << g.file;
    EXPECT_GT(sketch.error.hausdorff_rel, 0) << g.file;
    EXPECT_LE(sketch.error.hausdorff_rel, 0.02) << g.file;
    EXPECT_LT(sketch.error.mean_rel, sketch.error.hausdorff_rel) << g.file;
    auto again = container::encode_sketch(sketch, info.draco, nullptr, 3);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(*again, bytes) << g.file;
    EXPECT_EQ(expect_carries_over(sketch, info.draco, g.file).size(), bytes.size() + 1) << g.file;
  }
}

// Written by `ergc encode` at its default (--max-error 0.02): progressive,
// the critical sections and graph in chunk 0 and a chunk per round of the
// loop after it. Each prefix a budget reads is a sketch of its own that
// re-encodes to a file of that many chunks.
struct ProgressiveGolden {
  Golden golden;
  std::size_t chunks;
};

// Each file decodes, re-encodes to its own bytes (version 4 stays 4), and
// each prefix a budget reads is a sketch of its own that re-encodes to a
// file of that many chunks.
void expect_progressive_goldens(const std::vector<ProgressiveGolden>& goldens, int version) {
  std::size_t chunks = 0;
  for (const ProgressiveGolden& p : goldens) {
    const Golden& g = p.golden;
    std::string bytes;
    ContainerInfo info;
    const Sketch sketch = decode_golden(g, version, &bytes, &info);
    EXPECT_EQ(sketch.split_rings_at_target, version >= 5) << g.file;
    EXPECT_DOUBLE_EQ(sketch.error.max_error, 0.02) << g.file;
    EXPECT_LE(sketch.error.hausdorff_rel, 0.02) << g.file;
    ASSERT_EQ(info.chunks.size(), p.chunks) << g.file;
    EXPECT_EQ(sketch.prefix_errors.size(), p.chunks - 1) << g.file;
    chunks += p.chunks;
    auto again = container::encode_sketch(sketch, info.draco);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(*again, bytes) << g.file;
    for (std::size_t k = 0; k < info.chunks.size(); ++k) {
      const std::string what = std::string(g.file) + " chunks 0.." + std::to_string(k);
      ContainerInfo read;
      auto prefix = container::decode_sketch(bytes, g.file, &read, info.chunks[k].bytes);
      ASSERT_TRUE(prefix.has_value()) << what << ": " << prefix.status().message();
      EXPECT_EQ(read.chunks_read, k + 1) << what;
      EXPECT_EQ(container::chunk_count(*prefix), k + 1) << what;
      EXPECT_EQ(prefix->nodes.size(), g.nodes) << what;
      EXPECT_EQ(prefix->arcs.size(), g.arcs) << what;
      EXPECT_DOUBLE_EQ(prefix->error.hausdorff_rel, info.chunks[k].hausdorff_rel) << what;
      ContainerInfo alone_info;
      auto alone = container::encode_sketch(*prefix, info.draco, &alone_info);
      ASSERT_TRUE(alone.has_value()) << what;
      EXPECT_EQ(alone_info.chunks.size(), k + 1) << what;
      EXPECT_EQ(alone_info.version, version) << what;
      auto back = container::decode_sketch(*alone, what);
      ASSERT_TRUE(back.has_value()) << what << ": " << back.status().message();
      expect_same_sketch(*back, *prefix, what);
    }
  }
  EXPECT_GT(chunks, goldens.size());  // progressive files, not only one chunk each
}

// Written by `ergc encode` at its default (--max-error 0.02): progressive,
// the critical sections and graph in chunk 0 and a chunk per round of the
// loop after it.
TEST(GoldenFiles, Version4FilesDecodeReencodeByteExactlyAndEveryPrefixStandsAlone) {
  expect_progressive_goldens({{{"sphere_v4.erg", 2, 1, 0, false}, 2},
                              {{"torus_v4.erg", 2, 2, 1, false}, 2},
                              {{"fertility_v4.erg", 14, 17, 4, false}, 1},
                              {{"fertility_draco_v4.erg", 14, 17, 4, true}, 2}},
                             4);
}

// Version 5 is version 4's layout; its files are decoded with long ring
// edges split where longer than the error target (Sketch::split_rings_at_target).
TEST(GoldenFiles, Version5FilesDecodeReencodeByteExactlyAndEveryPrefixStandsAlone) {
  expect_progressive_goldens({{{"sphere_v5.erg", 2, 1, 0, false}, 2},
                              {{"torus_v5.erg", 2, 2, 1, false}, 2},
                              {{"fertility_v5.erg", 14, 17, 4, false}, 1},
                              {{"fertility_draco_v5.erg", 14, 17, 4, true}, 2}},
                             5);
}

TEST(ErrorRecord, RoundsTheDistancesUpAndRoundTrips) {
  Sketch sketch = sketch_of(test::make_sphere(), 6);
  sketch.error = {0.02, 0.0183, 0.00412};
  auto bytes = container::encode_sketch(sketch, false);
  ASSERT_TRUE(bytes.has_value());
  auto back = container::decode_sketch(*bytes, "s.erg");
  ASSERT_TRUE(back.has_value()) << back.status().message();
  EXPECT_DOUBLE_EQ(back->error.max_error, 0.02);
  EXPECT_DOUBLE_EQ(back->error.hausdorff_rel, 0.0183);
  EXPECT_DOUBLE_EQ(back->error.mean_rel, 0.00412);
  auto again = container::encode_sketch(*back, false);
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(*again, *bytes);

  // A measured value between two units is stored as the next one up.
  sketch.error = {0.05, 0.0123401, 0.0000001};
  bytes = container::encode_sketch(sketch, false);
  ASSERT_TRUE(bytes.has_value());
  back = container::decode_sketch(*bytes, "s.erg");
  ASSERT_TRUE(back.has_value());
  EXPECT_DOUBLE_EQ(back->error.hausdorff_rel, 0.01235);
  EXPECT_DOUBLE_EQ(back->error.mean_rel, 0.00001);

  // What no encoder measures is not written.
  for (const ErrorRecord& bad : {ErrorRecord{0.02, 0.01, 0.02}, ErrorRecord{1.5, 0.1, 0.01},
                                 ErrorRecord{0, 0.1, 0.01}, ErrorRecord{0.02, std::nan(""), 0}}) {
    sketch.error = bad;
    EXPECT_FALSE(container::encode_sketch(sketch, false).has_value());
  }
}

// ---------------------------------------------------------------------------
// Chunks (version 4).

TEST(Chunks, EveryBudgetReadsTheLongestPrefixOfWholeChunks) {
  const Sketch sketch = chunked_sketch();
  ASSERT_EQ(container::chunk_count(sketch), 4u);
  for (bool draco : {false, true}) {
    SCOPED_TRACE(draco ? "draco" : "range coded");
    ContainerInfo info;
    auto bytes = container::encode_sketch(sketch, draco, &info);
    ASSERT_TRUE(bytes.has_value()) << bytes.status().message();
    ASSERT_EQ(info.chunks.size(), 4u);
    EXPECT_EQ(info.chunks.back().bytes, bytes->size());
    EXPECT_EQ(info.sections.back().name, "chunk 3");
    const std::string name = "c.erg";
    auto whole = container::decode_sketch(*bytes, name);
    ASSERT_TRUE(whole.has_value()) << whole.status().message();
    auto again = container::encode_sketch(*whole, draco);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(*again, *bytes);
    // The file order: chunk by chunk.
    std::vector<std::size_t> per_chunk(4, 0);
    for (std::size_t c = 0; c < whole->contours.size(); ++c) {
      ++per_chunk[whole->contours[c].chunk];
      if (c > 0) {
        EXPECT_GE(whole->contours[c].chunk, whole->contours[c - 1].chunk);
      }
    }
    std::size_t contours = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      contours += per_chunk[k];
      const PrefixError expected =
          k < 3 ? sketch.prefix_errors[k]
                : PrefixError{sketch.error.hausdorff_rel, sketch.error.mean_rel};
      const std::size_t next = k + 1 < 4 ? info.chunks[k + 1].bytes - 1 : bytes->size() + 100;
      for (std::size_t budget : {info.chunks[k].bytes, next}) {
        ContainerInfo read;
        auto prefix = container::decode_sketch(*bytes, name, &read, budget);
        ASSERT_TRUE(prefix.has_value()) << prefix.status().message();
        EXPECT_EQ(read.chunks_read, k + 1);
        EXPECT_EQ(read.bytes_read, info.chunks[k].bytes);
        EXPECT_EQ(read.chunks.size(), 4u);
        ASSERT_EQ(prefix->contours.size(), contours);
        EXPECT_EQ(prefix->prefix_errors.size(), k);
        EXPECT_DOUBLE_EQ(prefix->error.hausdorff_rel, expected.hausdorff_rel);
        EXPECT_DOUBLE_EQ(prefix->error.mean_rel, expected.mean_rel);
        // The whole sketch's arcs without the later chunks' sections.
        ASSERT_EQ(prefix->arcs.size(), whole->arcs.size());
        for (std::size_t a = 0; a < whole->arcs.size(); ++a) {
          std::vector<std::uint32_t> kept = whole->arcs[a].contours;
          std::erase_if(kept, [&](std::uint32_t c) { return c >= contours; });
          EXPECT_EQ(prefix->arcs[a].contours, kept) << "arc " << a;
        }
      }
    }
    auto below = container::decode_sketch(*bytes, name, nullptr, info.chunks[0].bytes - 1);
    ASSERT_FALSE(below.has_value());
    EXPECT_EQ(below.status().code(), StatusCode::kUsage);
    // Cut at a chunk's end, the framing is whole but the header counts more.
    auto cut = container::decode_sketch(bytes->substr(0, info.chunks[1].bytes), name);
    ASSERT_FALSE(cut.has_value());
    EXPECT_EQ(cut.status().code(), StatusCode::kBadInput);
    EXPECT_EQ(cut.status().message(), "c.erg: truncated: 2 of 4 chunks (byte " +
                                          std::to_string(info.chunks[1].bytes) + ")");
    // A chunk repeated: more than the header counts.
    const std::string longer = *bytes + bytes->substr(info.chunks[2].bytes);
    auto more = container::decode_sketch(longer, name);
    ASSERT_FALSE(more.has_value());
    EXPECT_EQ(more.status().message(), "c.erg: more chunks than the header's 4 (byte " +
                                           std::to_string(bytes->size() + 1) + ")");
  }
}

TEST(Chunks, TheWriterRefusesTagsNoReaderCouldPlace) {
  const Sketch sketch = chunked_sketch();
  Sketch s = sketch;
  s.contours[s.nodes[0].contours[0]].chunk = 1;  // a critical section
  EXPECT_EQ(container::encode_sketch(s).status().code(), StatusCode::kInternal);
  s = sketch;
  for (SketchContour& c : s.contours) {
    if (c.chunk == 1) c.chunk = 4;  // chunk 1 empty
  }
  s.prefix_errors.push_back({0.02, 0.01});
  EXPECT_EQ(container::encode_sketch(s).status().code(), StatusCode::kInternal);
  s = sketch;
  s.prefix_errors.pop_back();  // one prefix's distances missing
  EXPECT_EQ(container::encode_sketch(s).status().code(), StatusCode::kInternal);
  s = sketch;
  s.error = {};  // no target: no prefix distances either
  EXPECT_EQ(container::encode_sketch(s).status().code(), StatusCode::kInternal);
  s.prefix_errors.clear();
  EXPECT_TRUE(container::encode_sketch(s).has_value());
  EXPECT_EQ(container::encode_sketch(sketch, false, nullptr, 3).status().code(),
            StatusCode::kUsage);
  EXPECT_EQ(container::encode_sketch(sketch, false, nullptr, 2).status().code(),
            StatusCode::kUsage);
}

// ---------------------------------------------------------------------------
// Untrusted input.

//! Corrupt variants of one valid file per format version: version 1 from its
//! golden file, the current version freshly written in four chunks.
class CorruptInput : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    if (GetParam() == 1) {
      bytes_ = golden("torus_v1.erg");
    } else {
      auto encoded = container::encode_sketch(chunked_sketch(), {});
      ASSERT_TRUE(encoded.has_value());
      bytes_ = *encoded;
    }
    ASSERT_GT(bytes_.size(), 5u);
    ASSERT_EQ(bytes_[4], GetParam());
  }
  std::string bytes_;
};
INSTANTIATE_TEST_SUITE_P(Versions, CorruptInput, ::testing::Values(1, int{container::kErgVersion}));

TEST_P(CorruptInput, EveryTruncationIsBadInput) {
  for (std::size_t n = 0; n < bytes_.size(); ++n) {
    auto decoded = container::decode_sketch(std::string_view(bytes_).substr(0, n), "cut.erg");
    ASSERT_FALSE(decoded.has_value()) << n;
    EXPECT_EQ(decoded.status().code(), StatusCode::kBadInput);
    EXPECT_EQ(decoded.status().message().find('\n'), std::string::npos);
    EXPECT_EQ(decoded.status().message().rfind("cut.erg: ", 0), 0u);
  }
  std::string longer = bytes_ + '\0';
  auto decoded = container::decode_sketch(longer, "long.erg");
  ASSERT_FALSE(decoded.has_value());
  // Version 4: a byte after the last chunk starts a chunk of its own, cut short.
  EXPECT_NE(decoded.status().message().find(GetParam() >= 4 ? "truncated chunk" : "trailing"),
            std::string::npos)
      << decoded.status().message();
}

TEST_P(CorruptInput, RandomBitFlipsAreBadInputQuickly) {
  std::mt19937 random(2026);
  const auto start = std::chrono::steady_clock::now();
  for (int trial = 0; trial < 4000; ++trial) {
    std::string flipped = bytes_;
    const int flips = 1 + static_cast<int>(random() % 3);
    for (int f = 0; f < flips; ++f) {
      flipped[random() % flipped.size()] ^= static_cast<char>(1u << (random() % 8));
    }
    if (flipped == bytes_) continue;
    auto decoded = container::decode_sketch(flipped, "flip.erg");
    ASSERT_FALSE(decoded.has_value()) << trial;
    ASSERT_EQ(decoded.status().code(), StatusCode::kBadInput);
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST_P(CorruptInput, WrongMagicAndFutureVersion) {
  std::string wrong = bytes_;
  wrong[0] = 'X';
  auto decoded = container::decode_sketch(wrong, "m.erg");
  ASSERT_FALSE(decoded.has_value());
  EXPECT_NE(decoded.status().message().find("bad magic"), std::string::npos);
  for (int version : {0, container::kErgVersion + 1}) {
    std::string other = bytes_;
    other[4] = static_cast<char>(version);
    decoded = container::decode_sketch(other, "v.erg");
    ASSERT_FALSE(decoded.has_value());
    EXPECT_EQ(decoded.status().code(), StatusCode::kBadInput);
    EXPECT_EQ(decoded.status().message(), "v.erg: unsupported version " + std::to_string(version) +
                                              " (this reader accepts 1 to " +
                                              std::to_string(container::kErgVersion) +
                                              ") (byte 4)");
  }
}

//! The bytes of one section with a correct CRC, as a crafted file of
//! `version` would have (version 1 leads with the tag).
std::string section(int version, char tag, const std::string& payload) {
  std::string out = version == 1 ? std::string(1, tag) : std::string();
  container::put_varint(out, payload.size());
  out += payload;
  const std::string prefix = std::string(container::kErgMagic, 4) + static_cast<char>(version);
  const std::uint32_t crc = container::crc_of(
      out, tag == 'H' ? container::header_crc_prefix(prefix, version) : std::string_view());
  out.append(reinterpret_cast<const char*>(&crc), 4);
  return out;
}

// A file whose checksums are right but whose counts are absurd must be
// refused before anything is allocated, and quickly.
TEST_P(CorruptInput, AbsurdCountsWithValidChecksumsAreRefused) {
  // Keep the real header section, then forge the contour section.
  const int version = GetParam();
  const auto layout = section_layout(bytes_);
  const std::size_t header_end = layout[0][1] + layout[0][2] + 4;
  const std::string prefix = bytes_.substr(0, header_end);
  // Version 4: the refinement chunks after the graph, as the header counts them.
  const std::string chunks = bytes_.substr(layout[2][1] + layout[2][2] + 4);
  for (std::uint64_t points : {std::uint64_t{1} << 29, std::uint64_t{1} << 40}) {
    std::string payload;
    container::put_varint(payload, points / 3);  // contours
    container::put_varint(payload, points);      // total points
    container::put_varint(payload, 4);           // meta stream length
    payload += std::string(8, '\0');
    const std::string forged = prefix + section(version, 'C', payload) +
                               section(version, 'G', "\x01\x01\0\0\0\0") + chunks;
    const auto start = std::chrono::steady_clock::now();
    auto decoded = container::decode_sketch(forged, "forged.erg");
    ASSERT_FALSE(decoded.has_value());
    EXPECT_EQ(decoded.status().code(), StatusCode::kBadInput);
    EXPECT_EQ(decoded.status().message(), "forged.erg: absurd contour or point count (byte " +
                                              std::to_string(header_end + (version == 1) + 1) +
                                              ")");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.1);
  }
  // A forged huge component count in an otherwise valid header.
  std::string header;
  header.push_back(0);
  header.push_back(12);
  if (version >= 3) header.push_back(0);  // no error record
  if (version >= 4) header.push_back(1);  // one chunk
  container::put_varint(header, 10);
  container::put_varint(header, 10);
  container::put_varint(header, 4);
  container::put_varint(header, std::uint64_t{1} << 50);
  const std::string forged = std::string(container::kErgMagic, 4) + static_cast<char>(version) +
                             section(version, 'H', header) +
                             section(version, 'C', std::string(3, '\0')) +
                             section(version, 'G', std::string(2, '\0'));
  auto decoded = container::decode_sketch(forged, "forged.erg");
  ASSERT_FALSE(decoded.has_value());
  EXPECT_EQ(decoded.status().message(),
            "forged.erg: bad component count (byte " +
                std::to_string(5 + (version == 1) + 1 + 13 + (version >= 3) + (version >= 4)) +
                ")");
}

// Every bit of every golden file, flipped on its own, makes the file bad
// input with a one-line message that names a byte of the file; with the
// checksums fixed up, the parsers themselves refuse it or accept a sketch
// the writer takes.
TEST(CorruptInput, EveryBitOfEveryGoldenFileFlippedIsBadInput) {
  for (const char* file : kGoldenFiles) {
    const std::string bytes = golden(file);
    std::size_t accepted = 0, refused = 0;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      for (int bit = 0; bit < 8; ++bit) {
        std::string flipped = bytes;
        flipped[i] ^= static_cast<char>(1 << bit);
        const auto decoded = container::decode_sketch(flipped, "b.erg");
        ASSERT_FALSE(decoded.has_value()) << file << " byte " << i << " bit " << bit;
        const std::string& message = decoded.status().message();
        ASSERT_EQ(decoded.status().code(), StatusCode::kBadInput) << message;
        ASSERT_EQ(message.rfind("b.erg: ", 0), 0u) << message;
        ASSERT_EQ(message.find('\n'), std::string::npos) << message;
        const std::size_t at = message.rfind(" (byte ");
        ASSERT_NE(at, std::string::npos) << message;
        ASSERT_LE(std::stoul(message.substr(at + 7)), bytes.size()) << message;

        ContainerInfo info;
        const auto forged =
            container::decode_sketch(with_fixed_checksums(flipped, bytes), "b.erg", &info);
        if (forged.has_value()) {
          ++accepted;
          EXPECT_TRUE(container::encode_sketch(*forged, info.draco).has_value())
              << file << " byte " << i << " bit " << bit;
        } else {
          ++refused;
          ASSERT_EQ(forged.status().code(), StatusCode::kBadInput);
        }
      }
    }
    EXPECT_GT(refused, 0u) << file;
    EXPECT_GT(accepted, 0u) << file;  // e.g. a flip of a CRC bit, fixed up
  }
}

// Bit flips inside the payloads with the checksums fixed up, as a forger
// (or erg_payload_fuzz) would: the parsers themselves must refuse or accept
// every variant, never crash, and whatever they accept must be writable.
TEST(CorruptPayloads, Version2FlipsWithValidChecksumsAreRefusedOrValid) {
  std::mt19937 random(4);
  for (const char* file : {"torus_v2.erg", "fertility_v2.erg", "fertility_draco_v2.erg"}) {
    const std::string bytes = golden(file);
    const auto sections = section_layout(bytes);
    ASSERT_EQ(sections.size(), 3u) << file;
    std::size_t accepted = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      std::string flipped = bytes;
      const auto& section = sections[random() % 3];
      if (section[2] == 0) continue;
      for (int f = 1 + static_cast<int>(random() % 3); f > 0; --f) {
        flipped[section[1] + random() % section[2]] ^= static_cast<char>(1u << (random() % 8));
      }
      ContainerInfo info;
      auto decoded =
          container::decode_sketch(with_fixed_checksums(flipped, bytes), "forged.erg", &info);
      if (decoded.has_value()) {
        ++accepted;
        EXPECT_TRUE(container::encode_sketch(*decoded, info.draco).has_value()) << trial;
      } else {
        ASSERT_EQ(decoded.status().code(), StatusCode::kBadInput) << trial;
        EXPECT_EQ(decoded.status().message().find('\n'), std::string::npos);
      }
    }
    EXPECT_LT(accepted, 3000u) << file;
  }
}

// The readers' messages, text and byte offset, for one corruption each, as
// tools and users see them (a flipped bit, the checksums then fixed up, or a
// truncation). Any change here is a change of the reader's behaviour.
TEST(CorruptInput, MessagesKeepTheirTextAndByteOffset) {
  struct Case {
    const char* file;
    int byte;  //!< flipped, checksums fixed; or -1: truncated to `bit` bytes
    int bit;
    const char* message;
  };
  const Case cases[] = {
      {"fertility_draco_v1.erg", -1, 5, "truncated: missing the header section (byte 5)"},
      {"fertility_draco_v1.erg", -1, 7, "truncated header section (byte 5)"},
      {"fertility_draco_v1.erg", -1, 378, "truncated graph section (byte 376)"},
      {"fertility_draco_v1.erg", 7, 1, "unknown flags (byte 7)"},
      {"fertility_draco_v1.erg", 8, 4, "quantization bits out of range (byte 8)"},
      {"fertility_draco_v1.erg", 9, 7, "bad genus (byte 15)"},
      {"fertility_draco_v1.erg", 14, 0, "degenerate bounding box (byte 63)"},
      {"fertility_draco_v1.erg", 14, 7, "bad component count (byte 16)"},
      {"fertility_draco_v1.erg", 64, 2, "bad direction (byte 73)"},
      {"fertility_draco_v1.erg", 65, 0, "levels not ascending (byte 82)"},
      {"fertility_draco_v1.erg", 65, 7, "bad level count (byte 68)"},
      {"fertility_draco_v1.erg", 66, 1, "bad level (byte 77)"},
      {"fertility_draco_v1.erg", 67, 7, "bad level gap (byte 68)"},
      {"fertility_draco_v1.erg", 65, 3, "contour level out of range (byte 98)"},
      {"fertility_draco_v1.erg", 8, 3, "bad contour grid shift (byte 99)"},
      {"fertility_draco_v1.erg", 89, 0, "contour point count exceeds the total (byte 125)"},
      {"fertility_draco_v1.erg", 89, 1, "point counts do not add up (byte 93)"},
      {"fertility_draco_v1.erg", 89, 5, "absurd contour or point count (byte 89)"},
      {"fertility_draco_v1.erg", 89, 7, "bad contour stream length (byte 96)"},
      {"fertility_draco_v1.erg", 90, 0, "Draco point count does not match (byte 125)"},
      {"fertility_draco_v1.erg", 91, 0, "truncated contour counts (byte 92)"},
      {"fertility_draco_v1.erg", 92, 0,
       "the point stream is not a sequential Draco point cloud (byte 126)"},
      {"fertility_draco_v1.erg", 118, 1, "truncated contour stream (byte 125)"},
      {"fertility_draco_v1.erg", 7, 0, "point off the grid (byte 143)"},
      {"fertility_draco_v1.erg", 22, 0, "representative off the grid (byte 414)"},
      {"fertility_draco_v1.erg", 378, 0, "arc node out of range (byte 448)"},
      {"fertility_draco_v1.erg", 378, 2, "node component out of range (byte 453)"},
      {"fertility_draco_v1.erg", 378, 7, "absurd node or arc count (byte 378)"},
      {"fertility_draco_v1.erg", 379, 4, "truncated graph (byte 484)"},
      {"fertility_draco_v1.erg", 380, 5, "bad node type (byte 396)"},
      {"fertility_draco_v1.erg", 381, 6, "node contour out of range (byte 387)"},
      {"fertility_draco_v1.erg", 384, 3, "bad node degree (byte 392)"},
      {"fertility_draco_v1.erg", 445, 0, "bad arc length (byte 453)"},
      {"fertility_draco_v1.erg", 446, 0, "arc contour out of range (byte 454)"},
      {"torus_v1.erg", 10, 7, "bad mesh statistics (byte 12)"},
      {"torus_v1.erg", 88, 5, "truncated point stream (byte 149)"},
      {"fertility_draco_v2.erg", -1, 46, "truncated or bad section length (byte 45)"},
      {"fertility_draco_v2.erg", -1, 300, "truncated: missing the graph section (byte 300)"},
      {"fertility_draco_v2.erg", 6, 1, "unknown flags (byte 6)"},
      {"fertility_draco_v2.erg", 6, 2, "degenerate bounding box (byte 38)"},
      {"fertility_draco_v2.erg", 6, 3, "bad level count (byte 33)"},
      {"fertility_draco_v2.erg", 6, 4, "bad level (byte 41)"},
      {"fertility_draco_v2.erg", 6, 7, "bad direction (byte 40)"},
      {"fertility_draco_v2.erg", 7, 4, "quantization bits out of range (byte 7)"},
      {"fertility_draco_v2.erg", 10, 7, "bad mesh statistics (byte 12)"},
      {"fertility_draco_v2.erg", 12, 5, "bad component count (byte 13)"},
      {"fertility_draco_v2.erg", 33, 7, "levels not ascending (byte 41)"},
      {"fertility_draco_v2.erg", 35, 7, "bad level gap (byte 37)"},
      {"fertility_draco_v2.erg", 32, 3, "contour level out of range (byte 56)"},
      {"fertility_draco_v2.erg", 7, 3, "bad contour grid shift (byte 57)"},
      {"fertility_draco_v2.erg", 47, 1, "point counts do not add up (byte 51)"},
      {"fertility_draco_v2.erg", 47, 5, "absurd contour or point count (byte 47)"},
      {"fertility_draco_v2.erg", 47, 7, "bad contour stream length (byte 54)"},
      {"fertility_draco_v2.erg", 61, 0, "contour point count exceeds the total (byte 72)"},
      {"fertility_draco_v2.erg", 6, 0, "bad reference contour (byte 54)"},
      {"fertility_draco_v2.erg", 74, 1, "bad implied arcs (byte 349)"},
      {"fertility_draco_v2.erg", 301, 7, "absurd node or arc count (byte 301)"},
      {"fertility_draco_v2.erg", 303, 1, "bad node type (byte 311)"},
      {"fertility_draco_v2.erg", 304, 0, "bad representative grid shift (byte 311)"},
      {"fertility_draco_v2.erg", 304, 6, "node contour out of range (byte 313)"},
      {"fertility_draco_v2.erg", 6, 6, "representative off the grid (byte 327)"},
      {"fertility_draco_v2.erg", 344, 2, "truncated graph (byte 351)"},
      {"sphere_v2.erg", 6, 4, "unexpected bytes in the header (byte 38)"},
      {"sphere_v2.erg", 55, 5, "truncated point stream (byte 62)"},
      {"sphere_v2.erg", 69, 3, "arc contour out of range (byte 75)"},
      {"torus_v2.erg", 49, 2, "bad reference advance (byte 70)"},
      {"torus_v2.erg", 49, 4, "bad reference vertex (byte 71)"},
      {"fertility_v3.erg", 9, 7, "bad error bound (byte 12)"},
      {"fertility_v3.erg", 13, 4, "bad measured error (byte 14)"},
  };
  for (const Case& c : cases) {
    const std::string bytes = golden(c.file);
    std::string input;
    if (c.byte < 0) {
      input = bytes.substr(0, static_cast<std::size_t>(c.bit));
    } else {
      input = bytes;
      input[static_cast<std::size_t>(c.byte)] ^= static_cast<char>(1 << c.bit);
      input = with_fixed_checksums(input, bytes);
    }
    const auto decoded = container::decode_sketch(input, "x.erg");
    EXPECT_EQ(message_of(decoded), std::string("x.erg: ") + c.message)
        << c.file << " " << c.byte << "." << c.bit;
  }
}

// Found by erg_payload_fuzz (checksums then fixed up): a Draco header that
// claims a billion points made Draco allocate 4 GiB before reading any data.
TEST(FuzzRegressions, DracoHugePointCountIsRefusedBeforeDracoRuns) {
  const std::string path = std::string(ERGC_TEST_DATA) + "/draco_huge_point_count.erg";
  const auto start = std::chrono::steady_clock::now();
  auto decoded = container::decode_sketch(read_bytes(path), path);
  ASSERT_FALSE(decoded.has_value());
  EXPECT_EQ(decoded.status().code(), StatusCode::kBadInput);
  EXPECT_NE(decoded.status().message().find("Draco"), std::string::npos);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.1);
}

TEST(SketchFiles, WriteIsAtomicAndReadNamesThePath) {
  const std::string dir =
      std::filesystem::temp_directory_path() / ("ergc_container_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Sketch sketch = sketch_of(test::make_sphere(), 4);
  const std::string path = dir + "/s.erg";
  ASSERT_TRUE(test::write_sketch(path, sketch).is_ok());
  auto back = test::read_sketch(path);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->nodes.size(), sketch.nodes.size());
  sketch.bits = 2;
  EXPECT_FALSE(test::write_sketch(dir + "/fail.erg", sketch).is_ok());
  EXPECT_FALSE(std::filesystem::exists(dir + "/fail.erg"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
  auto missing = test::read_sketch(dir + "/missing.erg");
  ASSERT_FALSE(missing.has_value());
  EXPECT_NE(missing.status().message().find("missing.erg"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ergc
