// EXT_meshopt_compression input: the decoder on streams built in code with
// meshoptimizer's encoders, and the glTF reader on gltfpack's own outputs
// (tests/data/meshopt, made by generate.sh there from eight.off) against
// the mesh they came from; then compressed views that lie, break or are cut
// short, and required extensions ergc cannot read.
#include "formats/meshopt_buffers.h"

#include <gtest/gtest.h>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "core/topology.h"
#include "ergc/mesh_io.h"

namespace ergc::formats {
namespace {

using test::expect_bad_input;
using test::read_bytes;

constexpr std::size_t kPlenty = std::size_t{1} << 30;

std::string data_path(const std::string& name) {
  return std::string(ERGC_TEST_DATA) + "/meshopt/" + name;
}

// A GLB's JSON chunk and BIN chunk, to edit and put back together.
struct Glb {
  nlohmann::json json;
  std::string bin;

  static Glb parse(const std::string& bytes) {
    std::uint32_t json_length = 0, bin_length = 0;
    std::memcpy(&json_length, bytes.data() + 12, 4);
    std::memcpy(&bin_length, bytes.data() + 20 + json_length, 4);
    return {nlohmann::json::parse(bytes.substr(20, json_length)),
            bytes.substr(28 + json_length, bin_length)};
  }

  std::string bytes() const {
    std::string text = json.dump();
    while (text.size() % 4 != 0) text += ' ';
    std::string out = "glTF";
    const auto put = [&out](std::uint32_t value) {
      out.append(reinterpret_cast<const char*>(&value), 4);
    };
    put(2);
    put(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
    put(static_cast<std::uint32_t>(text.size()));
    put(0x4E4F534Au);
    out += text;
    put(static_cast<std::uint32_t>(bin.size()));
    put(0x004E4942u);
    out += bin;
    return out;
  }

  // The extension object of buffer view `view`.
  nlohmann::json& meshopt(int view) {
    return json["bufferViews"][view]["extensions"]["EXT_meshopt_compression"];
  }
};

// ---------------------------------------------------------------------------
// The decoder alone, on streams meshoptimizer's encoders write.

TEST(MeshoptDecoder, RoundTripsEveryModeAndFilter) {
  // 100 vertices of 16 bytes (three floats and a counter).
  std::vector<float> vertices;
  for (int i = 0; i < 100; ++i) {
    vertices.insert(vertices.end(), {std::sin(0.1f * i), std::cos(0.2f * i), 0.01f * i, 0.0f});
    std::memcpy(&vertices.back(), &i, 4);
  }
  std::vector<unsigned char> encoded(meshopt_encodeVertexBufferBound(100, 16));
  encoded.resize(
      meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), vertices.data(), 100, 16));
  const std::string_view as_text(reinterpret_cast<const char*>(encoded.data()), encoded.size());
  Expected<std::vector<unsigned char>> decoded = decode_meshopt_view(
      {as_text, 100, 16, MeshoptMode::kAttributes, MeshoptFilter::kNone}, kPlenty);
  ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
  ASSERT_EQ(decoded->size(), 1600u);
  EXPECT_EQ(std::memcmp(decoded->data(), vertices.data(), 1600), 0);

