// The compact GLB of `ergc decode` (formats/compact_glb.h, issue 19):
// quantized positions, smooth normals, meshopt buffers, read back by ergc's
// own reader (meshoptimizer's decoders) with the shape and topology kept.
#include "formats/compact_glb.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

#include <meshoptimizer.h>

#include <vector>

#include "compare/mesh_distance.h"
#include "core/position_grid.h"
#include "core/topology.h"
#include "ergc/mesh_io.h"
#include "formats/draco_glb.h"
#include "tests/glb_chunks.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

using test::bin_of;
using test::json_of;
using test::le_u32;

bool lists(const nlohmann::json& array, const char* name) {
  for (const auto& v : array)
    if (v == name) return true;
  return false;
}

struct Variant {
  int bits;
  bool normals;
  bool meshopt;
};

TEST(CompactGlb, EveryVariantReadsBackWithTheShapeAndGenus) {
  const Mesh torus = test::make_torus(1.0, 0.35, 48, 24);
  const double extent = torus.bounding_box().extent();
  for (const Variant v :
       {Variant{14, true, true}, Variant{14, false, true}, Variant{16, true, false},
        Variant{12, false, false}, Variant{0, true, true}, Variant{0, false, false}}) {
    SCOPED_TRACE(std::to_string(v.bits) + (v.normals ? " normals" : "") +
                 (v.meshopt ? " meshopt" : ""));
    auto glb = formats::write_compact_glb(torus, {v.bits, v.normals, v.meshopt});
    ASSERT_TRUE(glb.has_value()) << glb.status().message();
    auto back = read_mesh_from_memory(*glb, "compact.glb");
    ASSERT_TRUE(back.has_value()) << back.status().message();
    EXPECT_EQ(back->triangle_count(), torus.triangle_count());
    EXPECT_EQ(back->vertex_count(), torus.vertex_count());
    const TopologyReport topology = measure_topology(*back);
    EXPECT_TRUE(topology.is_closed_orientable_manifold());
    EXPECT_EQ(topology.genus, 1);
    // Half a quantization step per axis at most (float: float rounding).
    const double step = v.bits > 0 ? extent / (std::ldexp(1.0, v.bits) - 1) : 1e-6 * extent;
    auto d = mesh_compare::mesh_distance(torus, *back, 2000);
    ASSERT_TRUE(d.has_value());
    EXPECT_LE(d->hausdorff, 0.5 * std::sqrt(3.0) * step + 1e-12);

    const nlohmann::json gltf = json_of(*glb);
    const nlohmann::json& attributes = gltf["meshes"][0]["primitives"][0]["attributes"];
    EXPECT_EQ(attributes.contains("NORMAL"), v.normals);
    EXPECT_EQ(
        lists(gltf.value("extensionsRequired", nlohmann::json::array()), "EXT_meshopt_compression"),
        v.meshopt);
    EXPECT_EQ(
        lists(gltf.value("extensionsRequired", nlohmann::json::array()), "KHR_mesh_quantization"),
        v.bits > 0 || v.normals);
    if (v.meshopt) {
      ASSERT_EQ(gltf["buffers"].size(), 2u);
      EXPECT_TRUE(gltf["buffers"][1]["extensions"]["EXT_meshopt_compression"]["fallback"]);
      EXPECT_FALSE(gltf["buffers"][1].contains("uri"));
    }
  }
}

TEST(CompactGlb, MeshoptAndQuantizationMakeTheFileSmaller) {
  const Mesh sphere = test::make_sphere(1.0, 48, 96);
  auto plain = formats::write_compact_glb(sphere, {0, true, false});
  auto quantized = formats::write_compact_glb(sphere, {14, true, false});
  auto meshopt = formats::write_compact_glb(sphere, {14, true, true});
  ASSERT_TRUE(plain && quantized && meshopt);
  EXPECT_LT(quantized->size(), plain->size());
  EXPECT_LT(meshopt->size(), quantized->size() / 2);
}

