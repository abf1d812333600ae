// Every mesh of ../shared/meshes against its MANIFEST row: the readers and the
// topology report (issue 2), and the ERG's invariants (issue 3).
#include <gtest/gtest.h>

#include <algorithm>

#include "core/topology.h"
#include "erg/reeb_graph.h"
#include "ergc/mesh_io.h"
#include "tests/helpers.h"
#include "tests/manifest.h"

namespace ergc {
namespace {

class ClosedCorpus : public testing::TestWithParam<test::ManifestRow> {};

TEST_P(ClosedCorpus, InfoMatchesManifest) {
  const test::ManifestRow& row = GetParam();
  ergc::MeshReadInfo read;
  const auto mesh = ergc::read_mesh(test::shared_mesh(row.file), &read);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  const TopologyReport report = measure_topology(*mesh);
  if (row.all_triangles) {
    EXPECT_EQ(static_cast<long>(report.faces), row.faces);
    EXPECT_EQ(static_cast<long>(report.vertices), row.vertices);
  } else {
    EXPECT_EQ(static_cast<long>(read.polygons), row.faces);
  }
  EXPECT_EQ(static_cast<long>(report.components.size()), row.components);
  EXPECT_EQ(report.closed, row.closed);
  EXPECT_EQ(report.euler, row.euler);
  std::vector<long> genus;
  for (const ComponentTopology& c : report.components) genus.push_back(c.genus.value_or(-1));
  std::sort(genus.begin(), genus.end());
  EXPECT_EQ(genus, row.genus);
}

TEST_P(ClosedCorpus, ErgLoopsEqualGenusInEveryDirectionAndDensity) {
  const test::ManifestRow& row = GetParam();
  auto mesh = ergc::read_mesh(test::shared_mesh(row.file));
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  auto prepared = erg::prepare_mesh(std::move(*mesh));
  ASSERT_TRUE(prepared.has_value()) << prepared.status().message();
  long genus = 0;
  for (long g : row.genus) genus += g;
  std::size_t coarse_nodes = 0, fine_nodes = 0;
  for (Vec3 direction : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
    for (int slices : {8, 32, 128}) {
      GraphSettings options;
      options.direction = direction;
      options.slices = slices;
      const auto graph = erg::build_erg(*prepared, options);
      ASSERT_TRUE(graph.has_value()) << graph.status().message();
      SCOPED_TRACE(testing::Message() << "direction " << direction.x << "," << direction.y << ","
                                      << direction.z << " slices " << slices);
      EXPECT_TRUE(graph->morse_ok());
      EXPECT_EQ(graph->loops(), genus);
      EXPECT_EQ(graph->components.size(), static_cast<std::size_t>(row.components));
      if (slices == 8) coarse_nodes += graph->node_counts().total;
      if (slices == 128) fine_nodes += graph->node_counts().total;
    }
  }
  // Denser slicing sees more (paper Fig. 10). Only over all directions: in one
  // direction a coarse level can cut a bump that falls between fine levels.
  EXPECT_GE(fine_nodes, coarse_nodes);
}

INSTANTIATE_TEST_SUITE_P(Meshes, ClosedCorpus,
                         testing::ValuesIn(test::manifest_rows({"good", "valid"})),
                         test::ManifestRowName());
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ClosedCorpus);

class BadCorpus : public testing::TestWithParam<test::ManifestRow> {};

TEST_P(BadCorpus, MalformedIsRefusedOthersAreMeasured) {
  const test::ManifestRow& row = GetParam();
  const std::string path = test::shared_mesh(row.file);
  const auto mesh = ergc::read_mesh(path);
  if (row.defect == "malformed_file") {
    ASSERT_FALSE(mesh.has_value());
    EXPECT_EQ(mesh.status().code(), StatusCode::kBadInput);
    EXPECT_NE(mesh.status().message().find(path), std::string::npos) << mesh.status().message();
    EXPECT_EQ(mesh.status().message().find('\n'), std::string::npos);
    return;
  }
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  const TopologyReport report = measure_topology(*mesh);
  EXPECT_FALSE(report.is_closed_orientable_manifold());
  EXPECT_FALSE(report.defects().empty());
  const auto prepared = erg::prepare_mesh(*mesh);
  ASSERT_FALSE(prepared.has_value());
  EXPECT_EQ(prepared.status().code(), StatusCode::kTopology);
}

INSTANTIATE_TEST_SUITE_P(Meshes, BadCorpus, testing::ValuesIn(test::manifest_rows({"bad"})),
                         test::ManifestRowName());
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BadCorpus);

}  // namespace
}  // namespace ergc