  // A strip of 40 triangles over 42 vertices, as triangles and as a sequence.
  std::vector<std::uint32_t> indices;
  for (std::uint32_t t = 0; t < 40; ++t) indices.insert(indices.end(), {t, t + 1, t + 2});
  for (const std::size_t size : {2, 4}) {
    std::vector<unsigned char> triangles(meshopt_encodeIndexBufferBound(indices.size(), 42));
    triangles.resize(meshopt_encodeIndexBuffer(triangles.data(), triangles.size(), indices.data(),
                                               indices.size()));
    decoded = decode_meshopt_view(
        {std::string_view(reinterpret_cast<const char*>(triangles.data()), triangles.size()),
         indices.size(), size, MeshoptMode::kTriangles, MeshoptFilter::kNone},
        kPlenty);
    ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
    ASSERT_EQ(decoded->size(), indices.size() * size);
    // The codec keeps each triangle but may rotate its corners.
    for (std::size_t t = 0; t < indices.size(); t += 3) {
      std::uint32_t corner[3] = {0, 0, 0};
      for (std::size_t k = 0; k < 3; ++k)
        std::memcpy(&corner[k], decoded->data() + (t + k) * size, size);
      const bool same = [&] {
        for (std::size_t r = 0; r < 3; ++r) {
          if (corner[r] == indices[t] && corner[(r + 1) % 3] == indices[t + 1] &&
              corner[(r + 2) % 3] == indices[t + 2]) {
            return true;
          }
        }
        return false;
      }();
      ASSERT_TRUE(same) << "triangle " << t / 3 << " of " << size << "-byte indices";
    }
    std::vector<unsigned char> sequence(meshopt_encodeIndexSequenceBound(indices.size(), 42));
    sequence.resize(meshopt_encodeIndexSequence(sequence.data(), sequence.size(), indices.data(),
                                                indices.size()));
    decoded = decode_meshopt_view(
        {std::string_view(reinterpret_cast<const char*>(sequence.data()), sequence.size()),
         indices.size(), size, MeshoptMode::kIndices, MeshoptFilter::kNone},
        kPlenty);
    ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
    std::uint32_t last = 0;
    std::memcpy(&last, decoded->data() + (indices.size() - 1) * size, size);
    EXPECT_EQ(last, indices.back());
  }

