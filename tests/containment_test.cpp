// Nesting of the loops of one level: what tells a degenerate critical area
// from a handle-like one (paper section 3, Fig. 4).
#include "erg/containment.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace ergc::erg {
namespace {

const PlaneFrame kUp = PlaneFrame::from_direction({0, 0, 1});

// An axis-aligned square of side 2 * half around (x, y) at height z, counter-clockwise.
Contour square(double x, double y, double half, double z = 0.5) {
  Contour c;
  c.height = z;
  c.points = {{x - half, y - half, z},
              {x + half, y - half, z},
              {x + half, y + half, z},
              {x - half, y + half, z}};
  return c;
}

TEST(Containment, LoopContainsOnlyWhatLiesInside) {
  const Contour outer = square(0, 0, 2), inner = square(0.5, 0, 0.5), apart = square(5, 0, 0.5);
  EXPECT_TRUE(loop_contains(outer.points, inner.points, kUp));
  EXPECT_FALSE(loop_contains(inner.points, outer.points, kUp));
  EXPECT_FALSE(loop_contains(outer.points, apart.points, kUp));
}

TEST(Containment, OrientationOfTheOuterLoopDoesNotMatter) {
  Contour outer = square(0, 0, 2);
  std::reverse(outer.points.begin(), outer.points.end());
  EXPECT_TRUE(loop_contains(outer.points, square(0, 0, 1).points, kUp));
}

TEST(Containment, AnnulusIsNestedAndTwoDiscsAreNot) {
  const std::vector<Contour> annulus = {square(0, 0, 0.5), square(0, 0, 2)};
  EXPECT_TRUE(one_loop_contains_the_others(annulus, {0, 1}, kUp));
  EXPECT_TRUE(one_loop_contains_the_others(annulus, {1, 0}, kUp));
  const std::vector<Contour> discs = {square(-1, 0, 0.5), square(1, 0, 0.5)};
  EXPECT_FALSE(one_loop_contains_the_others(discs, {0, 1}, kUp));
}

TEST(Containment, PlateWithHolesIsNestedUnlessAHoleLiesOutside) {
  // Outer loop second, so the widest is not simply the first.
  std::vector<Contour> plate = {square(-1, 0, 0.3), square(0, 0, 3), square(1, 0, 0.3),
                                square(0, 1.5, 0.3)};
  EXPECT_TRUE(one_loop_contains_the_others(plate, {0, 1, 2, 3}, kUp));
  plate[3] = square(0, 10, 0.3);
  EXPECT_FALSE(one_loop_contains_the_others(plate, {0, 1, 2, 3}, kUp));
  // Only the loops named count.
  EXPECT_TRUE(one_loop_contains_the_others(plate, {0, 1, 2}, kUp));
}

TEST(Containment, LoopsAreProjectedAlongTheDirection) {
  // Seen along x, squares in planes x = const; their (y, z) extents decide.
  const PlaneFrame along_x = PlaneFrame::from_direction({1, 0, 0});
  const auto square_x = [](double y, double z, double half) {
    Contour c;
    c.points = {{0.5, y - half, z - half},
                {0.5, y + half, z - half},
                {0.5, y + half, z + half},
                {0.5, y - half, z + half}};
    return c;
  };
  const std::vector<Contour> nested_loops = {square_x(0, 0, 2), square_x(0, 1, 0.5)};
  EXPECT_TRUE(one_loop_contains_the_others(nested_loops, {0, 1}, along_x));
  const std::vector<Contour> apart = {square_x(0, 0, 1), square_x(0, 3, 1)};
  EXPECT_FALSE(one_loop_contains_the_others(apart, {0, 1}, along_x));
}

}  // namespace
}  // namespace ergc::erg
