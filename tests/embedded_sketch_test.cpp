// The sketch-carrying GLB (ERGC_sketch, issue 19 item 3 and issue 20 item
// 2): the .erg stored byte for byte beside every GLB variant or alone, read
// back, decoded again, and refused with one line when it is corrupt.
#include "ergc/embedded_sketch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "ergc/decode.h"
#include "ergc/files.h"
#include "ergc/mesh_io.h"
#include "ergc/sketch_info.h"
#include "formats/glb_container.h"
#include "tests/cli_runner.h"
#include "tests/glb_chunks.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

using test::read_bytes;
using test::run_ergc;
using test::temp_path;

const std::string kTorus = std::string(ERGC_TEST_DATA) + "/torus_v4.erg";

using test::bin_of;
using test::json_of;
using test::le_u32;

// The GLB with its JSON chunk replaced by `json` (the binary chunk kept).
std::string with_json(const std::string& glb, const nlohmann::json& json) {
  return formats::glb_container(json.dump(), bin_of(glb));
}

bool lists(const nlohmann::json& gltf, const char* key, const char* name) {
  for (const auto& v : gltf.value(key, nlohmann::json::array()))
    if (v == name) return true;
  return false;
}

std::string decoded_torus() { return read_bytes(kTorus); }

struct Variant {
  const char* name;
  GlbCompression compression;
  bool normals;
  SketchEmbedding embedding;
};

constexpr Variant kVariants[] = {
    {"meshopt", GlbCompression::kMeshopt, true, SketchEmbedding::kWithMesh},
    {"meshopt_flat", GlbCompression::kMeshopt, false, SketchEmbedding::kWithMesh},
    {"draco", GlbCompression::kDraco, true, SketchEmbedding::kWithMesh},
    {"draco_flat", GlbCompression::kDraco, false, SketchEmbedding::kWithMesh},
    {"none", GlbCompression::kNone, true, SketchEmbedding::kWithMesh},
    {"none_flat", GlbCompression::kNone, false, SketchEmbedding::kWithMesh},
    {"sketch_only", GlbCompression::kMeshopt, true, SketchEmbedding::kSketchOnly},
};

TEST(EmbeddedSketch, EveryVariantCarriesTheErgByteForByte) {
  const std::string erg = decoded_torus();
  auto decoded = decode(erg, kTorus);
  ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
  for (const Variant& v : kVariants) {
    SCOPED_TRACE(v.name);
    WriteSettings settings;
    settings.compression = v.compression;
    settings.normals = v.normals;
    settings.position_bits = 14;
    settings.sketch_embedding = v.embedding;
    settings.sketch = erg;
    const std::string path = temp_path(std::string("carried_") + v.name + ".glb");
    ASSERT_TRUE(write_mesh(decoded->mesh, path, settings).is_ok());
    const std::string glb = read_bytes(path);
    auto embedded = read_embedded_sketch(glb, path);
    ASSERT_TRUE(embedded.has_value()) << embedded.status().message();
    ASSERT_TRUE(embedded->has_value());
    EXPECT_EQ((*embedded)->bytes, erg);
    EXPECT_EQ((*embedded)->original_genus, 1);
    EXPECT_EQ((*embedded)->original_components, 1u);
    const bool only = v.embedding == SketchEmbedding::kSketchOnly;
    EXPECT_EQ((*embedded)->sketch_only, only);

    // As the shared spec says: buffer 0, 4-byte aligned, no stride, the
    // object on the mesh, required only without a mesh.
    const nlohmann::json gltf = json_of(glb);
    const nlohmann::json& extension = gltf["meshes"][0]["extensions"]["ERGC_sketch"];
    const nlohmann::json& view = gltf["bufferViews"][extension["bufferView"].get<std::size_t>()];
    EXPECT_EQ(view["buffer"], 0);
    EXPECT_EQ(view.value("byteOffset", 0u) % 4, 0u);
    EXPECT_FALSE(view.contains("byteStride"));
    EXPECT_EQ(extension["byteLength"], erg.size());
    EXPECT_EQ(extension["originalGenus"], 1);
    EXPECT_EQ(extension["originalComponents"], 1);
    EXPECT_TRUE(lists(gltf, "extensionsUsed", "ERGC_sketch"));
    EXPECT_EQ(lists(gltf, "extensionsRequired", "ERGC_sketch"), only);

    // The mesh reads as it would without the sketch; the sketch-only file
    // has none, and says so.
    auto mesh = read_mesh_from_memory(glb, path);
    if (only) {
      ASSERT_FALSE(mesh.has_value());
      EXPECT_EQ(mesh.status().code(), StatusCode::kBadInput);
      EXPECT_NE(mesh.status().message().find("ERGC_sketch required"), std::string::npos)
          << mesh.status().message();
      const nlohmann::json& primitive = gltf["meshes"][0]["primitives"][0];
      EXPECT_EQ(primitive["mode"], 4);
      EXPECT_FALSE(gltf["accessors"][0].contains("bufferView"));
      EXPECT_EQ(gltf["accessors"][0]["count"], 3);
      // The JSON (490 B measured, docs/extensions/ERGC_sketch) is all the
      // file adds to the sketch, with the GLB framing and padding.
      EXPECT_LE(glb.size(), erg.size() + 28 + 3 + 500) << glb.size();
    } else {
      ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
      EXPECT_EQ(mesh->triangle_count(), decoded->mesh.triangle_count());
    }

    // Decoding the GLB decodes its sketch: the very surface of the .erg.
    auto again = decode(glb, path);
    ASSERT_TRUE(again.has_value()) << again.status().message();
    EXPECT_EQ(again->mesh.positions, decoded->mesh.positions);
    EXPECT_EQ(again->mesh.triangles, decoded->mesh.triangles);
    EXPECT_TRUE(again->topology_ok);
    std::filesystem::remove(path);
  }
}