// On a unit sphere the smooth normal of a vertex is nearly its position:
// read the stored bytes and the dequantized positions and compare.
TEST(CompactGlb, NormalsAreUnitBytesPointingOutward) {
  const Mesh sphere = test::make_sphere(1.0, 24, 48);
  auto glb = formats::write_compact_glb(sphere, {14, true, false});
  ASSERT_TRUE(glb.has_value());
  const nlohmann::json gltf = json_of(*glb);
  const std::string bin = bin_of(*glb);
  const nlohmann::json& normal_accessor = gltf["accessors"][1];
  EXPECT_EQ(normal_accessor["componentType"], 5120);
  EXPECT_TRUE(normal_accessor["normalized"]);
  const nlohmann::json& node = gltf["nodes"][0];
  const std::size_t count = normal_accessor["count"];
  const std::size_t position_offset = gltf["bufferViews"][0].value("byteOffset", 0);
  const std::size_t normal_offset = gltf["bufferViews"][1]["byteOffset"];
  double worst_angle = 0, worst_length = 0;
  for (std::size_t i = 0; i < count; ++i) {
    std::uint16_t q[3];
    std::memcpy(q, bin.data() + position_offset + 8 * i, 6);
    std::int8_t b[3];
    std::memcpy(b, bin.data() + normal_offset + 4 * i, 3);
    Vec3 p, n;
    for (int c = 0; c < 3; ++c) {
      const double coordinate =
          node["translation"][c].get<double>() + node["scale"][c].get<double>() * q[c];
      (c == 0 ? p.x : c == 1 ? p.y : p.z) = coordinate;
      (c == 0 ? n.x : c == 1 ? n.y : n.z) = b[c] / 127.0;
    }
    worst_length = std::max(worst_length, std::abs(norm(n) - 1));
    const double cosine = dot(n, p) / (norm(n) * norm(p));
    worst_angle = std::max(worst_angle, std::acos(std::min(1.0, cosine)) * 180 / M_PI);
  }
  EXPECT_LT(worst_length, 0.005);  // the glTF validator's unit-length tolerance
  EXPECT_LT(worst_angle, 2.5);     // smooth: a facet of 7.5-degree rings is up to 3.75 degrees off
}

TEST(CompactGlb, WriteMeshPicksTheWriterAndRefusesOtherFormats) {
  const Mesh torus = test::make_torus(1.0, 0.35, 24, 12);
  const std::string dir = testing::TempDir();
  WriteSettings meshopt;
  meshopt.compression = GlbCompression::kMeshopt;
  meshopt.normals = true;
  meshopt.position_bits = 14;
  ASSERT_TRUE(write_mesh(torus, dir + "/m.glb", meshopt).is_ok());
  auto back = read_mesh(dir + "/m.glb");
  ASSERT_TRUE(back.has_value()) << back.status().message();
  EXPECT_EQ(back->triangle_count(), torus.triangle_count());
  const Status obj = write_mesh(torus, dir + "/m.obj", meshopt);
  EXPECT_EQ(obj.code(), StatusCode::kUsage);
  WriteSettings wide = meshopt;
  wide.position_bits = 17;
  EXPECT_EQ(write_mesh(torus, dir + "/w.glb", wide).code(), StatusCode::kUsage);
  WriteSettings draco;
  draco.compression = GlbCompression::kDraco;
  draco.normals = true;
  ASSERT_TRUE(write_mesh(torus, dir + "/d.glb", draco).is_ok());
  back = read_mesh(dir + "/d.glb");
  ASSERT_TRUE(back.has_value()) << back.status().message();
  EXPECT_EQ(back->triangle_count(), torus.triangle_count());
}

