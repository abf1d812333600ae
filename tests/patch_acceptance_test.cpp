// The check every candidate node patch passes (decoder/patch_acceptance.h).
#include <gtest/gtest.h>

#include <vector>

#include "decoder/patch_acceptance.h"
#include "tests/decoder_helpers.h"

namespace ergc {
namespace {

using decoder::acceptable_patch;
using decoder::NodeLoop;

// A unit square ring at z = 0 (vertices 0..3, counter-clockwise from above).
test::LaidRings square() {
  test::LaidRings laid;
  laid.add_ring({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0);
  return laid;
}

TEST(PatchAcceptance, ADiskRunningItsLoopTheNodesWayIsAccepted) {
  test::LaidRings laid = square();
  const std::vector<Triangle> ccw{{0, 1, 2}, {0, 2, 3}}, cw{{0, 2, 1}, {0, 3, 2}};
  const std::vector<NodeLoop> above{{0, true}}, below{{0, false}};
  EXPECT_TRUE(acceptable_patch(laid.surface, laid.rings, ccw, above, 4));
  EXPECT_TRUE(acceptable_patch(laid.surface, laid.rings, cw, below, 4));
  // The wrong way round for the node.
  EXPECT_FALSE(acceptable_patch(laid.surface, laid.rings, cw, above, 4));
  EXPECT_FALSE(acceptable_patch(laid.surface, laid.rings, ccw, below, 4));
}

TEST(PatchAcceptance, APatchWhoseBoundaryIsNotExactlyItsLoopsIsRefused) {
  test::LaidRings laid = square();
  const std::vector<NodeLoop> above{{0, true}};
  // Half the square: its boundary cuts across it.
  EXPECT_FALSE(
      acceptable_patch(laid.surface, laid.rings, std::vector<Triangle>{{0, 1, 2}}, above, 4));
  // The square and a stray triangle of new vertices: two pieces.
  const VertexIndex a = laid.surface.add_vertex({5, 0, 0}, true),
                    b = laid.surface.add_vertex({6, 0, 0}, true),
                    c = laid.surface.add_vertex({5, 1, 0}, true);
  EXPECT_FALSE(acceptable_patch(laid.surface, laid.rings,
                                std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}, {a, b, c}}, above, 4));
  // A closed tetrahedron on the square's corners has no boundary at all.
  const std::vector<Triangle> closed{{0, 1, 2}, {0, 2, 3}, {0, 3, a},
                                     {3, 2, a}, {2, 1, a}, {1, 0, a}};
  EXPECT_FALSE(acceptable_patch(laid.surface, laid.rings, closed, above, 4));
}

// A thin plate's two sides are patches of the same loop: the second may not
// repeat the first's chord, which would be an edge of four triangles.
TEST(PatchAcceptance, APatchMayShareOnlyItsLoopsEdgesWithTheSurface) {
  test::LaidRings laid = square();
  laid.surface.commit(std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}});
  const std::vector<NodeLoop> below{{0, false}};
  EXPECT_FALSE(acceptable_patch(laid.surface, laid.rings,
                                std::vector<Triangle>{{0, 2, 1}, {0, 3, 2}}, below, 4));
  EXPECT_TRUE(acceptable_patch(laid.surface, laid.rings,
                               std::vector<Triangle>{{1, 0, 3}, {1, 3, 2}}, below, 4));
  // An edge to a vertex of the patch's own is new whatever the surface has.
  const VertexIndex apex = laid.surface.add_vertex({0.5, 0.5, -1}, true);
  const std::vector<Triangle> fan{{1, 0, apex}, {2, 1, apex}, {3, 2, apex}, {0, 3, apex}};
  EXPECT_TRUE(acceptable_patch(laid.surface, laid.rings, fan, below, apex));
}

}  // namespace
}  // namespace ergc
