// Progressive sketches (format version 4, docs/FORMAT.md "Chunks"): the
// default encode writes the graph and critical sections first, then the
// loop's rounds of intermediate sections in chunks; every prefix of whole
// chunks decodes to the original's genus, and the distances the header
// stores for each prefix are what ergc::compare measures on it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ergc/compare.h"
#include "ergc/decode.h"
#include "ergc/encode.h"
#include "ergc/files.h"
#include "ergc/mesh_io.h"
#include "ergc/sketch_info.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

//! Decodes every prefix of `bytes` (a budget at each chunk's end, and one
//! byte less) and checks its topology, what was read and its stored
//! distances against ergc::compare on `original`. Returns the chunk count.
std::size_t expect_every_prefix_decodes(const Mesh& original, const std::string& bytes,
                                        const std::string& name) {
  auto info = inspect(bytes, name);
  EXPECT_TRUE(info.has_value()) << info.status().message();
  if (!info) return 0;
  const std::vector<ChunkInfo>& chunks = info->container.chunks;
  EXPECT_GE(chunks.size(), 1u);
  EXPECT_EQ(chunks.back().bytes, bytes.size());
  EXPECT_DOUBLE_EQ(chunks.back().hausdorff_rel, info->hausdorff_rel);
  for (std::size_t k = 0; k < chunks.size(); ++k) {
    SCOPED_TRACE(name + ": chunks 0.." + std::to_string(k));
    if (k > 0) {
      EXPECT_GT(chunks[k].bytes, chunks[k - 1].bytes);
    }
    DecodeSettings settings;
    settings.max_bytes = chunks[k].bytes;
    auto decoded = decode(bytes, name, settings);
    EXPECT_TRUE(decoded.has_value()) << decoded.status().message();
    if (!decoded) continue;
    EXPECT_TRUE(decoded->topology_ok);
    EXPECT_EQ(decoded->topology.genus, decoded->original.genus());
    EXPECT_EQ(decoded->topology.components.size(), decoded->original.components());
    EXPECT_EQ(decoded->chunks, chunks.size());
    EXPECT_EQ(decoded->chunks_read, k + 1);
    EXPECT_EQ(decoded->bytes_read, chunks[k].bytes);
    EXPECT_DOUBLE_EQ(decoded->hausdorff_rel, chunks[k].hausdorff_rel);
    EXPECT_DOUBLE_EQ(decoded->mean_rel, chunks[k].mean_rel);
    // The stored distances are ergc::compare's, rounded up to 1e-5.
    CompareSettings compare_settings;
    compare_settings.slices = 8;  // only the distances are looked at
    auto comparison = compare(original, decoded->mesh, compare_settings);
    EXPECT_TRUE(comparison.has_value());
    if (comparison) {
      EXPECT_GE(chunks[k].hausdorff_rel, comparison->hausdorff_rel() - 1e-12);
      EXPECT_LE(chunks[k].hausdorff_rel, comparison->hausdorff_rel() + 1e-5);
      EXPECT_GE(chunks[k].mean_rel, comparison->mean_rel() - 1e-12);
      EXPECT_LE(chunks[k].mean_rel, comparison->mean_rel() + 1e-5);
    }
    // One byte less reads one chunk less; below chunk 0 is a usage error.
    settings.max_bytes = chunks[k].bytes - 1;
    auto shorter = decode(bytes, name, settings);
    if (k == 0) {
      EXPECT_FALSE(shorter.has_value());
      if (!shorter) {
        EXPECT_EQ(shorter.status().code(), StatusCode::kUsage);
        EXPECT_EQ(shorter.status().message(),
                  name + ": a budget of " + std::to_string(chunks[0].bytes - 1) +
                      " bytes is below the " + std::to_string(chunks[0].bytes) +
                      " bytes of the first chunk");
      }
    } else {
      EXPECT_TRUE(shorter.has_value()) << shorter.status().message();
      if (shorter) {
        EXPECT_EQ(shorter->chunks_read, k);
      }
    }
  }
  return chunks.size();
}

