// Whether triangles cross, where, and where contours of one level meet
// (decoder/patch_crossing.h).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "decoder/patch_crossing.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

TEST(PatchCrossing, PiercingTrianglesCrossAndNeighboursDoNot) {
  // A unit triangle in z = 0, one that pierces it, one beside it sharing an
  // edge, and one above it.
  const std::vector<Vec3> positions{{0, 0, 0},     {1, 0, 0},     {0, 1, 0}, {0.2, 0.2, -1},
                                    {0.2, 0.2, 1}, {0.8, 0.8, 0}, {1, 1, 0}, {0, 0, 1},
                                    {1, 0, 1},     {0, 1, 1}};
  const std::vector<Triangle> flat{{0, 1, 2}}, piercing{{3, 4, 5}}, beside{{1, 6, 2}},
      above{{7, 8, 9}};
  EXPECT_TRUE(decoder::patch_crosses(positions, flat, piercing));
  EXPECT_FALSE(decoder::patch_crosses(positions, flat, beside));
  EXPECT_FALSE(decoder::patch_crosses(positions, flat, above));
  // Within the patch itself, too.
  EXPECT_TRUE(decoder::patch_crosses(positions, std::vector<Triangle>{{0, 1, 2}, {3, 4, 5}}, {}));
}

TEST(PatchCrossing, CrossingPointsAreTheMiddlesOfWhereTrianglesMeet) {
  // The piercing triangle of the test above meets the flat one along
  // (0.2, 0.2, 0)-(0.5, 0.5, 0): where one of its edges passes through the
  // flat triangle, and where the flat triangle's long edge passes through it.
  const std::vector<Vec3> positions{{0, 0, 0},      {1, 0, 0},     {0, 1, 0},
                                    {0.2, 0.2, -1}, {0.2, 0.2, 1}, {0.8, 0.8, 0},
                                    {1, 1, 0},      {0, 0, 1},     {1, 0, 1}};
  const std::vector<Vec3> points =
      decoder::crossing_points(positions, std::vector<Triangle>{{0, 1, 2}, {3, 4, 5}});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_LT(norm(points[0] - Vec3{0.35, 0.35, 0}), 1e-12);
  EXPECT_TRUE(
      decoder::crossing_points(positions, std::vector<Triangle>{{0, 1, 2}, {1, 6, 2}}).empty());
}

// Two unit cubes 0.0005 apart face to face: within a gap of 0.001 their
// facing sides touch and nothing else does; within 0.0001, or as one part,
// nothing does.
TEST(PatchCrossing, ContactPointsAreWherePartsComeWithinTheGap) {
  Mesh mesh = test::make_box({0, 0, 0}, {1, 1, 1}, 2);
  std::vector<std::uint32_t> part(mesh.triangles.size(), 0);
  test::append(mesh, test::make_box({1.0005, 0, 0}, {2.0005, 1, 1}, 2));
  part.resize(mesh.triangles.size(), 1);
  const std::vector<Vec3> touching =
      decoder::contact_points(mesh.positions, mesh.triangles, part, 0.001);
  ASSERT_FALSE(touching.empty());
  for (const Vec3& p : touching) EXPECT_TRUE(p.x == 1 || p.x == 1.0005) << p.x;
  EXPECT_TRUE(decoder::contact_points(mesh.positions, mesh.triangles, part, 0.0001).empty());
  const std::vector<std::uint32_t> one_part(mesh.triangles.size(), 0);
  EXPECT_TRUE(decoder::contact_points(mesh.positions, mesh.triangles, one_part, 0.001).empty());
}

TEST(PatchCrossing, FoldsAtASharedVertexOrEdgeCrossAsCgalSays) {
  // A unit triangle in z = 0; one sharing its corner 0 whose far edge
  // pierces it; one sharing corner 0 that rises away; one sharing edge 0-1
  // folded flat onto it, and one sharing that edge on the other side.
  const std::vector<Vec3> positions{{0, 0, 0},       {1, 0, 0},     {0, 1, 0},
                                    {0.3, 0.3, -1},  {0.3, 0.3, 1}, {-0.5, -0.2, 1},
                                    {-0.2, -0.5, 1}, {0.4, 0.2, 0}, {0.4, -0.5, 0}};
  const std::vector<Triangle> flat{{0, 1, 2}};
  EXPECT_TRUE(decoder::patch_crosses(positions, flat, std::vector<Triangle>{{0, 3, 4}}));
  EXPECT_FALSE(decoder::patch_crosses(positions, flat, std::vector<Triangle>{{0, 5, 6}}));
  EXPECT_TRUE(decoder::patch_crosses(positions, flat, std::vector<Triangle>{{1, 0, 7}}));
  EXPECT_FALSE(decoder::patch_crosses(positions, flat, std::vector<Triangle>{{1, 0, 8}}));
  // crossing_triangles names both of a crossing pair, and only pairs with a subject.
  const std::vector<Triangle> soup{{0, 1, 2}, {0, 3, 4}, {0, 5, 6}};
  EXPECT_EQ(decoder::crossing_triangles(positions, soup, {true, true, true}),
            (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(decoder::crossing_triangles(positions, soup, {false, false, true}).empty());
}

TEST(PatchCrossing, LoopCrossingsAreWhereTwoMeetOrOneMeetsItself) {
  using Loop = std::vector<std::array<double, 2>>;
  const Loop square{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, inner{{0.5, 0.5}, {1, 0.5}, {1, 1}},
      overlapping{{1, 1}, {3, 1}, {3, 3}, {1, 3}}, apart{{5, 5}, {6, 5}, {6, 6}},
      figure_eight{{0, 0}, {2, 2}, {2, 0}, {0, 2}}, touching{{2, 0}, {3, 0}, {3, 1}};
  EXPECT_TRUE(decoder::loop_crossings(std::vector<Loop>{square, inner, apart}).empty());
  EXPECT_TRUE(decoder::loop_crossings(std::vector<Loop>{square}).empty());
  // The square's right and top sides meet the other's bottom and left.
  EXPECT_EQ(decoder::loop_crossings(std::vector<Loop>{square, overlapping}),
            (Loop{{2, 1}, {1, 2}, {2, 1}, {1, 2}}));
  EXPECT_EQ(decoder::loop_crossings(std::vector<Loop>{figure_eight}), (Loop{{1, 1}, {1, 1}}));
  // A shared corner: both sides at it, on each loop.
  EXPECT_EQ(decoder::loop_crossings(std::vector<Loop>{square, touching}).size(), 4u);
}

}  // namespace
}  // namespace ergc