TEST(EmbeddedSketch, AGlbWithoutTheExtensionHasNoSketchAndDoesNotDecode) {
  const std::string path = temp_path("plain_torus.glb");
  WriteSettings settings;
  settings.compression = GlbCompression::kMeshopt;
  ASSERT_TRUE(write_mesh(test::make_torus(), path, settings).is_ok());
  const std::string glb = read_bytes(path);
  auto embedded = read_embedded_sketch(glb, path);
  ASSERT_TRUE(embedded.has_value()) << embedded.status().message();
  EXPECT_FALSE(embedded->has_value());
  auto decoded = decode(glb, path);
  ASSERT_FALSE(decoded.has_value());
  EXPECT_EQ(decoded.status().code(), StatusCode::kBadInput);
  EXPECT_NE(decoded.status().message().find("no ERGC_sketch"), std::string::npos);
  // A sketch goes into a .glb only, and must be one.
  settings.sketch_embedding = SketchEmbedding::kWithMesh;
  settings.sketch = "not a sketch";
  EXPECT_EQ(write_mesh(test::make_torus(), path, settings).code(), StatusCode::kBadInput);
  const std::string erg = decoded_torus();
  settings.sketch = erg;
  EXPECT_EQ(write_mesh(test::make_torus(), temp_path("x.obj"), settings).code(),
            StatusCode::kUsage);
  std::filesystem::remove(path);
}

// A v4 sketch cut at whole chunks: the bytes the GLB carries are a file of
// their own that decodes to what the budget decodes.
TEST(EmbeddedSketch, APrefixWithinABudgetIsAFileOfItsOwn) {
  const std::string erg = decoded_torus();
  auto info = inspect(erg, kTorus);
  ASSERT_TRUE(info.has_value()) << info.status().message();
  const std::vector<ChunkInfo>& chunks = info->container.chunks;
  ASSERT_GT(chunks.size(), 1u);
  for (std::size_t k = 0; k < chunks.size(); ++k) {
    SCOPED_TRACE(k);
    DecodeSettings budget;
    budget.max_bytes = chunks[k].bytes;
    auto prefix = sketch_within_budget(erg, kTorus, budget.max_bytes);
    ASSERT_TRUE(prefix.has_value()) << prefix.status().message();
    if (k + 1 == chunks.size()) {
      EXPECT_EQ(*prefix, erg);  // every chunk fits: the file itself
      continue;
    }
    EXPECT_LT(prefix->size(), erg.size());
    auto prefix_info = inspect(*prefix, "prefix.erg");
    ASSERT_TRUE(prefix_info.has_value()) << prefix_info.status().message();
    EXPECT_EQ(prefix_info->container.chunks.size(), k + 1);
    EXPECT_EQ(prefix_info->hausdorff_rel, chunks[k].hausdorff_rel);
    auto whole = decode(*prefix, "prefix.erg");
    auto cut = decode(erg, kTorus, budget);
    ASSERT_TRUE(whole.has_value() && cut.has_value());
    EXPECT_EQ(whole->mesh.positions, cut->mesh.positions);
    EXPECT_EQ(whole->mesh.triangles, cut->mesh.triangles);
  }
  auto unbudgeted = sketch_within_budget(erg, kTorus, 0);
  ASSERT_TRUE(unbudgeted.has_value());
  EXPECT_EQ(*unbudgeted, erg);
  EXPECT_EQ(sketch_within_budget(erg, kTorus, 10).status().code(), StatusCode::kUsage);
}

