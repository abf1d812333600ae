// The plane geometry of a split's cut (decoder/loop_cuts.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "decoder/loop_cuts.h"

namespace ergc {
namespace {

// PointsByU answers what a scan of every point answers, bit for bit: on
// points spread at random, on the straight sides of a rectangle far from
// the origin (a CAD contour, many points sharing a coordinate), on
// repeated points and on a single one, for queries on, near and far from
// them.
TEST(LoopCuts, NearestPointsAreThoseOfAScanOfEveryPoint) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<std::vector<decoder::Point2>> sets(4);
  for (int i = 0; i < 500; ++i) sets[0].push_back({3 * unit(random), 0.2 * unit(random)});
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    for (const decoder::Point2& p : {decoder::Point2{t, 0}, decoder::Point2{t, 0.5},
                                     decoder::Point2{0, 0.5 * t}, decoder::Point2{1, 0.5 * t}})
      sets[1].push_back({1e4 + p[0], -2e3 + p[1]});
  }
  for (int i = 0; i < 50; ++i) sets[2].push_back({0.25, -0.5});
  sets[2].push_back({0.75, 0.5});
  sets[3].push_back({0.1, 0.2});
  for (const std::vector<decoder::Point2>& points : sets) {
    const decoder::PointsByU index(points);
    std::vector<decoder::Point2> queries = points;
    for (int i = 0; i < 300; ++i) {
      const decoder::Point2& p = points[random() % points.size()];
      queries.push_back({p[0] + 0.01 * unit(random), p[1] + 0.01 * unit(random)});
      queries.push_back({p[0] + 50 * unit(random), p[1] + 50 * unit(random)});
    }
    for (const decoder::Point2& x : queries) {
      double scan = HUGE_VAL;
      for (const decoder::Point2& p : points)
        scan = std::min(scan, decoder::squared_distance(x, p));
      ASSERT_EQ(index.nearest_squared(x), scan) << x[0] << ", " << x[1];
    }
  }
  EXPECT_EQ(decoder::PointsByU({}).nearest_squared({0, 0}), HUGE_VAL);
}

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