  // The exponential filter: floats within the 16-bit mantissa of their
  // vector's largest component (the exponent is shared by the vector).
  std::vector<float> values = {1.5f, -2.25f, 1000.125f, 1e-3f, 0.0f, 3.0f, 7.0f, -8.0f};
  std::vector<std::uint32_t> filtered(values.size());
  meshopt_encodeFilterExp(filtered.data(), 2, 16, 16, values.data());
  std::vector<unsigned char> exp(meshopt_encodeVertexBufferBound(2, 16));
  exp.resize(meshopt_encodeVertexBuffer(exp.data(), exp.size(), filtered.data(), 2, 16));
  decoded =
      decode_meshopt_view({std::string_view(reinterpret_cast<const char*>(exp.data()), exp.size()),
                           2, 16, MeshoptMode::kAttributes, MeshoptFilter::kExponential},
                          kPlenty);
  ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
  for (std::size_t i = 0; i < values.size(); ++i) {
    float back = 0;
    std::memcpy(&back, decoded->data() + 4 * i, 4);
    const float largest = i < 4 ? 1000.125f : 8.0f;
    EXPECT_NEAR(back, values[i], largest * 1e-4) << i;
  }
}

TEST(MeshoptDecoder, RefusesWhatTheSpecForbidsBeforeDecoding) {
  const std::string bytes(64, '\0');
  const auto refuse = [&bytes](std::size_t count, std::size_t stride, MeshoptMode mode,
                               MeshoptFilter filter, const std::string& expected,
                               std::size_t max_bytes = kPlenty) {
    Expected<std::vector<unsigned char>> result =
        decode_meshopt_view({bytes, count, stride, mode, filter}, max_bytes);
    ASSERT_FALSE(result.has_value()) << expected;
    EXPECT_EQ(result.status().code(), StatusCode::kBadInput);
    EXPECT_NE(result.status().message().find(expected), std::string::npos)
        << result.status().message();
  };
  using M = MeshoptMode;
  using F = MeshoptFilter;
  refuse(4, 6, M::kAttributes, F::kNone, "must be a multiple of 4 up to 256");
  refuse(4, 260, M::kAttributes, F::kNone, "must be a multiple of 4 up to 256");
  refuse(4, 0, M::kAttributes, F::kNone, "must be a multiple of 4 up to 256");
  refuse(4, 12, M::kAttributes, F::kOctahedral, "does not fit its filter");
  refuse(4, 4, M::kAttributes, F::kQuaternion, "does not fit its filter");
  refuse(6, 1, M::kTriangles, F::kNone, "must be 2 or 4");
  refuse(6, 2, M::kIndices, F::kExponential, "has a filter");
  refuse(7, 4, M::kTriangles, F::kNone, "not a multiple of 3");
  // Counts the 64 bytes cannot describe, up to overflowing the size: refused
  // without allocating.
  refuse(std::size_t{1} << 40, 16, M::kAttributes, F::kNone, "cannot be held by 64 compressed");
  refuse(std::numeric_limits<std::size_t>::max() / 2, 4, M::kIndices, F::kNone,
         "cannot be held by");
  refuse(1000, 4, M::kAttributes, F::kNone, "more than the", 100);
  // Garbage of a plausible size is refused by meshoptimizer's own checks.
  refuse(16, 4, M::kAttributes, F::kNone, "corrupt ATTRIBUTES data");
  refuse(15, 2, M::kTriangles, F::kNone, "corrupt TRIANGLES data");
  refuse(15, 2, M::kIndices, F::kNone, "corrupt INDICES data");
  // An empty view needs no bytes.
  Expected<std::vector<unsigned char>> empty =
      decode_meshopt_view({{}, 0, 12, M::kAttributes, F::kNone}, kPlenty);
  ASSERT_TRUE(empty.has_value());
  EXPECT_TRUE(empty->empty());
}

// ---------------------------------------------------------------------------
// gltfpack's outputs against their source.

struct Packed {
  const char* file;
  double step;  // the largest position error, in units of the 14-bit grid step
};

class GltfpackOutput : public ::testing::TestWithParam<Packed> {};

// How far the farthest vertex of `a` lies from its nearest vertex of `b`.
double farthest_vertex(const Mesh& a, const Mesh& b) {
  double farthest = 0;
  for (const Vec3& p : a.positions) {
    double nearest = HUGE_VAL;
    for (const Vec3& q : b.positions) {
      const double dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
      nearest = std::min(nearest, dx * dx + dy * dy + dz * dz);
    }
    farthest = std::max(farthest, std::sqrt(nearest));
  }
  return farthest;
}

TEST_P(GltfpackOutput, KeepsTrianglesTopologyAndPositionsWithinTheGrid) {
  const Expected<Mesh> source = read_mesh(data_path("eight.off"));
  ASSERT_TRUE(source.has_value()) << source.status().message();
  MeshReadInfo info;
  const Expected<Mesh> packed = read_mesh(data_path(GetParam().file), &info);
  ASSERT_TRUE(packed.has_value()) << packed.status().message();
  EXPECT_EQ(packed->triangle_count(), source->triangle_count());
  EXPECT_EQ(packed->vertex_count(), source->vertex_count());
  const TopologyReport a = measure_topology(*source), b = measure_topology(*packed);
  EXPECT_TRUE(b.is_closed_orientable_manifold());
  EXPECT_EQ(b.edges, a.edges);
  EXPECT_EQ(b.components.size(), a.components.size());
  EXPECT_EQ(b.genus.value_or(-1), 2);
  // gltfpack's grid: 14 bits over the largest extent of the box.
  const BoundingBox box = source->bounding_box();
  const double extent =
      std::max({box.max.x - box.min.x, box.max.y - box.min.y, box.max.z - box.min.z});
  const double tolerance = GetParam().step * extent / 16383 + 1e-6 * extent;
  EXPECT_LE(farthest_vertex(*source, *packed), tolerance);
  EXPECT_LE(farthest_vertex(*packed, *source), tolerance);
}

INSTANTIATE_TEST_SUITE_P(
    EveryVariant, GltfpackOutput,
    ::testing::Values(Packed{"eight_c.glb", 0.87}, Packed{"eight_cc.glb", 0.87},
                      Packed{"eight_cc_vpn.glb", 0.87}, Packed{"eight_q.glb", 0.87},
                      Packed{"eight_c.gltf", 0.87}, Packed{"eight_cc_vpf.glb", 1.0},
                      Packed{"eight_c_noq.glb", 0.0}, Packed{"eight_cc_noq.glb", 0.0}),
    [](const ::testing::TestParamInfo<Packed>& info) {
      std::string name = info.param.file;
      std::replace_if(
          name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
      return name;
    });

TEST(GltfpackOutput, SimplifiedFileReadsWithinTheSourceBox) {
  const Expected<Mesh> source = read_mesh(data_path("eight.off"));
  const Expected<Mesh> packed = read_mesh(data_path("eight_cc_si0.1.glb"));
  ASSERT_TRUE(source.has_value() && packed.has_value()) << packed.status().message();
  EXPECT_GT(packed->triangle_count(), 0u);
  // -si 0.1 asks for a tenth; gltfpack's default error bound (-se 0.01) stops it earlier.
  EXPECT_LT(packed->triangle_count(), source->triangle_count());
  const BoundingBox a = source->bounding_box(), b = packed->bounding_box();
  EXPECT_GE(b.min.x, a.min.x - 1e-3);
  EXPECT_LE(b.max.z, a.max.z + 1e-3);
}

// ---------------------------------------------------------------------------
// Compressed views that lie, break or are cut short.

TEST(GltfMeshopt, CorruptOrLyingViewsAreOneLineErrors) {
  const Glb packed = Glb::parse(read_bytes(data_path("eight_cc.glb")));
  ASSERT_TRUE(read_mesh_from_memory(packed.bytes(), "same.glb").has_value());
  const auto with = [&packed](auto&& edit) {
    Glb copy = packed;
    edit(copy);
    return copy.bytes();
  };
  // The vertex stream cut short by its byteLength, and its header broken.
  expect_bad_input(
      read_mesh_from_memory(with([](Glb& g) { g.meshopt(0)["byteLength"] = 1000; }), "short.glb"),
      "short.glb", "buffer view 0 (EXT_meshopt_compression): corrupt ATTRIBUTES data");
  const std::size_t vertex_start =
      packed.json["bufferViews"][0]["extensions"]["EXT_meshopt_compression"].value("byteOffset",
                                                                                   std::size_t{0});
  expect_bad_input(
      read_mesh_from_memory(with([&](Glb& g) { g.bin[vertex_start] = 0x50; }), "header.glb"),
      "header.glb", "does not know its header");
  // The index stream cut short.
  expect_bad_input(
      read_mesh_from_memory(with([](Glb& g) { g.meshopt(1)["byteLength"] = 100; }), "indices.glb"),
      "indices.glb", "buffer view 1 (EXT_meshopt_compression): corrupt TRIANGLES");
  // Ranges and counts that do not hold.
  expect_bad_input(read_mesh_from_memory(
                       with([](Glb& g) { g.meshopt(0)["byteOffset"] = 1u << 30; }), "range.glb"),
                   "range.glb", "overruns buffer 0");
  expect_bad_input(
      read_mesh_from_memory(with([](Glb& g) { g.meshopt(0)["count"] = 316; }), "count.glb"),
      "count.glb", "decodes 316 elements of 8 bytes but its buffer view holds 2520");
  expect_bad_input(read_mesh_from_memory(with([](Glb& g) {
                                           const std::uint64_t huge =
                                               std::uint64_t{1}
                                               << 30;  // tinygltf keeps ints of 32 bits
                                           g.meshopt(0)["count"] = huge;
                                           g.json["bufferViews"][0]["byteLength"] = huge * 8;
                                           g.json["accessors"][0]["count"] = huge;
                                         }),
                                         "absurd.glb"),
                   "absurd.glb", "cannot be held by");
  expect_bad_input(
      read_mesh_from_memory(with([](Glb& g) { g.meshopt(0)["byteStride"] = 6; }), "stride.glb"),
      "stride.glb", "byteStride 6 but its buffer view 8");
  expect_bad_input(
      read_mesh_from_memory(with([](Glb& g) { g.meshopt(0)["buffer"] = 1; }), "fallback.glb"),
      "fallback.glb",
      "buffer view 0 (EXT_meshopt_compression) refers to buffer 1, a meshopt fallback");
  expect_bad_input(
      read_mesh_from_memory(with([](Glb& g) { g.json["bufferViews"][1].erase("extensions"); }),
                            "plain.glb"),
      "plain.glb",
      "buffer view 1 refers to buffer 1, a meshopt fallback buffer that holds no data");
  expect_bad_input(
      read_mesh_from_memory(with([](Glb& g) { g.meshopt(0).erase("count"); }), "missing.glb"),
      "missing.glb", "has no valid count");
  // Modes and filters ergc cannot read are named with the extension.
  expect_bad_input(
      read_mesh_from_memory(with([](Glb& g) { g.meshopt(1)["mode"] = "STRIPS"; }), "mode.glb"),
      "mode.glb",
      "buffer view 1 (EXT_meshopt_compression) has mode 'STRIPS', which ergc cannot "
      "read");
  expect_bad_input(
      read_mesh_from_memory(with([](Glb& g) { g.meshopt(0)["filter"] = "COLOR"; }), "filter.glb"),
      "filter.glb", "has filter 'COLOR', which ergc cannot read");
  // KHR_meshopt_compression's vertex codec version 1 needs a newer library.
  if (MESHOPTIMIZER_VERSION < 230) {
    expect_bad_input(read_mesh(data_path("eight_cz.glb")), data_path("eight_cz.glb"),
                     "KHR_meshopt_compression): vertex data of codec version 1, which needs "
                     "meshoptimizer 0.23 or later");
  } else {
    EXPECT_TRUE(read_mesh(data_path("eight_cz.glb")).has_value());
  }
}

TEST(GltfMeshopt, EveryByteOfTheCompressedBufferFlippedReadsOrFailsCleanly) {
  const Glb packed = Glb::parse(read_bytes(data_path("eight_cc.glb")));
  int refused = 0;
  for (std::size_t i = 0; i < packed.bin.size(); ++i) {
    Glb copy = packed;
    copy.bin[i] = static_cast<char>(copy.bin[i] ^ 0xa5);
    const Expected<Mesh> result = read_mesh_from_memory(copy.bytes(), "flipped.glb");
    if (!result.has_value()) {
      ++refused;
      ASSERT_EQ(result.status().code(), StatusCode::kBadInput) << result.status().message();
      ASSERT_EQ(result.status().message().find('\n'), std::string::npos);
    }
  }
  // Indices out of range or headers broken catch some of them; the rest
  // decode to other positions.
  EXPECT_GT(refused, 0);
}

TEST(GltfMeshopt, RequiredExtensionsErgcCannotReadAreNamed) {
  for (const char* extension : {"EXT_mesh_gpu_instancing", "VENDOR_unknown_geometry"}) {
    Glb packed = Glb::parse(read_bytes(data_path("eight_cc.glb")));
    packed.json["extensionsUsed"].push_back(extension);
    packed.json["extensionsRequired"].push_back(extension);
    expect_bad_input(read_mesh_from_memory(packed.bytes(), "required.glb"), "required.glb",
                     std::string("requires extension ") + extension + ", which ergc cannot read");
  }
  // Extensions of materials and textures change no triangle.
  Glb packed = Glb::parse(read_bytes(data_path("eight_cc.glb")));
  packed.json["extensionsRequired"].push_back("KHR_texture_basisu");
  packed.json["extensionsRequired"].push_back("KHR_materials_emissive_strength");
  EXPECT_TRUE(read_mesh_from_memory(packed.bytes(), "textures.glb").has_value());
}

}  // namespace
}  // namespace ergc::formats