// Damaged files, each refused by the library with kBadInput and by every
// verb with exit 3, one line naming the file, and no output left.
TEST(EmbeddedSketch, CorruptCarriedSketchesAreRefusedWithOneLine) {
  const std::string glb_path = temp_path("intact.glb");
  ASSERT_EQ(run_ergc("decode " + kTorus + " -o " + glb_path + " --embed-sketch").exit_code, 0);
  const std::string glb = read_bytes(glb_path);
  const nlohmann::json gltf = json_of(glb);
  const std::size_t view_index = gltf["meshes"][0]["extensions"]["ERGC_sketch"]["bufferView"];
  const std::size_t offset = gltf["bufferViews"][view_index]["byteOffset"];
  const std::size_t length = gltf["bufferViews"][view_index]["byteLength"];

  std::vector<std::pair<std::string, std::string>> damaged;
  {
    nlohmann::json j = gltf;
    j["bufferViews"][view_index]["byteOffset"] = bin_of(glb).size();  // past the end
    damaged.emplace_back("past_the_end", with_json(glb, j));
  }
  {
    nlohmann::json j = gltf;
    j["meshes"][0]["extensions"]["ERGC_sketch"]["bufferView"] = 99;
    damaged.emplace_back("no_such_view", with_json(glb, j));
  }
  {
    nlohmann::json j = gltf;  // a truncated sketch, consistently declared
    j["bufferViews"][view_index]["byteLength"] = length - 7;
    j["meshes"][0]["extensions"]["ERGC_sketch"]["byteLength"] = length - 7;
    damaged.emplace_back("truncated", with_json(glb, j));
  }
  {
    nlohmann::json j = gltf;
    j["meshes"][0]["extensions"]["ERGC_sketch"]["originalGenus"] = 2;
    damaged.emplace_back("wrong_genus", with_json(glb, j));
  }
  {
    std::string flipped = glb;
    const std::size_t bin_start = 20 + le_u32(glb, 12) + 8;
    flipped[bin_start + offset + length / 2] ^= 0x10;
    damaged.emplace_back("bit_flip", flipped);
  }
  for (const auto& [name, bytes] : damaged) {
    SCOPED_TRACE(name);
    const std::string path = temp_path("damaged_" + name + ".glb");
    ASSERT_TRUE(write_file(path, bytes).is_ok());
    auto embedded = read_embedded_sketch(bytes, path);
    ASSERT_FALSE(embedded.has_value());
    EXPECT_EQ(embedded.status().code(), StatusCode::kBadInput);
    const std::string out = temp_path("damaged_" + name + ".obj");
    for (const std::string& verb :
         {"info " + path, "info " + path + " --json", "decode " + path + " -o " + out,
          "compare " + path + " " + path}) {
      const test::CommandResult run = run_ergc(verb);
      EXPECT_EQ(run.exit_code, 3) << verb;
      EXPECT_EQ(run.err.rfind("ergc: error: " + path + ":", 0), 0u) << run.err;
      EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
      EXPECT_FALSE(std::filesystem::exists(out));
    }
    std::filesystem::remove(path);
  }
  std::filesystem::remove(glb_path);
}

