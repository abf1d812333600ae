// The .erg container: round trips, byte-exact re-encoding, golden files of
// format version 1, and untrusted input (every truncation, random bit flips,
// wrong magic, future versions, absurd counts).
#include <gtest/gtest.h>
#include <zlib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>

#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "formats/erg_codec.h"
#include "formats/erg_entropy.h"
#include "formats/gzip_input.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

Sketch sketch_of(const Mesh& mesh, int slices, int sections = 0) {
  auto prepared = erg::prepare_mesh(mesh);
  EXPECT_TRUE(prepared.has_value());
  erg::ErgOptions options;
  options.slices = slices;
  auto graph = erg::build_erg(*prepared, options);
  EXPECT_TRUE(graph.has_value());
  encoder::EncodeOptions encode;
  encode.sections.sections_per_arc = sections;
  return encoder::encode_graph(*graph, prepared->topology, encode);
}

std::string read_bytes(const std::string& path) {
  auto bytes = formats::read_file_bytes(path);
  EXPECT_TRUE(bytes.has_value()) << path;
  return bytes ? *bytes : std::string();
}

TEST(EntropyCoder, RoundTripsSignedIntegersInEveryBucket) {
  formats::RangeEncoder rc;
  formats::IntegerModel model;
  std::mt19937 random(7);
  std::vector<std::int64_t> values;
  for (int i = 0; i < 5000; ++i) {
    const int bits = static_cast<int>(random() % 29);
    std::int64_t v = static_cast<std::int64_t>(random() & ((1u << bits) - 1));
    if (random() & 1) v = -v;
    values.push_back(v);
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    model.encode(rc, values[i], i ? formats::IntegerModel::bucket_after(values[i - 1]) : 0);
  }
  const std::string bytes = rc.finish();
  formats::RangeDecoder dec(bytes);
  formats::IntegerModel model2;
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::int64_t v = 0;
    ASSERT_TRUE(model2.decode(dec, &v, i ? formats::IntegerModel::bucket_after(values[i - 1]) : 0));
    ASSERT_EQ(v, values[i]) << i;
  }
  EXPECT_FALSE(dec.overrun());
}

TEST(EntropyCoder, SkewedDataCompresses) {
  formats::RangeEncoder rc;
  formats::IntegerModel model;
  for (int i = 0; i < 10000; ++i) model.encode(rc, i % 17 == 0 ? 1 : 0);
  EXPECT_LT(rc.finish().size(), 550u);  // entropy ~0.33 bits per value, not 1+
}

TEST(Codec, RoundTripIsOnTheGridAndByteExact) {
  const Sketch sketch = sketch_of(test::make_torus(1.0, 0.35, 48, 24), 12, 2);
  for (bool draco : {false, true}) {
    formats::CodecOptions options;
    options.draco = draco;
    formats::SketchFileInfo info;
    auto bytes = formats::encode_sketch(sketch, options, &info);
    ASSERT_TRUE(bytes.has_value()) << bytes.status().message();
    EXPECT_EQ(info.total_bytes, bytes->size());
    std::size_t sum = 5;
    for (const auto& s : info.sections) sum += s.bytes;
    EXPECT_EQ(sum, bytes->size());
    auto decoded = formats::decode_sketch(*bytes, "t.erg");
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
    auto again = formats::encode_sketch(d, options);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(*again, *bytes) << "draco " << draco;
  }
}