TEST(CompactGlb, DracoCarriesNormalsWhenAsked) {
  const Mesh torus = test::make_torus(1.0, 0.35, 24, 12);
  auto with = formats::write_draco_glb(torus, 14, true);
  auto without = formats::write_draco_glb(torus, 14, false);
  ASSERT_TRUE(with && without);
  const nlohmann::json gltf = json_of(*with);
  const nlohmann::json& primitive = gltf["meshes"][0]["primitives"][0];
  EXPECT_TRUE(primitive["attributes"].contains("NORMAL"));
  EXPECT_TRUE(
      primitive["extensions"]["KHR_draco_mesh_compression"]["attributes"].contains("NORMAL"));
  EXPECT_FALSE(json_of(*without)["meshes"][0]["primitives"][0]["attributes"].contains("NORMAL"));
  EXPECT_GT(with->size(), without->size());
}

// Under meshopt the normals go through its octahedral filter: the view says
// so, and what a client decodes (meshoptimizer's own decoder and filter)
// points where the unfiltered bytes do: each is within about 0.7 degrees of
// the true normal, so within 1.5 of each other.
TEST(CompactGlb, MeshoptNormalsAreOctahedralAndNearTheUnfilteredOnes) {
  const Mesh sphere = test::make_sphere(1.0, 24, 48);
  auto filtered = formats::write_compact_glb(sphere, {14, true, true});
  auto plain = formats::write_compact_glb(sphere, {14, true, false});
  ASSERT_TRUE(filtered && plain);
  const nlohmann::json gltf = json_of(*filtered);
  const nlohmann::json& view = gltf["bufferViews"][1]["extensions"]["EXT_meshopt_compression"];
  EXPECT_EQ(view["filter"], "OCTAHEDRAL");
  EXPECT_EQ(view["byteStride"], 4);
  const std::size_t count = view["count"];
  const std::string bin = bin_of(*filtered);
  std::vector<std::int8_t> decoded(4 * count);
  ASSERT_EQ(meshopt_decodeVertexBuffer(decoded.data(), count, 4,
                                       reinterpret_cast<const unsigned char*>(bin.data()) +
                                           view["byteOffset"].get<std::size_t>(),
                                       view["byteLength"].get<std::size_t>()),
            0);
  meshopt_decodeFilterOct(decoded.data(), count, 4);
  const std::string plain_bin = bin_of(*plain);
  const std::size_t plain_offset = json_of(*plain)["bufferViews"][1]["byteOffset"];
  double worst = 0;
  for (std::size_t i = 0; i < count; ++i) {
    Vec3 a, b;
    for (int c = 0; c < 3; ++c) {
      (c == 0 ? a.x : c == 1 ? a.y : a.z) = decoded[4 * i + c] / 127.0;
      (c == 0   ? b.x
       : c == 1 ? b.y
                : b.z) = static_cast<std::int8_t>(plain_bin[plain_offset + 4 * i + c]) / 127.0;
    }
    const double cosine = dot(a, b) / (norm(a) * norm(b));
    worst = std::max(worst, std::acos(std::min(1.0, cosine)) * 180 / M_PI);
  }
  EXPECT_LT(worst, 1.5);
  EXPECT_LT(filtered->size(),
            formats::write_compact_glb(sphere, {14, false, true})->size() * 3 / 2);
}

// Two vertices a ten-thousandth of the box apart need 14 bits to stay two
// grid points; vertices closer than 16 bits resolve get 16, the most there is.
TEST(PositionGrid, DistinctBitsKeepNearVerticesApart) {
  Mesh mesh = test::make_sphere(1.0, 8, 16);
  EXPECT_EQ(distinct_position_bits(mesh, 10), 10);
  const double extent = mesh.bounding_box().extent();
  mesh.positions.push_back(mesh.positions[5] + Vec3{1e-4 * extent, 0, 0});
  const int bits = distinct_position_bits(mesh, 10);
  EXPECT_GE(std::ldexp(1.0, bits) - 1, 0.5e4);
  EXPECT_LT(std::ldexp(1.0, bits - 1) - 1, 2e4);
  mesh.positions.back() = mesh.positions[5] + Vec3{1e-6 * extent, 0, 0};
  EXPECT_EQ(distinct_position_bits(mesh, 10), 16);
}

}  // namespace
}  // namespace ergc
