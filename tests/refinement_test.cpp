// Level refinement: which regions get a level, and what slicing is left.
#include "erg/refinement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "erg/levels.h"
#include "tests/helpers.h"

namespace ergc::erg {
namespace {

const Vec3 kUp{0, 0, 1};

Expected<RefinedSlicing> refine(const Mesh& mesh, std::vector<double> levels) {
  auto prepared = prepare_mesh(mesh);
  EXPECT_TRUE(prepared.has_value()) << prepared.status().message();
  return slice_and_refine(*prepared, measure_heights(prepared->mesh, kUp), std::move(levels));
}

Expected<RefinedSlicing> refine_uniform(const Mesh& mesh, int slices) {
  auto prepared = prepare_mesh(mesh);
  EXPECT_TRUE(prepared.has_value()) << prepared.status().message();
  const VertexHeights h = measure_heights(prepared->mesh, kUp);
  std::vector<double> levels = place_levels(uniform_levels(h.min, h.max, slices), h.heights,
                                            h.referenced, h.min, h.max, nullptr);
  return slice_and_refine(*prepared, h, std::move(levels));
}

// What refinement promises of its result.
void expect_refined(const RefinedSlicing& slicing, std::size_t initial_levels) {
  EXPECT_EQ(slicing.levels.size(), initial_levels + slicing.added_levels);
  EXPECT_TRUE(std::is_sorted(slicing.levels.begin(), slicing.levels.end()));
  for (const Region& region : slicing.regions.regions) {
    EXPECT_EQ(region.genus(), 0);
    EXPECT_FALSE(region.contours.empty());
    EXPECT_FALSE(needs_refinement(region));
  }
}

Region region_with(std::size_t vertices, std::size_t edges, std::size_t faces, std::size_t loops) {
  Region region;
  region.vertices = vertices;
  region.edges = edges;
  region.faces = faces;
  for (std::uint32_t c = 0; c < loops; ++c) region.contours.push_back(c);
  return region;
}

TEST(Refinement, RegionsWithAHandleOrWithoutBoundaryNeedALevel) {
  // Counts (V, E, F, loops) with the Euler characteristic of each surface;
  // genus = (2 - loops - Euler) / 2.
  EXPECT_FALSE(needs_refinement(region_with(8, 16, 8, 2)));  // annulus: Euler 0
  EXPECT_FALSE(needs_refinement(region_with(5, 8, 4, 1)));   // disc: Euler 1
  EXPECT_FALSE(needs_refinement(region_with(6, 12, 5, 3)));  // pair of pants: Euler -1
  EXPECT_TRUE(needs_refinement(region_with(8, 18, 8, 2)));   // torus minus two discs: Euler -2
  EXPECT_TRUE(needs_refinement(region_with(4, 6, 4, 0)));    // a whole sphere: no boundary
}

TEST(Refinement, UprightTorusAtTwoSlicesGetsALevelThroughItsHole) {
  // Both levels miss the hole (it spans heights -0.65 to 0.65): the middle
  // region is a torus minus two discs.
  const auto slicing = refine_uniform(test::make_torus(1.0, 0.35, 64, 32, {1, 0, 0}), 2);
  ASSERT_TRUE(slicing.has_value()) << slicing.status().message();
  expect_refined(*slicing, 2);
  EXPECT_EQ(slicing->added_levels, 1);
  ASSERT_EQ(slicing->levels.size(), 3u);
  EXPECT_NEAR(slicing->levels[1], 0.0, 1e-9);  // the median of a symmetric region
  // Min, two saddles (each between a level and the new one), max.
  EXPECT_EQ(slicing->regions.regions.size(), 4u);
  EXPECT_EQ(slicing->contours.contours.size(), 4u);
}

TEST(Refinement, UprightTorusAtALevelAboveItsHoleGetsOneMore) {
  const auto slicing = refine(test::make_torus(1.0, 0.35, 64, 32, {1, 0, 0}), {1.0});
  ASSERT_TRUE(slicing.has_value()) << slicing.status().message();
  expect_refined(*slicing, 1);
  EXPECT_EQ(slicing->added_levels, 1);
  ASSERT_EQ(slicing->levels.size(), 2u);
  EXPECT_LT(slicing->levels[0], 0.65);  // through the hole
  EXPECT_EQ(slicing->levels[1], 1.0);   // the given level is kept
}

TEST(Refinement, FlatTorusNeverNeedsALevel) {
  // Lying flat, every slab holds annuli and bands, never a handle.
  for (int slices : {1, 2, 3, 4, 16}) {
    const auto slicing = refine_uniform(test::make_torus(), slices);
    ASSERT_TRUE(slicing.has_value()) << slicing.status().message();
    expect_refined(*slicing, slices);
    EXPECT_EQ(slicing->added_levels, 0) << slices;
    EXPECT_EQ(slicing->regions.regions.size(), 2u * slices) << slices;
  }
}

TEST(Refinement, ComponentInsideOneSlabGetsALevelThroughIt) {
  Mesh mesh = test::make_sphere(1.0, 16, 32);
  test::append(mesh, test::make_sphere(0.01, 8, 16, {3, 0, 0.004}));  // z in [-0.006, 0.014]
  const auto slicing = refine_uniform(mesh, 8);  // levels 0.25 apart, none through it
  ASSERT_TRUE(slicing.has_value()) << slicing.status().message();
  expect_refined(*slicing, 8);
  EXPECT_EQ(slicing->added_levels, 1);
  EXPECT_EQ(std::count_if(slicing->levels.begin(), slicing->levels.end(),
                          [](double level) { return level > -0.006 && level < 0.014; }),
            1);
}

TEST(Refinement, ComponentLyingFlatInALevelPlaneIsRefusedInLibraryTerms) {
  // A closed, zero-volume "pillow" beside a sphere: two triangles back to back.
  Mesh mesh = test::make_sphere(1.0, 8, 16);
  const auto base = static_cast<VertexIndex>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {{3, 0, 0.25}, {4, 0, 0.25}, {3, 1, 0.25}});
  mesh.triangles.push_back({base, base + 1, base + 2});
  mesh.triangles.push_back({base, base + 2, base + 1});
  const auto slicing = refine_uniform(mesh, 8);
  ASSERT_FALSE(slicing.has_value());
  EXPECT_EQ(slicing.status().code(), StatusCode::kTopology);
  const std::string& message = slicing.status().message();
  EXPECT_NE(message.find("component 1 lies flat in the plane at height 0.25"), std::string::npos)
      << message;
  EXPECT_NE(message.find("choose another direction"), std::string::npos) << message;
  EXPECT_EQ(message.find("--"), std::string::npos) << message;
}

}  // namespace
}  // namespace ergc::erg