TEST(Codec, CoarseSubGridContoursCostFewerBytesAndRoundTripExactly) {
  const Mesh torus = test::make_torus(1.0, 0.35, 48, 24);
  auto prepared = erg::prepare_mesh(torus);
  ASSERT_TRUE(prepared.has_value());
  erg::ErgOptions erg_options;
  erg_options.slices = 12;
  auto graph = erg::build_erg(*prepared, erg_options);
  ASSERT_TRUE(graph.has_value());
  std::size_t sizes[2] = {};
  for (int coarse = 0; coarse < 2; ++coarse) {
    encoder::EncodeOptions encode;
    encode.grid_fraction = coarse ? 1.0 : 0.0;
    encoder::EncodeReport report;
    const Sketch sketch = encoder::encode_graph(*graph, prepared->topology, encode, &report);
    EXPECT_EQ(report.grid_shift > 0, coarse == 1);
    auto bytes = formats::encode_sketch(sketch, {});
    ASSERT_TRUE(bytes.has_value());
    sizes[coarse] = bytes->size();
    auto decoded = formats::decode_sketch(*bytes, "t.erg");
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
    auto again = formats::encode_sketch(*decoded, {});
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
  auto bytes = formats::encode_sketch(sketch, {});
  ASSERT_TRUE(bytes.has_value());
  auto decoded = formats::decode_sketch(*bytes, "t.erg");
  ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
  ASSERT_EQ(decoded->levels.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(decoded->levels[i], sketch.levels[i], 1e-6);
  auto again = formats::encode_sketch(*decoded, {});
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(*again, *bytes);
}

TEST(Codec, MoreBitsMeanFinerPointsAndMoreBytes) {
  const Sketch sketch = sketch_of(test::make_sphere(), 8);
  std::size_t previous = 0;
  for (int bits : {6, 10, 14, 18}) {
    formats::CodecOptions options;
    options.bits = bits;
    auto bytes = formats::encode_sketch(sketch, options);
    ASSERT_TRUE(bytes.has_value());
    EXPECT_GT(bytes->size(), previous);
    previous = bytes->size();
  }
  formats::CodecOptions bad;
  bad.bits = 30;
  EXPECT_EQ(formats::encode_sketch(sketch, bad).status().code(), StatusCode::kUsage);
}

TEST(Codec, InvalidSketchIsRefusedByTheWriter) {
  Sketch sketch = sketch_of(test::make_sphere(), 4);
  Sketch broken = sketch;
  broken.nodes[0].contours.push_back(999);
  EXPECT_EQ(formats::encode_sketch(broken, {}).status().code(), StatusCode::kInternal);
  broken = sketch;
  broken.contours[0].points.resize(2);
  EXPECT_EQ(formats::encode_sketch(broken, {}).status().code(), StatusCode::kInternal);
}

class CorruptInput : public ::testing::Test {
 protected:
  void SetUp() override {
    auto encoded = formats::encode_sketch(sketch_of(test::make_torus(1.0, 0.35, 32, 16), 6), {});
    ASSERT_TRUE(encoded.has_value());
    bytes_ = *encoded;
  }
  std::string bytes_;
};

TEST_F(CorruptInput, EveryTruncationIsBadInput) {
  for (std::size_t n = 0; n < bytes_.size(); ++n) {
    auto decoded = formats::decode_sketch(std::string_view(bytes_).substr(0, n), "cut.erg");
    ASSERT_FALSE(decoded.has_value()) << n;
    EXPECT_EQ(decoded.status().code(), StatusCode::kBadInput);
    EXPECT_EQ(decoded.status().message().find('\n'), std::string::npos);
    EXPECT_EQ(decoded.status().message().rfind("cut.erg: ", 0), 0u);
  }
  std::string longer = bytes_ + '\0';
  auto decoded = formats::decode_sketch(longer, "long.erg");
  ASSERT_FALSE(decoded.has_value());
  EXPECT_NE(decoded.status().message().find("trailing"), std::string::npos);
}

TEST_F(CorruptInput, RandomBitFlipsAreBadInputQuickly) {
  std::mt19937 random(2026);
  const auto start = std::chrono::steady_clock::now();
  for (int trial = 0; trial < 4000; ++trial) {
    std::string flipped = bytes_;
    const int flips = 1 + static_cast<int>(random() % 3);
    for (int f = 0; f < flips; ++f) {
      flipped[random() % flipped.size()] ^= static_cast<char>(1u << (random() % 8));
    }
    if (flipped == bytes_) continue;
    auto decoded = formats::decode_sketch(flipped, "flip.erg");
    ASSERT_FALSE(decoded.has_value()) << trial;
    ASSERT_EQ(decoded.status().code(), StatusCode::kBadInput);
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST_F(CorruptInput, WrongMagicAndFutureVersion) {
  std::string wrong = bytes_;
  wrong[0] = 'X';
  auto decoded = formats::decode_sketch(wrong, "m.erg");
  ASSERT_FALSE(decoded.has_value());
  EXPECT_NE(decoded.status().message().find("bad magic"), std::string::npos);
  std::string future = bytes_;
  future[4] = 2;
  decoded = formats::decode_sketch(future, "v.erg");
  ASSERT_FALSE(decoded.has_value());
  EXPECT_EQ(decoded.status().code(), StatusCode::kBadInput);
  EXPECT_NE(decoded.status().message().find("unsupported version 2"), std::string::npos);
  EXPECT_NE(decoded.status().message().find("(byte 4)"), std::string::npos);
}

void put_varint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<char>((v & 0x7f) | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}

//! The bytes of one section with a correct CRC, as a crafted file would have.
std::string section(char tag, const std::string& payload) {
  std::string out(1, tag);
  put_varint(out, payload.size());
  out += payload;
  const auto crc = static_cast<std::uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(out.data()), static_cast<uInt>(out.size())));
  out.append(reinterpret_cast<const char*>(&crc), 4);
  return out;
}

// A file whose checksums are right but whose counts are absurd must be
// refused before anything is allocated, and quickly.
TEST_F(CorruptInput, AbsurdCountsWithValidChecksumsAreRefused) {
  // Keep the real header section, then forge the contour section.
  const std::size_t header_end = [&] {
    std::size_t length = 0, shift = 0, i = 6;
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
    const std::string forged = prefix + section('C', payload) + section('G', "\x01\x01\0\0\0\0");
    const auto start = std::chrono::steady_clock::now();
    auto decoded = formats::decode_sketch(forged, "forged.erg");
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
  const std::string forged = std::string(formats::kErgMagic, 4) + '\x01' + section('H', header) +
                             section('C', std::string(3, '\0')) +
                             section('G', std::string(2, '\0'));
  auto decoded = formats::decode_sketch(forged, "forged.erg");
  ASSERT_FALSE(decoded.has_value());
  EXPECT_NE(decoded.status().message().find("component count"), std::string::npos)
      << decoded.status().message();
}

// Found by erg_payload_fuzz (checksums then fixed up): a Draco header that
// claims a billion points made Draco allocate 4 GiB before reading any data.
TEST(FuzzRegressions, DracoHugePointCountIsRefusedBeforeDracoRuns) {
  const std::string path = std::string(ERGC_TEST_DATA) + "/draco_huge_point_count.erg";
  const auto start = std::chrono::steady_clock::now();
  auto decoded = formats::decode_sketch(read_bytes(path), path);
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

TEST(GoldenFiles, Version1FilesDecodeAndReencodeByteExactly) {
  const Golden goldens[] = {{"sphere_v1.erg", 2, 1, 0, false},
                            {"torus_v1.erg", 4, 4, 1, false},
                            {"fertility_v1.erg", 11, 14, 4, false},
                            {"fertility_draco_v1.erg", 11, 14, 4, true}};
  for (const Golden& g : goldens) {
    const std::string path = std::string(ERGC_TEST_DATA) + "/" + g.file;
    const std::string bytes = read_bytes(path);
    formats::SketchFileInfo info;
    auto sketch = formats::decode_sketch(bytes, path, &info);
    ASSERT_TRUE(sketch.has_value()) << sketch.status().message();
    EXPECT_EQ(info.version, 1);
    EXPECT_EQ(info.options.draco, g.draco) << g.file;
    EXPECT_EQ(sketch->nodes.size(), g.nodes) << g.file;
    EXPECT_EQ(sketch->arcs.size(), g.arcs) << g.file;
    EXPECT_EQ(sketch->original.genus(), g.genus) << g.file;
    // The graph's cycles are the genus (one component in each file).
    EXPECT_EQ(static_cast<std::int64_t>(sketch->arcs.size()) -
                  static_cast<std::int64_t>(sketch->nodes.size()) + 1,
              g.genus);
    std::int64_t node_sum = 0;
    for (const SketchNode& n : sketch->nodes)
      node_sum += 2 - static_cast<std::int64_t>(n.contours.size());
    EXPECT_EQ(node_sum, sketch->original.euler) << g.file;
    auto again = formats::encode_sketch(*sketch, info.options);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(*again, bytes) << g.file;
  }
}

TEST(SketchFiles, WriteIsAtomicAndReadNamesThePath) {
  const std::string dir =
      std::filesystem::temp_directory_path() / ("ergc_codec_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Sketch sketch = sketch_of(test::make_sphere(), 4);
  const std::string path = dir + "/s.erg";
  ASSERT_TRUE(formats::write_sketch(path, sketch, {}).is_ok());
  auto back = formats::read_sketch(path);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->nodes.size(), sketch.nodes.size());
  formats::CodecOptions bad;
  bad.bits = 2;
  EXPECT_FALSE(formats::write_sketch(dir + "/fail.erg", sketch, bad).is_ok());
  EXPECT_FALSE(std::filesystem::exists(dir + "/fail.erg"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
  auto missing = formats::read_sketch(dir + "/missing.erg");
  ASSERT_FALSE(missing.has_value());
  EXPECT_NE(missing.status().message().find("missing.erg"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ergc
