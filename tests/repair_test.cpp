#include "ergc/repair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "container/container.h"
#include "core/topology.h"
#include "decoder/reconstruction.h"
#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "ergc/mesh_io.h"
#include "tests/helpers.h"
#include "tests/manifest.h"

namespace ergc::repair {
namespace {

TopologyReport repaired_topology(const Mesh& mesh, RepairReport* report) {
  const auto repaired = repair_mesh(mesh, report);
  EXPECT_TRUE(repaired.has_value()) << repaired.status().message();
  return repaired ? measure_topology(*repaired) : TopologyReport{};
}

TEST(Repair, HolesAreFilled) {
  Mesh torus = test::make_torus(1.0, 0.35, 48, 24);
  torus.triangles.erase(torus.triangles.begin() + 100, torus.triangles.begin() + 104);
  torus.triangles.erase(torus.triangles.begin() + 900);
  RepairReport report;
  const TopologyReport after = repaired_topology(torus, &report);
  EXPECT_TRUE(after.is_closed_orientable_manifold());
  EXPECT_EQ(after.genus, 1);
  EXPECT_EQ(report.holes_filled, 2u);
  EXPECT_GT(report.hole_faces_added, 0u);
}

TEST(Repair, UnweldedSoupOfASphereIsWeldedShut) {
  const Mesh sphere = test::make_sphere(1.0, 8, 16);
  Mesh soup;
  for (const Triangle& t : sphere.triangles) {
    const auto base = static_cast<VertexIndex>(soup.positions.size());
    for (VertexIndex v : t) soup.positions.push_back(sphere.positions[v]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  RepairReport report;
  const TopologyReport after = repaired_topology(soup, &report);
  EXPECT_TRUE(after.is_closed_orientable_manifold());
  EXPECT_EQ(after.vertices, sphere.positions.size());
  EXPECT_EQ(report.welded_vertices, soup.positions.size() - sphere.positions.size());
}

TEST(Repair, DuplicatesAndDegeneratesAreDropped) {
  Mesh mesh = test::make_sphere(1.0, 8, 16);
  mesh.triangles.push_back(mesh.triangles[3]);
  mesh.triangles.push_back({4, 4, 5});
  RepairReport report;
  const TopologyReport after = repaired_topology(mesh, &report);
  EXPECT_TRUE(after.is_closed_orientable_manifold());
  EXPECT_EQ(report.duplicate_faces_removed, 1u);
  EXPECT_EQ(report.degenerate_faces_removed, 1u);
}

TEST(Repair, FlippedFacesAreReoriented) {
  Mesh mesh = test::make_torus(1.0, 0.35, 32, 16);
  for (std::size_t t = 0; t < mesh.triangles.size(); t += 5)
    std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
  RepairReport report;
  const TopologyReport after = repaired_topology(mesh, &report);
  EXPECT_TRUE(after.consistently_oriented);
  EXPECT_GT(report.flipped_faces, 0u);
}

TEST(Repair, HighValenceVerticesWithAHoleAndFlippedFaces) {
  // The apexes have valence 20,000: CGAL's soup orientation and soup-to-mesh
  // conversion are quadratic there, so repair builds the surface itself.
  const std::size_t n = 20000;
  Mesh mesh = test::make_bipyramid(n);
  // A hole at the top apex: two of its neighbouring triangles (2 and 4) removed.
  mesh.triangles.erase(mesh.triangles.begin() + 4);
  mesh.triangles.erase(mesh.triangles.begin() + 2);
  std::size_t flipped = 0;
  for (std::size_t t = 3; t < mesh.triangles.size(); t += 7, ++flipped) {
    std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
  }
  std::shuffle(mesh.triangles.begin() + 1, mesh.triangles.end(), std::mt19937(11));
  RepairReport report;
  const TopologyReport after = repaired_topology(mesh, &report);
  EXPECT_TRUE(after.is_closed_orientable_manifold());
  EXPECT_EQ(after.genus, 0);
  EXPECT_EQ(report.flipped_faces, flipped);  // triangle 0 keeps its winding, so do the unflipped
  EXPECT_EQ(report.holes_filled, 1u);
  EXPECT_EQ(report.nonmanifold_vertices_split, 0u);
}

TEST(Repair, MoebiusBandAndSoupAreRefused) {
  Mesh moebius;
  const int n = 16;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.14159265358979 * i / n;
    for (int s : {-1, 1}) {
      const double w = 0.3 * s;
      moebius.positions.push_back({(1 + w * std::cos(a / 2)) * std::cos(a),
                                   (1 + w * std::cos(a / 2)) * std::sin(a), w * std::sin(a / 2)});
    }
  }
  for (int i = 0; i < n; ++i) {
    VertexIndex a0 = 2 * i, a1 = 2 * i + 1, b0 = 2 * ((i + 1) % n), b1 = 2 * ((i + 1) % n) + 1;
    if (i == n - 1) std::swap(b0, b1);
    moebius.triangles.push_back({a0, b0, b1});
    moebius.triangles.push_back({a0, b1, a1});
  }
  auto result = repair_mesh(moebius);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.status().code(), StatusCode::kTopology);
  EXPECT_NE(result.status().message().find("orientable"), std::string::npos);

  Mesh soup;
  for (int i = 0; i < 20; ++i) {
    const auto base = static_cast<VertexIndex>(soup.positions.size());
    soup.positions.insert(soup.positions.end(),
                          {{3.0 * i, 0, 0}, {3.0 * i + 1, 0, 0}, {3.0 * i, 1, 0}});
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  result = repair_mesh(soup);
  ASSERT_FALSE(result.has_value());
  EXPECT_NE(result.status().message().find("soup"), std::string::npos);
}

// Every open or pinched corpus mesh either repairs into a closed surface whose
// ERG keeps its genus, or is one of the two refusals.
class RepairCorpus : public testing::TestWithParam<test::ManifestRow> {};

TEST_P(RepairCorpus, RepairsOrRefuses) {
  const test::ManifestRow& row = GetParam();
  const auto mesh = ergc::read_mesh(test::shared_mesh(row.file));
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  RepairReport report;
  const auto repaired = repair_mesh(*mesh, &report);
  if (row.defect == "non_orientable" || row.defect == "triangle_soup") {
    ASSERT_FALSE(repaired.has_value());
    EXPECT_EQ(repaired.status().code(), StatusCode::kTopology);
    return;
  }
  ASSERT_TRUE(repaired.has_value()) << repaired.status().message();
  auto prepared = erg::prepare_mesh(*repaired);
  ASSERT_TRUE(prepared.has_value()) << prepared.status().message();
  // Filled non-manifold joints can leave a flat, zero-volume component: no
  // level cuts it along a direction it lies across, so take the first
  // direction that works, and there must be one.
  bool built = false;
  for (Vec3 d : {Vec3{0, 0, 1}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 2, 3}}) {
    GraphSettings options;
    options.direction = d;
    const auto graph = erg::build_erg(*prepared, options);
    if (!graph) {
      EXPECT_EQ(graph.status().code(), StatusCode::kTopology) << graph.status().message();
      continue;
    }
    EXPECT_TRUE(graph->morse_ok());
    EXPECT_EQ(graph->loops(), *prepared->topology.genus);
    built = true;
    // And the sketch of what repair made decodes to its topology: zero-volume
    // components gave two-point contours, which the writer refused (exit 1).
    // The decoder's corpus suite covers the big meshes.
    if (prepared->mesh.triangles.size() > (test::kSanitizedBuild ? 20000u : 200000u)) break;
    const Sketch sketch = encoder::encode_graph(*graph, prepared->topology, {});
    const auto bytes = container::encode_sketch(sketch, {});
    ASSERT_TRUE(bytes.has_value()) << bytes.status().message();
    const auto read = container::decode_sketch(*bytes, row.file + ".erg");
    ASSERT_TRUE(read.has_value()) << read.status().message();
    const auto decoded = decoder::decode_surface(*read);
    ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
    EXPECT_TRUE(decoder::check_topology(*decoded, read->original).ok);
    break;
  }
  EXPECT_TRUE(built);
}

// Malformed files never reach repair: the readers refuse them (corpus_test).
std::vector<test::ManifestRow> repairable_rows() {
  std::vector<test::ManifestRow> rows = test::manifest_rows({"bad"});
  rows.erase(
      std::remove_if(rows.begin(), rows.end(),
                     [](const test::ManifestRow& r) { return r.defect == "malformed_file"; }),
      rows.end());
  return rows;
}

INSTANTIATE_TEST_SUITE_P(Meshes, RepairCorpus, testing::ValuesIn(repairable_rows()),
                         test::ManifestRowName());
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(RepairCorpus);

}  // namespace
}  // namespace ergc::repair
