// The paper's section 3 table, row by row, on hand-made boundary counts; and
// classify_regions on a sliced torus.
#include "erg/classification.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "erg/contours.h"
#include "erg/heights.h"
#include "erg/prepared_mesh.h"
#include "erg/refinement.h"
#include "tests/helpers.h"

namespace ergc::erg {
namespace {

// For rows whose class does not depend on containment: asking is a defect
// (it costs exact predicates on every region of T*).
bool must_not_ask() {
  ADD_FAILURE() << "containment was asked for a class that does not depend on it";
  return false;
}
bool nested() { return true; }
bool side_by_side() { return false; }

constexpr NodeClass kMinimum{NodeType::kMinimum, ExtremumKind::kMinimum};
constexpr NodeClass kMaximum{NodeType::kMaximum, ExtremumKind::kMaximum};
constexpr NodeClass kSaddle{NodeType::kSaddle, ExtremumKind::kNone};
constexpr NodeClass kMacro{NodeType::kMacro, ExtremumKind::kNone};
constexpr NodeClass kDegenerateMinimum{NodeType::kDegenerate, ExtremumKind::kMinimum};
constexpr NodeClass kDegenerateMaximum{NodeType::kDegenerate, ExtremumKind::kMaximum};
constexpr NodeClass kHandleLikeMinimum{NodeType::kHandleLike, ExtremumKind::kMinimum};
constexpr NodeClass kHandleLikeMaximum{NodeType::kHandleLike, ExtremumKind::kMaximum};

TEST(Classification, OneLoopAboveIsAMinimum) {
  EXPECT_EQ(classify_region(0, 1, must_not_ask), kMinimum);
}

TEST(Classification, OneLoopBelowIsAMaximum) {
  EXPECT_EQ(classify_region(1, 0, must_not_ask), kMaximum);
}

TEST(Classification, OneLoopBelowAndOneAboveIsRegular) {
  EXPECT_EQ(classify_region(1, 1, must_not_ask), std::nullopt);
}

TEST(Classification, TwoNestedLoopsOnOneLevelAreADegenerateExtremum) {
  // A flat torus's bottom and top halves: annuli between its inner and outer circles.
  EXPECT_EQ(classify_region(0, 2, nested), kDegenerateMinimum);
  EXPECT_EQ(classify_region(2, 0, nested), kDegenerateMaximum);
}

TEST(Classification, TwoLoopsSideBySideOnOneLevelAreAHandleLikeExtremum) {
  // An upright torus cut once through its hole: a U and an upturned U.
  EXPECT_EQ(classify_region(0, 2, side_by_side), kHandleLikeMinimum);
  EXPECT_EQ(classify_region(2, 0, side_by_side), kHandleLikeMaximum);
}

TEST(Classification, ThreeLoopsOnBothLevelsAreASaddle) {
  EXPECT_EQ(classify_region(1, 2, must_not_ask), kSaddle);  // a split going up
  EXPECT_EQ(classify_region(2, 1, must_not_ask), kSaddle);  // a merge
}

TEST(Classification, MoreThanThreeLoopsOnBothLevelsAreAMacroNode) {
  // Several saddles in one slab, or a monkey saddle.
  EXPECT_EQ(classify_region(2, 2, must_not_ask), kMacro);
  EXPECT_EQ(classify_region(1, 3, must_not_ask), kMacro);
  EXPECT_EQ(classify_region(3, 1, must_not_ask), kMacro);
  EXPECT_EQ(classify_region(4, 5, must_not_ask), kMacro);
}

TEST(Classification, MoreThanTwoLoopsOnOneLevelAreDegenerateWhenOneContainsTheRest) {
  // A plate with holes lying flat: its top face is bounded by the outer loop
  // and one loop per hole, all inside it.
  EXPECT_EQ(classify_region(0, 4, nested), kDegenerateMinimum);
  EXPECT_EQ(classify_region(3, 0, nested), kDegenerateMaximum);
}

TEST(Classification, MoreThanTwoLoopsOnOneLevelAreHandleLikeOtherwise) {
  EXPECT_EQ(classify_region(0, 3, side_by_side), kHandleLikeMinimum);
  EXPECT_EQ(classify_region(5, 0, side_by_side), kHandleLikeMaximum);
}

TEST(Classification, ContainmentIsAskedOnceAndOnlyForSeveralLoopsOnOneSide) {
  int asked = 0;
  const auto counting = [&asked] {
    ++asked;
    return true;
  };
  for (const auto& [below, above] : {std::pair<std::size_t, std::size_t>{1, 0},
                                     {0, 1},
                                     {1, 1},
                                     {1, 2},
                                     {2, 1},
                                     {2, 2},
                                     {3, 4}}) {
    classify_region(below, above, counting);
  }
  EXPECT_EQ(asked, 0);
  for (const auto& [below, above] :
       {std::pair<std::size_t, std::size_t>{2, 0}, {0, 2}, {0, 3}, {7, 0}}) {
    asked = 0;
    classify_region(below, above, counting);
    EXPECT_EQ(asked, 1) << below << " below, " << above << " above";
  }
}

TEST(Classification, UprightTorusCutThroughItsHoleHasTwoHandleLikeRegions) {
  const Mesh torus = test::make_torus(1.0, 0.35, 64, 32, {1, 0, 0});
  auto prepared = prepare_mesh(torus);
  ASSERT_TRUE(prepared.has_value()) << prepared.status().message();
  const Vec3 up{0, 0, 1};
  const VertexHeights heights = measure_heights(prepared->mesh, up);
  auto slicing = slice_and_refine(*prepared, heights, {0.0});
  ASSERT_TRUE(slicing.has_value()) << slicing.status().message();
  ASSERT_EQ(slicing->added_levels, 0);
  ASSERT_EQ(slicing->regions.regions.size(), 2u);
  const std::vector<Contour> contours = contour_polygons(slicing->contours, slicing->levels);
  ASSERT_EQ(contours.size(), 2u);

  const CriticalRegions critical =
      classify_regions(slicing->regions, contours, PlaneFrame::from_direction(up));
  ASSERT_EQ(critical.nodes.size(), 2u);
  ASSERT_EQ(critical.node_region.size(), 2u);
  for (std::uint32_t n = 0; n < 2; ++n) {
    const Node& node = critical.nodes[n];
    EXPECT_EQ(node.type, NodeType::kHandleLike);
    EXPECT_EQ(critical.region_node[critical.node_region[n]], n);
    EXPECT_EQ(node.contours, (std::vector<std::uint32_t>{0, 1}));
    // The region below the level opens upwards: a minimum.
    const bool below = slicing->regions.contour_below[0] == critical.node_region[n];
    EXPECT_EQ(node.extremum, below ? ExtremumKind::kMinimum : ExtremumKind::kMaximum);
  }
  EXPECT_NE(critical.nodes[0].extremum, critical.nodes[1].extremum);
}

TEST(Classification, RegularRegionsGetNoNode) {
  // A sphere at 4 levels: a cap below, three bands, a cap above.
  auto prepared = prepare_mesh(test::make_sphere());
  ASSERT_TRUE(prepared.has_value());
  const Vec3 up{0, 0, 1};
  const VertexHeights heights = measure_heights(prepared->mesh, up);
  auto slicing = slice_and_refine(*prepared, heights, {-0.55, -0.15, 0.15, 0.55});
  ASSERT_TRUE(slicing.has_value()) << slicing.status().message();
  ASSERT_EQ(slicing->regions.regions.size(), 5u);
  const CriticalRegions critical =
      classify_regions(slicing->regions, contour_polygons(slicing->contours, slicing->levels),
                       PlaneFrame::from_direction(up));
  ASSERT_EQ(critical.nodes.size(), 2u);
  std::size_t regular = 0;
  for (RegionIndex r = 0; r < 5; ++r) {
    const bool is_regular = critical.region_node[r] == kNoIndex;
    regular += is_regular ? 1 : 0;
    EXPECT_EQ(is_regular, slicing->regions.regions[r].contours.size() == 2) << r;
  }
  EXPECT_EQ(regular, 3u);
  std::vector<NodeType> types{critical.nodes[0].type, critical.nodes[1].type};
  std::sort(types.begin(), types.end());
  EXPECT_EQ(types, (std::vector<NodeType>{NodeType::kMinimum, NodeType::kMaximum}));
}

}  // namespace
}  // namespace ergc::erg
