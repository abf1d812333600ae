// The plane geometry of a split's cut (decoder/loop_cuts.h).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "decoder/loop_cuts.h"

namespace ergc {
namespace {

TEST(LoopCuts, APeanutIsCutAtItsWaist) {
  const std::vector<decoder::Point2> peanut{{-2, 0}, {-1, 1}, {0, 0.3},  {1, 1},
                                            {2, 0},  {1, -1}, {0, -0.3}, {-1, -1}};
  EXPECT_EQ(decoder::closest_approach(peanut, {0, 0}), (std::pair<std::size_t, std::size_t>{2, 6}));
  // Off the waist, the bridge still joins opposite sides of the pinch.
  EXPECT_EQ(decoder::closest_approach(peanut, {-1, 0}),
            (std::pair<std::size_t, std::size_t>{1, 7}));
}

TEST(LoopCuts, ACircleBetweenTwoGroupsIsCutIntoTheirHalves) {
  std::vector<decoder::Point2> circle;
  for (int i = 0; i < 16; ++i)
    circle.push_back({std::cos(i * 2 * M_PI / 16), std::sin(i * 2 * M_PI / 16)});
  const std::vector<decoder::Point2> left{{-3, 0.5}, {-3, -0.5}}, right{{3, 0.5}, {3, -0.5}};
  const auto cuts = decoder::cut_candidates(circle, left, right);
  ASSERT_FALSE(cuts.empty());
  EXPECT_LE(cuts.size(), 8u);
  // The best: the points strictly between its ends on one side of x = 0,
  // those strictly beyond them on the other (points on the axis are as
  // near either group).
  const auto [p, q] = cuts.front();
  std::set<int> in_run, rest;
  for (std::size_t i = 0; i < circle.size(); ++i) {
    if (i == p || i == q || std::abs(circle[i][0]) < 1e-9) continue;
    (p < i && i < q ? in_run : rest).insert(circle[i][0] > 0 ? 1 : -1);
  }
  EXPECT_EQ(in_run.size(), 1u);
  EXPECT_EQ(rest.size(), 1u);
  EXPECT_NE(in_run, rest);
}

TEST(LoopCuts, GroupsSplitAtTheWidestGapAndHalvesKeepTheDirection) {
  // Along the axis of the farthest pair (0 and 1): 0, 2 | 3, 1.
  EXPECT_EQ(decoder::axis_grouping({{0, 0}, {10, 0}, {1, 0.2}, {9, -0.2}}), 0b1010u);
  const std::vector<int> loop{0, 1, 2, 3, 4, 5}, bridge{10, 11};
  const auto [first, second] = decoder::halves(loop, bridge, 1, 4);
  EXPECT_EQ(first, (std::vector<int>{4, 5, 0, 1, 10, 11}));
  EXPECT_EQ(second, (std::vector<int>{1, 2, 3, 4, 11, 10}));
  EXPECT_EQ(decoder::midway({{0, 0}, {5, 5}}, {{2, 0}, {9, 9}}), (decoder::Point2{1, 0}));
  EXPECT_DOUBLE_EQ(decoder::nearest_sum({{0, 0}, {3, 4}}, {{0, 0}}), 5.0);
}

}  // namespace
}  // namespace ergc
