// The .erg container: round trips, byte-exact re-encoding, golden files of
// format versions 1 and 2, and untrusted input in both versions (every
// truncation, random bit flips, wrong magic, future versions, absurd counts).
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "container/container.h"
#include "container/entropy_coder.h"
#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "formats/gzip_input.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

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

std::string read_bytes(const std::string& path) {
  auto bytes = formats::read_file_bytes(path);
  EXPECT_TRUE(bytes.has_value()) << path;
  return bytes ? *bytes : std::string();
}

TEST(EntropyCoder, RoundTripsSignedIntegersInEveryBucket) {
  container::RangeEncoder rc;
  container::IntegerModel model;
  std::mt19937 random(7);
  std::vector<std::int64_t> values;
  for (int i = 0; i < 5000; ++i) {
    const int bits = static_cast<int>(random() % 29);
    std::int64_t v = static_cast<std::int64_t>(random() & ((1u << bits) - 1));
    if (random() & 1) v = -v;
    values.push_back(v);
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    model.encode(rc, values[i], i ? container::IntegerModel::bucket_after(values[i - 1]) : 0);
  }
  const std::string bytes = rc.finish();
  container::RangeDecoder dec(bytes);
  container::IntegerModel model2;
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::int64_t v = 0;
    ASSERT_TRUE(
        model2.decode(dec, &v, i ? container::IntegerModel::bucket_after(values[i - 1]) : 0));
    ASSERT_EQ(v, values[i]) << i;
  }
  EXPECT_FALSE(dec.overrun());
}

TEST(EntropyCoder, SkewedDataCompresses) {
  container::RangeEncoder rc;
  container::IntegerModel model;
  for (int i = 0; i < 10000; ++i) model.encode(rc, i % 17 == 0 ? 1 : 0);
  EXPECT_LT(rc.finish().size(), 550u);  // entropy ~0.33 bits per value, not 1+
}

// Version 2 streams end on the value with the most trailing zero bits and
// drop up to four trailing zero bytes; the decoder reads them back as zeros,
// and no further.
TEST(EntropyCoder, TrimmedStreamsDecodeAndStillDetectOverruns) {
  bool any_trimmed = false;
  for (int length : {1, 2, 3, 7, 50}) {
    container::RangeEncoder rc;
    container::IntegerModel model;
    for (int i = 0; i < length; ++i) model.encode(rc, (i * 37) % 11 - 5);
    const std::string bytes = rc.finish();
    container::RangeDecoder dec(bytes, container::StreamEnd::kTrimmed);
    container::IntegerModel model2;
    for (int i = 0; i < length; ++i) {
      std::int64_t v = 0;
      ASSERT_TRUE(model2.decode(dec, &v));
      EXPECT_EQ(v, (i * 37) % 11 - 5);
    }
    EXPECT_FALSE(dec.overrun());
    // A stream read as complete (version 1) may not lack those bytes.
    container::RangeDecoder strict(bytes, container::StreamEnd::kComplete);
    container::IntegerModel model3;
    std::int64_t v = 0;
    for (int i = 0; i < length; ++i) model3.decode(strict, &v);
    const bool trimmed = dec.position() > bytes.size();
    EXPECT_LE(dec.position(), bytes.size() + container::kTrimmedZeroBytes);
    EXPECT_EQ(strict.overrun(), trimmed);
    any_trimmed = any_trimmed || trimmed;
  }
  EXPECT_TRUE(any_trimmed);
}

