// How the .erg container predicts contour points
// (container/point_prediction.h): the integer rotations are exact inverses,
// the predictors hit the points of the shapes they are made for, and the
// reference plan finds a repeated contour.
#include "container/point_prediction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace ergc::container::point_prediction {
namespace {

TEST(PointPrediction, EdgeFrameIsAnExactInverseOnEveryOctant) {
  std::mt19937 random(5);
  const auto any = [&](int bits) {
    return static_cast<std::int64_t>(random() % (1u << bits)) - (std::int64_t{1} << (bits - 1));
  };
  for (int trial = 0; trial < 20000; ++trial) {
    const EdgeFrame frame(any(trial % 2 ? 25 : 6), any(trial % 3 ? 25 : 4));
    const std::array<std::int64_t, 2> d{any(26), any(26)};
    EXPECT_EQ(frame.from_frame(frame.to_frame(d)), d) << trial;
  }
  const EdgeFrame zero(0, 0);
  EXPECT_EQ(zero.to_frame({3, -4}), (std::array<std::int64_t, 2>{3, -4}));
}

// A residual along the edge comes out as (length, 0): what the frame is for.
TEST(PointPrediction, EdgeFrameTurnsTheEdgeOntoItsFirstAxis) {
  for (const auto& [tx, ty] : std::vector<std::pair<std::int64_t, std::int64_t>>{
           {300, 400}, {-400, 300}, {-300, -400}, {400, -300}, {0, 500}, {-500, 0}}) {
    const auto r = EdgeFrame(tx, ty).to_frame({tx, ty});
    EXPECT_NEAR(static_cast<double>(r[0]), 500.0, 1.0) << tx << "," << ty;
    EXPECT_LE(std::abs(r[1]), 1) << tx << "," << ty;
  }
}

// The Q16 tangent series is meant for the many-sided loops of smooth shapes:
// within 2e-3 of the exterior angle from 12 sides on.
TEST(PointPrediction, PolygonTurnIsTheExteriorAngle) {
  for (std::size_t n : {12u, 32u, 100u, 1000u}) {
    const PolygonTurn turn(n);
    const double angle = 2 * M_PI / static_cast<double>(n);
    EXPECT_NEAR(turn.cos_q14 / 16384.0, std::cos(angle), 2e-3) << n;
    EXPECT_NEAR(turn.sin_q14 / 16384.0, std::sin(angle), 2e-3) << n;
  }
  // Fewer than three points turn like a triangle.
  EXPECT_EQ(PolygonTurn(1).sin_q14, PolygonTurn(3).sin_q14);
  EXPECT_EQ(PolygonTurn(1).cos_q14, PolygonTurn(3).cos_q14);
}

TEST(PointPrediction, PredictorsHitTheShapesTheyAreMadeFor) {
  // A counter-clockwise regular 32-gon: turning left predicts every further
  // vertex within the rounding of the grid; going straight misses by far.
  constexpr int kSides = 32;
  std::vector<std::int32_t> polygon;
  for (int i = 0; i < kSides; ++i) {
    const double a = 2 * M_PI * i / kSides;
    polygon.push_back(static_cast<std::int32_t>(std::lround(20000 + 10000 * std::cos(a))));
    polygon.push_back(static_cast<std::int32_t>(std::lround(20000 + 10000 * std::sin(a))));
  }
  const PolygonTurn turn(kSides);
  for (std::size_t i = 2; i < kSides; ++i) {
    const auto left = predict_point(polygon.data(), i, kTurnLeft, turn).point;
    const auto straight = predict_point(polygon.data(), i, kLinear, turn).point;
    EXPECT_LE(std::abs(left[0] - polygon[2 * i]) + std::abs(left[1] - polygon[2 * i + 1]), 4) << i;
    EXPECT_GT(std::abs(straight[0] - polygon[2 * i]) + std::abs(straight[1] - polygon[2 * i + 1]),
              200)
        << i;
  }
  EXPECT_LT(predictor_cost(polygon, kTurnLeft), predictor_cost(polygon, kTurnRight));
  EXPECT_LT(predictor_cost(polygon, kTurnLeft), predictor_cost(polygon, kLinear));
  // A straight run: the linear predictor continues it; the previous point
  // predictor repeats the last point.
  const std::vector<std::int32_t> line = {10, 20, 13, 24, 16, 28};
  EXPECT_EQ(predict_point(line.data(), 2, kLinear, PolygonTurn(3)).point,
            (std::array<std::int64_t, 2>{16, 28}));
  EXPECT_EQ(predict_point(line.data(), 2, kPreviousPoint, PolygonTurn(3)).point,
            (std::array<std::int64_t, 2>{13, 24}));
  // Point 1 has no edge before it: every predictor repeats point 0.
  for (int predictor = 0; predictor < kPredictorsV2; ++predictor) {
    EXPECT_EQ(predict_point(line.data(), 1, predictor, PolygonTurn(3)).point,
              (std::array<std::int64_t, 2>{10, 20}));
  }
  EXPECT_LT(predictor_cost(line, kLinear), predictor_cost(line, kPreviousPoint));
}

TEST(PointPrediction, CommonShiftAndShiftedPrediction) {
  EXPECT_EQ(common_shift({8, 16, 24, 0}, 11), 3);
  EXPECT_EQ(common_shift({0, 0, 0}, 5), 5);  // capped
  EXPECT_EQ(common_shift({7, 16}, 11), 0);
  EXPECT_EQ(shifted_prediction(13, 0), 13);
  EXPECT_EQ(shifted_prediction(12, 3), 2);  // 1.5 rounds up
  EXPECT_EQ(shifted_prediction(11, 3), 1);
}

// A tube's next section that repeats a contour two earlier is predicted from
// it, for almost nothing beyond the plan itself.
TEST(PointPrediction, ReferencePlanFindsARepeatedContour) {
  std::vector<QuantizedContour> contours(3);
  for (int i = 0; i < 12; ++i) {
    const double a = 2 * M_PI * i / 12;
    contours[0].xy.push_back(static_cast<std::int32_t>(std::lround(1000 + 400 * std::cos(a))));
    contours[0].xy.push_back(static_cast<std::int32_t>(std::lround(1000 + 400 * std::sin(a))));
  }
  contours[1].xy = {3000, 3000, 3100, 3000, 3050, 3090};
  contours[2].xy = contours[0].xy;
  const ReferencePlan plan = plan_reference(contours, 2, contours[2].xy, 0);
  EXPECT_EQ(plan.back, 2u);
  ASSERT_EQ(plan.advances.size(), 11u);
  const ReferenceWalk walk{contours[0].xy, 0, plan.mode};
  std::size_t j = plan.start;
  for (std::size_t i = 0; i < 12; ++i) {
    if (i > 0) j = walk.advance(j, plan.advances[i - 1]);
    EXPECT_EQ(walk.residual(contours[2].xy[2 * i], contours[2].xy[2 * i + 1], j, {0, 0}),
              (std::array<std::int64_t, 2>{0, 0}))
        << i;
  }
  EXPECT_LT(plan.cost, predictor_cost(contours[2].xy, kTurnLeft));
}

}  // namespace
}  // namespace ergc::container::point_prediction
