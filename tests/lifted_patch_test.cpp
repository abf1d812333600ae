// The first node patch tried (decoder/lifted_patch.h): the plane region of
// a node's loops, triangulated and lifted.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "decoder/lifted_patch.h"
#include "decoder/patch_acceptance.h"
#include "tests/decoder_helpers.h"

namespace ergc {
namespace {

using test::node_at;

using decoder::NodeLoop;

// A maximum over a circle at z = 0 whose top is at z = 1: the interior
// points rise from the loop to the top, which the farthest of them reaches.
TEST(LiftedPatch, ACapRisesFromItsLoopToTheRepresentativePoint) {
  test::LaidRings laid;
  laid.add_ring(test::circle({0, 0}, 1, 32), 0);
  const VertexIndex first_new = laid.surface.vertex_count();
  const std::vector<NodeLoop> loops{{0, true}};
  std::vector<Triangle> tris;
  ASSERT_TRUE(decoder::lifted_patch(laid.context(), node_at({0, 0, 1}), loops, tris));
  EXPECT_TRUE(decoder::acceptable_patch(laid.surface, laid.rings, tris, loops, first_new));
  ASSERT_GT(laid.surface.vertex_count(), first_new);
  double top = 0;
  for (VertexIndex v = first_new; v < laid.surface.vertex_count(); ++v) {
    EXPECT_TRUE(laid.surface.movable(v));
    EXPECT_GT(laid.surface.positions()[v].z, 0);
    top = std::max(top, laid.surface.positions()[v].z);
  }
  EXPECT_EQ(top, 1.0);
  EXPECT_EQ(test::crossing_count(laid.mesh_of(tris)), 0u);
}

// A washer's side: the hole's ring runs the other way round, as a slice's
// does. Run the same way as the outer ring it bounds no annulus the patch
// can run the node's way.
TEST(LiftedPatch, AnAnnulusAcceptsItsHoleOnlyRunTheOtherWay) {
  for (const bool hole_reversed : {true, false}) {
    SCOPED_TRACE(hole_reversed ? "reversed" : "same way");
    test::LaidRings laid;
    laid.add_ring(test::circle({0, 0}, 2, 32), 0);
    std::vector<decoder::Point2> hole = test::circle({0, 0}, 1, 16);
    if (hole_reversed) std::reverse(hole.begin(), hole.end());
    laid.add_ring(hole, 0);
    const VertexIndex first_new = laid.surface.vertex_count();
    const std::vector<NodeLoop> loops{{0, true}, {1, true}};
    std::vector<Triangle> tris;
    ASSERT_TRUE(decoder::lifted_patch(laid.context(), node_at({1.5, 0, 0.2}), loops, tris));
    EXPECT_EQ(decoder::acceptable_patch(laid.surface, laid.rings, tris, loops, first_new),
              hole_reversed);
  }
}

// A branching whose loops nest in projection on two levels: the interior
// is blended between them.
TEST(LiftedPatch, BetweenTwoLevelsTheInteriorLiesBetweenThem) {
  test::LaidRings laid;
  laid.add_ring(test::circle({0, 0}, 2, 32), 0);
  laid.add_ring(test::circle({0, 0}, 1, 16), 1);
  const VertexIndex first_new = laid.surface.vertex_count();
  const std::vector<NodeLoop> loops{{0, true}, {1, false}};
  std::vector<Triangle> tris;
  ASSERT_TRUE(decoder::lifted_patch(laid.context(), node_at({1.5, 0, 0.5}), loops, tris));
  EXPECT_TRUE(decoder::acceptable_patch(laid.surface, laid.rings, tris, loops, first_new));
  ASSERT_GT(laid.surface.vertex_count(), first_new);
  for (VertexIndex v = first_new; v < laid.surface.vertex_count(); ++v) {
    EXPECT_GT(laid.surface.positions()[v].z, 0);
    EXPECT_LT(laid.surface.positions()[v].z, 1);
  }
}

TEST(LiftedPatch, LoopsThatCrossInThePlaneGiveNoPatch) {
  test::LaidRings laid;
  laid.add_ring(test::circle({0, 0}, 1, 16), 0);
  laid.add_ring(test::circle({1, 0}, 1, 16), 0);
  std::vector<Triangle> tris;
  EXPECT_FALSE(
      decoder::lifted_patch(laid.context(), node_at({0.5, 0, -1}), {{0, false}, {1, false}}, tris));
}

}  // namespace
}  // namespace ergc