TEST(Progressive, EveryPrefixOfAnalyticShapesDecodesToTheirGenus) {
  struct Shape {
    const char* name;
    Mesh mesh;
  };
  std::vector<Shape> shapes = {
      {"genus 3 chain", test::make_genus_chain(3)},
      {"sphere", test::make_sphere(1.0, 24, 48)},
      {"standing torus", test::make_torus(1.0, 0.35, 64, 32, {1, 0, 0})},
  };
  // Under the sanitizers the chain alone (the same code, a third of the time).
  if (test::kSanitizedBuild) shapes.resize(1);
  std::size_t chunks = 0;
  for (const Shape& shape : shapes) {
    EncodeSettings settings;
    settings.max_error = test::kSanitizedBuild ? 0.05 : 0.01;
    auto encoded = encode(shape.mesh, settings);
    ASSERT_TRUE(encoded.has_value()) << encoded.status().message();
    EXPECT_EQ(encoded->report.container.chunks.size(), encoded->report.container.chunks_read);
    chunks += expect_every_prefix_decodes(shape.mesh, encoded->bytes, shape.name);
  }
  // Progressive files, not only single chunks (at the sanitized build's 5 %
  // the loop meets the target in one round on all three).
  if (!test::kSanitizedBuild) {
    EXPECT_GT(chunks, shapes.size());
  }
}

TEST(Progressive, EveryPrefixOfCorpusSketchesDecodesToTheirGenus) {
  if (test::kSanitizedBuild) GTEST_SKIP() << "the loop on corpus meshes: Release suite";
  std::size_t chunks = 0, meshes = 0;
  for (const char* name :
       {"good/eight.off", "good/plate_holes.STL", "good/knot.off", "good/3holes.off"}) {
    const std::string path = test::shared_mesh(name);
    if (path.empty()) GTEST_SKIP() << "no corpus at " << ERGC_SHARED_MESHES;
    auto mesh = read_mesh(path);
    ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
    auto encoded = encode(*mesh);
    ASSERT_TRUE(encoded.has_value()) << encoded.status().message();
    chunks += expect_every_prefix_decodes(*mesh, encoded->bytes, name);
    ++meshes;
  }
  EXPECT_GT(chunks, meshes);
}

// The golden files of versions 4 and 5, written by the default encode: every
// prefix decodes, at the distances the file records (their originals are
// corpus meshes; version 4's are measured on its own ring rule).
TEST(Progressive, EveryPrefixOfTheGoldenFilesDecodes) {
  const struct {
    const char* file;
    const char* original;
  } goldens[] = {
      {"sphere_v4.erg", "good/sphere.off"},       {"torus_v4.erg", "good/torus.STL"},
      {"fertility_v4.erg", "good/fertility.off"}, {"fertility_draco_v4.erg", "good/fertility.off"},
      {"sphere_v5.erg", "good/sphere.off"},       {"torus_v5.erg", "good/torus.STL"},
      {"fertility_v5.erg", "good/fertility.off"}, {"fertility_draco_v5.erg", "good/fertility.off"}};
  for (const auto& g : goldens) {
    // Under the sanitizers one plain and one Draco file cover the code.
    const std::string file = g.file;
    if (test::kSanitizedBuild && file != "sphere_v4.erg" && file != "fertility_draco_v5.erg") {
      continue;
    }
    const std::string path = test::shared_mesh(g.original);
    if (path.empty()) GTEST_SKIP() << "no corpus at " << ERGC_SHARED_MESHES;
    auto mesh = read_mesh(path);
    ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
    auto bytes = read_file(std::string(ERGC_TEST_DATA) + "/" + g.file);
    ASSERT_TRUE(bytes.has_value()) << bytes.status().message();
    expect_every_prefix_decodes(*mesh, *bytes, g.file);
  }
}

}  // namespace
}  // namespace ergc