TEST(Codec, RoundTripIsOnTheGridAndByteExact) {
  const Sketch sketch = sketch_of(test::make_torus(1.0, 0.35, 48, 24), 12, 2);
  for (bool draco : {false, true}) {
    ContainerInfo info;
    auto bytes = container::encode_sketch(sketch, draco, &info);
    ASSERT_TRUE(bytes.has_value()) << bytes.status().message();
    EXPECT_EQ(info.total_bytes, bytes->size());
    std::size_t sum = 5;
    for (const auto& s : info.sections) sum += s.bytes;
    EXPECT_EQ(sum, bytes->size());
    auto decoded = container::decode_sketch(*bytes, "t.erg");
    ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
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

TEST(Codec, CoarseSubGridContoursCostFewerBytesAndRoundTripExactly) {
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

TEST(Codec, IrregularAndSparseLevelsRoundTrip) {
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

TEST(Codec, MoreBitsMeanFinerPointsAndMoreBytes) {
  Sketch sketch = sketch_of(test::make_sphere(), 8);
  std::size_t previous = 0;
  for (int bits : {6, 10, 14, 18}) {
    sketch.bits = bits;
    auto bytes = container::encode_sketch(sketch);
    ASSERT_TRUE(bytes.has_value());
    EXPECT_GT(bytes->size(), previous);
    previous = bytes->size();
  }
  sketch.bits = 30;
  EXPECT_EQ(container::encode_sketch(sketch).status().code(), StatusCode::kUsage);
}

// The arcs of a graph-built sketch follow from its nodes and are not stored;
// arcs in any other order are stored one by one and still round-trip.
TEST(Codec, ArcsInAnotherOrderAreStoredExplicitlyAndRoundTrip) {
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

TEST(Codec, InvalidSketchIsRefusedByTheWriter) {
  Sketch sketch = sketch_of(test::make_sphere(), 4);
  Sketch broken = sketch;
  broken.nodes[0].contours.push_back(999);
  EXPECT_EQ(container::encode_sketch(broken, {}).status().code(), StatusCode::kInternal);
  broken = sketch;
  broken.contours[0].points.resize(2);
  EXPECT_EQ(container::encode_sketch(broken, {}).status().code(), StatusCode::kInternal);
}

//! Corrupt variants of one valid file per format version: version 1 from its
//! golden file, the current version freshly written.
class CorruptInput : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    if (GetParam() == 1) {
      bytes_ = read_bytes(std::string(ERGC_TEST_DATA) + "/torus_v1.erg");
    } else {
      auto encoded =
          container::encode_sketch(sketch_of(test::make_torus(1.0, 0.35, 32, 16), 6), {});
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
  EXPECT_NE(decoded.status().message().find("trailing"), std::string::npos);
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
    EXPECT_NE(decoded.status().message().find("unsupported version " + std::to_string(version) +
                                              " (this reader accepts 1 to 2)"),
              std::string::npos)
        << decoded.status().message();
    EXPECT_NE(decoded.status().message().find("(byte 4)"), std::string::npos);
  }
}

void put_varint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<char>((v & 0x7f) | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}

//! The bytes of one section with a correct CRC, as a crafted file of
//! `version` would have (version 1 leads with the tag).
std::string section(int version, char tag, const std::string& payload) {
  std::string out = version == 1 ? std::string(1, tag) : std::string();
  put_varint(out, payload.size());
  out += payload;
  const auto crc = static_cast<std::uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(out.data()), static_cast<uInt>(out.size())));
  out.append(reinterpret_cast<const char*>(&crc), 4);
  return out;
}

// A file whose checksums are right but whose counts are absurd must be
// refused before anything is allocated, and quickly.
TEST_P(CorruptInput, AbsurdCountsWithValidChecksumsAreRefused) {
  // Keep the real header section, then forge the contour section.
  const int version = GetParam();
  const std::size_t header_end = [&] {
    std::size_t length = 0, shift = 0, i = version == 1 ? 6 : 5;
    for (;; ++i, shift += 7) {
      length |= static_cast<std::size_t>(bytes_[i] & 0x7f) << shift;
      if ((bytes_[i] & 0x80) == 0) break;
    }
    return i + 1 + length + 4;
  }();
  const std::string prefix = bytes_.substr(0, header_end);
  for (std::uint64_t points : {std::uint64_t{1} << 29, std::uint64_t{1} << 40}) {
    std::string payload;
    put_varint(payload, points / 3);  // contours
    put_varint(payload, points);      // total points
    put_varint(payload, 4);           // meta stream length
    payload += std::string(8, '\0');
    const std::string forged =
        prefix + section(version, 'C', payload) + section(version, 'G', "\x01\x01\0\0\0\0");
    const auto start = std::chrono::steady_clock::now();
    auto decoded = container::decode_sketch(forged, "forged.erg");
    ASSERT_FALSE(decoded.has_value());
    EXPECT_EQ(decoded.status().code(), StatusCode::kBadInput);
    EXPECT_NE(decoded.status().message().find("absurd"), std::string::npos)
        << decoded.status().message();
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.1);
  }
  // A forged huge component count in an otherwise valid header.
  std::string header;
  header.push_back(0);
  header.push_back(12);
  put_varint(header, 10);
  put_varint(header, 10);
  put_varint(header, 4);
  put_varint(header, std::uint64_t{1} << 50);
  const std::string forged = std::string(container::kErgMagic, 4) + static_cast<char>(version) +
                             section(version, 'H', header) +
                             section(version, 'C', std::string(3, '\0')) +
                             section(version, 'G', std::string(2, '\0'));
  auto decoded = container::decode_sketch(forged, "forged.erg");
  ASSERT_FALSE(decoded.has_value());
  EXPECT_NE(decoded.status().message().find("component count"), std::string::npos)
      << decoded.status().message();
}

//! The sections of a version 2 file: (start of the length varint, start of
//! the payload, payload length) each.
std::vector<std::array<std::size_t, 3>> v2_sections(const std::string& bytes) {
  std::vector<std::array<std::size_t, 3>> sections;
  std::size_t position = 5;
  while (position < bytes.size()) {
    std::size_t length = 0, shift = 0, i = position;
    for (;; ++i, shift += 7) {
      length |= static_cast<std::size_t>(bytes[i] & 0x7f) << shift;
      if ((bytes[i] & 0x80) == 0) break;
    }
    sections.push_back({position, i + 1, length});
    position = i + 1 + length + 4;
  }
  return sections;
}

// Bit flips inside the payloads with the checksums fixed up, as a forger
// (or erg_payload_fuzz) would: the parsers themselves must refuse or accept
// every variant, never crash, and whatever they accept must be writable.
TEST(CorruptPayloads, Version2FlipsWithValidChecksumsAreRefusedOrValid) {
  std::mt19937 random(4);
  for (const char* file : {"torus_v2.erg", "fertility_v2.erg", "fertility_draco_v2.erg"}) {
    const std::string bytes = read_bytes(std::string(ERGC_TEST_DATA) + "/" + file);
    const auto sections = v2_sections(bytes);
    ASSERT_EQ(sections.size(), 3u) << file;
    std::size_t accepted = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      std::string flipped = bytes;
      const auto& section = sections[random() % 3];
      if (section[2] == 0) continue;
      for (int f = 1 + static_cast<int>(random() % 3); f > 0; --f) {
        flipped[section[1] + random() % section[2]] ^= static_cast<char>(1u << (random() % 8));
      }
      for (const auto& [start, payload, length] : sections) {
        const auto crc = static_cast<std::uint32_t>(
            crc32(0L, reinterpret_cast<const Bytef*>(flipped.data() + start),
                  static_cast<uInt>(payload + length - start)));
        std::memcpy(flipped.data() + payload + length, &crc, 4);
      }
      ContainerInfo info;
      auto decoded = container::decode_sketch(flipped, "forged.erg", &info);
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

struct Golden {
  const char* file;
  std::size_t nodes, arcs;
  std::int64_t genus;
  bool draco;
};

//! Decodes a golden file and checks what it pins: version, counts, and the
//! graph invariants (one component in each file).
Sketch decode_golden(const Golden& g, int version, std::string* bytes,
                     ContainerInfo* info) {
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
  for (const SketchNode& n : sketch->nodes)
    node_sum += 2 - static_cast<std::int64_t>(n.contours.size());
  EXPECT_EQ(node_sum, sketch->original.euler) << g.file;
  return *sketch;
}

void expect_same_sketch(const Sketch& a, const Sketch& b, const std::string& what) {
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

// Version 1 is no longer written, but its files keep decoding, and the
// current writer carries their sketch over without loss (the f64 box flag).
TEST(GoldenFiles, Version1FilesDecodeAndCarryOverToTheCurrentVersionLosslessly) {
  const Golden goldens[] = {{"sphere_v1.erg", 2, 1, 0, false},
                            {"torus_v1.erg", 4, 4, 1, false},
                            {"fertility_v1.erg", 11, 14, 4, false},
                            {"fertility_draco_v1.erg", 11, 14, 4, true}};
  for (const Golden& g : goldens) {
    std::string bytes;
    ContainerInfo info;
    const Sketch sketch = decode_golden(g, 1, &bytes, &info);
    auto current = container::encode_sketch(sketch, info.draco);
    ASSERT_TRUE(current.has_value()) << g.file;
    EXPECT_EQ((*current)[4], container::kErgVersion);
    auto back = container::decode_sketch(*current, g.file);
    ASSERT_TRUE(back.has_value()) << back.status().message();
    expect_same_sketch(*back, sketch, g.file);
  }
}

TEST(GoldenFiles, Version2FilesDecodeAndReencodeByteExactly) {
  const Golden goldens[] = {{"sphere_v2.erg", 2, 1, 0, false},
                            {"torus_v2.erg", 4, 4, 1, false},
                            {"fertility_v2.erg", 11, 14, 4, false},
                            {"fertility_draco_v2.erg", 11, 14, 4, true}};
  for (const Golden& g : goldens) {
    std::string bytes;
    ContainerInfo info;
    const Sketch sketch = decode_golden(g, 2, &bytes, &info);
    auto again = container::encode_sketch(sketch, info.draco);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(*again, bytes) << g.file;
  }
}

TEST(SketchFiles, WriteIsAtomicAndReadNamesThePath) {
  const std::string dir =
      std::filesystem::temp_directory_path() / ("ergc_codec_" + std::to_string(::getpid()));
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
