// The decoded contours (decoder/rings.h): resampling, spikes, touching
// points, contour crossings and the loops of each node.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/plane_frame.h"
#include "decoder/rings.h"
#include "tests/decoder_helpers.h"

namespace ergc {
namespace {

using decoder::Point2;

double edge_length(const std::vector<Point2>& p, std::size_t i) {
  const Point2& a = p[i];
  const Point2& b = p[(i + 1) % p.size()];
  return std::hypot(b[0] - a[0], b[1] - a[1]);
}

// A circle of 1000 points, radius 1, at spacing 0.1: ceil(2 pi / 0.1) = 63
// points by arc length, still on the circle, the loop closed without its
// first point repeated at the end.
TEST(Rings, ResamplingKeepsTheLoopClosedWithTheExpectedPointCount) {
  const std::vector<Point2> dense = test::circle({3, -2}, 1.0, 1000);
  const std::vector<Point2> ring = decoder::ring_points(dense, 0.1, 0.1, 512);
  ASSERT_EQ(ring.size(), 63u);
  EXPECT_EQ(ring.front(), dense.front());
  const double perimeter = decoder::loop_length(dense);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_NEAR(std::hypot(ring[i][0] - 3, ring[i][1] + 2), 1.0, 1e-4);
    EXPECT_NE(ring[i], ring[(i + 1) % ring.size()]);
    // Evenly spaced, the closing edge included.
    EXPECT_NEAR(edge_length(ring, i), perimeter / 63, 1e-3);
  }
  // The upper bound wins over the spacing, and never fewer than 8.
  EXPECT_EQ(decoder::ring_points(dense, 0.1, 0.1, 20).size(), 20u);
  EXPECT_EQ(decoder::ring_points(dense, 10.0, 10.0, 512).size(), 8u);
}

// A coarse square: too few points to resample, so its long edges are split
// evenly, to at most four spacings each, its corners kept.
TEST(Rings, LongEdgesAreSplitEvenlyAndTheCornersKept) {
  const std::vector<Point2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Point2> ring = decoder::ring_points(square, 0.05, 0.05, 512);
  ASSERT_EQ(ring.size(), 20u);  // 1 / (4 x 0.05) = 5 pieces per side
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(ring[5 * k], square[k]);
  for (std::size_t i = 0; i < ring.size(); ++i) EXPECT_NEAR(edge_length(ring, i), 0.2, 1e-12);
  // Repeated points and the first repeated at the end give the same ring.
  const std::vector<Point2> repeated{{0, 0}, {0, 0}, {1, 0}, {1, 1}, {1, 1}, {0, 1}, {0, 0}};
  EXPECT_EQ(decoder::ring_points(repeated, 0.05, 0.05, 512), ring);
}

TEST(Rings, AContourCollapsedToAPointBecomesATinyTriangleAroundIt) {
  const std::vector<Point2> collapsed(5, Point2{2, 1});
  const std::vector<Point2> ring = decoder::ring_points(collapsed, 0.05, 0.05, 512);
  ASSERT_EQ(ring.size(), 3u);
  Point2 centroid{0, 0};
  for (const Point2& p : ring) {
    EXPECT_GT(std::hypot(p[0] - 2, p[1] - 1), 0);
    EXPECT_LT(std::hypot(p[0] - 2, p[1] - 1), 1e-6);
    centroid[0] += p[0] / 3, centroid[1] += p[1] / 3;
  }
  EXPECT_NEAR(centroid[0], 2, 1e-12);
  EXPECT_NEAR(centroid[1], 1, 1e-12);
  EXPECT_NE(ring[0], ring[1]);
  EXPECT_NE(ring[1], ring[2]);
  EXPECT_NE(ring[2], ring[0]);
}

TEST(Rings, ASpikeOutAndBackIsRemovedWithItsRepeat) {
  // The top side runs out to (0.5, 2) and back along the same segment.
  std::vector<Point2> spiked{{0, 0}, {1, 0}, {1, 1}, {0.5, 1}, {0.5, 2}, {0.5, 1}, {0, 1}};
  decoder::remove_spikes(spiked);
  EXPECT_EQ(spiked, (std::vector<Point2>{{0, 0}, {1, 0}, {1, 1}, {0.5, 1}, {0, 1}}));
  // A spike at the loop's seam, and a spike on a spike.
  std::vector<Point2> seam{{0, 2}, {0, 1}, {1, 0}, {1, 1}, {0, 1}};
  decoder::remove_spikes(seam);
  EXPECT_EQ(seam, (std::vector<Point2>{{1, 0}, {1, 1}, {0, 1}}));
  std::vector<Point2> nested{{0, 0}, {2, 0}, {2, 2}, {1, 2}, {1, 3},
                             {1, 4}, {1, 3}, {1, 2}, {0, 2}};
  decoder::remove_spikes(nested);
  EXPECT_EQ(nested, (std::vector<Point2>{{0, 0}, {2, 0}, {2, 2}, {1, 2}, {0, 2}}));
  // Nothing else is touched.
  std::vector<Point2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  decoder::remove_spikes(square);
  EXPECT_EQ(square.size(), 4u);
}

// Two unit squares of one level sharing the corner (1, 1): each copy moves
// a hundredth of its shorter edge into its own square, away from the other;
// the same corner on another level is no one's to share.
TEST(Rings, PointsTwoRingsShareMoveAHairApartTowardTheirOwnSide) {
  const std::vector<Point2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<decoder::Ring> rings(3);
  rings[0].uv = square;
  rings[1].uv = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
  rings[2].uv = {{1, 1}, {3, 1}, {3, 3}};
  rings[2].height = 1;
  decoder::separate_touching_points(rings);
  const double step = 0.01 / std::sqrt(2.0);  // along the diagonal, 0.01 long
  EXPECT_NEAR(rings[0].uv[2][0], 1 - step, 1e-12);
  EXPECT_NEAR(rings[0].uv[2][1], 1 - step, 1e-12);
  EXPECT_NEAR(rings[1].uv[0][0], 1 + step, 1e-12);
  EXPECT_NEAR(rings[1].uv[0][1], 1 + step, 1e-12);
  EXPECT_EQ(rings[2].uv[0], (Point2{1, 1}));
  // Nothing else moves.
  EXPECT_EQ(rings[0].uv[0], square[0]);
  EXPECT_EQ(rings[0].uv[1], square[1]);
  EXPECT_EQ(rings[0].uv[3], square[3]);
  EXPECT_EQ(rings[1].uv[2], (Point2{2, 2}));
}

TEST(Rings, ContourCrossingsAreLiftedToTheirLevelAndTheirLevelsCounted) {
  Sketch sketch;
  sketch.direction = {0, 0, 1};
  sketch.levels = {0.5, 2};
  sketch.contours = {{0, {{0, 0}, {2, 0}, {2, 2}, {0, 2}}},
                     {0, {{1, 1}, {3, 1}, {3, 3}, {1, 3}}},
                     {1, {{0, 0}, {2, 0}, {2, 2}, {0, 2}}},
                     {1, {{5, 5}, {6, 5}, {6, 6}}}};
  std::vector<decoder::Ring> rings(sketch.contours.size());
  for (std::size_t c = 0; c < rings.size(); ++c) rings[c].uv = sketch.contours[c].points;
  const PlaneFrame frame = PlaneFrame::from_direction(sketch.direction);
  std::size_t crossing_levels = 1;  // added to
  const std::vector<Vec3> at = decoder::contour_crossings(sketch, rings, frame, crossing_levels);
  EXPECT_EQ(crossing_levels, 2u);
  // The first square's right and top sides meet the second's bottom and left.
  ASSERT_EQ(at.size(), 4u);
  for (const Vec3& p : at) EXPECT_EQ(p.z, 0.5);
  EXPECT_EQ(at[0], frame.lift(2, 1, 0.5));
  EXPECT_EQ(at[1], frame.lift(1, 2, 0.5));
}

// Two minima below a handle-like node (the top of an arch), and the node
// loops the patches are bounded by: each arc's ends, the node above its
// lower end and below its upper, run as patch_boundary says.
TEST(Rings, EachNodesLoopsAreItsArcsEndsRunTheWayItsPatchBoundaryRuns) {
  Sketch sketch;
  sketch.nodes.resize(3);
  sketch.arcs = {{0, 2, {0, 2}}, {1, 2, {1, 3}}};
  const auto loops = decoder::node_loops_of(sketch);
  ASSERT_EQ(loops.size(), 3u);
  ASSERT_EQ(loops[0].size(), 1u);
  EXPECT_EQ(loops[0][0].contour, 0u);
  EXPECT_FALSE(loops[0][0].node_above);
  ASSERT_EQ(loops[2].size(), 2u);
  EXPECT_EQ(loops[2][0].contour, 2u);
  EXPECT_EQ(loops[2][1].contour, 3u);
  EXPECT_TRUE(loops[2][0].node_above && loops[2][1].node_above);
  std::vector<decoder::Ring> rings(1);
  rings[0].vertices = {4, 5, 6};
  EXPECT_EQ(decoder::patch_boundary(rings, {0, true}), (std::vector<VertexIndex>{4, 5, 6}));
  EXPECT_EQ(decoder::patch_boundary(rings, {0, false}), (std::vector<VertexIndex>{6, 5, 4}));
}

}  // namespace
}  // namespace ergc