TEST(EmbeddedSketchCli, DecodeInfoAndCompareReadTheCarriedSketch) {
  const std::string embed = temp_path("cli_embed.glb"), only = temp_path("cli_only.glb");
  const test::CommandResult with_mesh =
      run_ergc("decode " + kTorus + " -o " + embed + " --embed-sketch --max-error 0 --json");
  ASSERT_EQ(with_mesh.exit_code, 0) << with_mesh.err;
  const std::size_t erg_bytes = std::filesystem::file_size(kTorus);
  EXPECT_EQ(nlohmann::json::parse(with_mesh.out)["embedded_sketch_bytes"], erg_bytes);
  ASSERT_EQ(run_ergc("decode " + kTorus + " -o " + only + " --sketch-only").exit_code, 0);

  // info: the sketch as `info X.erg` reports it, plus the mesh when there is one.
  const auto erg_info = nlohmann::json::parse(run_ergc("info " + kTorus + " --json").out);
  for (const std::string& path : {embed, only}) {
    SCOPED_TRACE(path);
    const test::CommandResult info = run_ergc("info " + path + " --json");
    ASSERT_EQ(info.exit_code, 0) << info.err;
    const auto json = nlohmann::json::parse(info.out);
    const auto& sketch = json["sketch"];
    EXPECT_EQ(sketch["bytes"], erg_bytes);
    EXPECT_EQ(sketch["format_version"], 4);  // torus_v4.erg, carried as it is
    EXPECT_EQ(sketch["original_genus"], 1);
    EXPECT_EQ(sketch["original_components"], 1);
    for (const char* key : {"chunks", "chunk_count", "max_error", "hausdorff_rel", "nodes", "arcs",
                            "levels", "genus", "components"}) {
      EXPECT_EQ(sketch[key], erg_info[key]) << key;
    }
    EXPECT_EQ(json.contains("genus"), path == embed);  // the mesh report
    EXPECT_EQ(run_ergc("info " + path).exit_code, 0);
  }

  // decode X.glb decodes the sketch: the same OBJ as from the .erg.
  const std::string from_erg = temp_path("from_erg.obj"), from_glb = temp_path("from_glb.obj");
  ASSERT_EQ(run_ergc("decode " + kTorus + " -o " + from_erg).exit_code, 0);
  for (const std::string& path : {embed, only}) {
    ASSERT_EQ(run_ergc("decode " + path + " -o " + from_glb).exit_code, 0);
    EXPECT_EQ(read_bytes(from_glb), read_bytes(from_erg)) << path;
    // Re-embedding what a GLB carries carries the same bytes.
    const std::string again = temp_path("again.glb");
    ASSERT_EQ(run_ergc("decode " + path + " -o " + again + " --sketch-only").exit_code, 0);
    auto carried = read_embedded_sketch(read_bytes(again), again);
    ASSERT_TRUE(carried.has_value() && carried->has_value());
    EXPECT_EQ((*carried)->bytes, read_bytes(kTorus));
    std::filesystem::remove(again);
  }

  // compare: the mesh in the file, or the decoded sketch of a sketch-only one.
  for (const std::string& path : {embed, only}) {
    const test::CommandResult compared =
        run_ergc("compare " + from_erg + " " + path + " --json --require-same-topology");
    ASSERT_EQ(compared.exit_code, 0) << compared.err;
    const auto json = nlohmann::json::parse(compared.out);
    EXPECT_EQ(json["topology_equal"], true);
    // The sketch-only surface is the .erg's own; the mesh, every triangle
    // kept, is quantized.
    EXPECT_LE(json["hausdorff_rel"].get<double>(), path == only ? 1e-12 : 1e-3) << path;
  }

  // --max-bytes: the GLB carries the prefix that was decoded.
  const auto chunk0 = erg_info["chunks"][0]["bytes"].get<std::size_t>();
  const std::string cut = temp_path("cli_cut.glb");
  ASSERT_EQ(run_ergc("decode " + kTorus + " -o " + cut + " --sketch-only --max-bytes " +
                     std::to_string(chunk0))
                .exit_code,
            0);
  const auto cut_info = nlohmann::json::parse(run_ergc("info " + cut + " --json").out);
  EXPECT_EQ(cut_info["sketch"]["chunk_count"], 1);
  EXPECT_EQ(cut_info["sketch"]["hausdorff_rel"], erg_info["chunks"][0]["hausdorff_rel"]);

  // Usage: exclusive, .glb only, and --sketch-only takes no mesh option.
  for (const std::string& bad :
       {"-o " + embed + " --embed-sketch --sketch-only", "-o " + from_glb + " --embed-sketch",
        "-o " + temp_path("x.gltf") + " --sketch-only", "-o " + only + " --sketch-only --draco",
        "-o " + only + " --sketch-only --no-normals",
        "-o " + only + " --sketch-only --compress none",
        "-o " + only + " --sketch-only --triangles 100"}) {
    const test::CommandResult run = run_ergc("decode " + kTorus + " " + bad);
    EXPECT_EQ(run.exit_code, 2) << bad;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  }
  for (const std::string& path : {embed, only, from_erg, from_glb, cut}) {
    std::filesystem::remove(path);
  }
}

}  // namespace
}  // namespace ergc
