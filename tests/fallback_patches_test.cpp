// The node patches that always work (decoder/fallback_patches.h).
#include <gtest/gtest.h>

#include <vector>

#include "decoder/fallback_patches.h"
#include "decoder/patch_acceptance.h"
#include "tests/decoder_helpers.h"

namespace ergc {
namespace {

using test::node_at;

using decoder::NodeLoop;

TEST(FallbackPatches, AFanCapClosesItsLoopAtTheRepresentativePoint) {
  for (const bool node_above : {true, false}) {
    SCOPED_TRACE(node_above ? "maximum" : "minimum");
    test::LaidRings laid;
    laid.add_ring(test::circle({0, 0}, 1, 12), 0);
    const VertexIndex first_new = laid.surface.vertex_count();
    const NodeLoop loop{0, node_above};
    std::vector<Triangle> tris;
    const Vec3 top{0.2, 0.1, node_above ? 1.0 : -1.0};
    decoder::fan_cap(laid.context(), node_at(top), loop, tris);
    EXPECT_EQ(tris.size(), 12u);
    ASSERT_EQ(laid.surface.vertex_count(), first_new + 1);
    EXPECT_EQ(laid.surface.positions()[first_new], top);
    EXPECT_FALSE(laid.surface.movable(first_new));
    EXPECT_TRUE(decoder::acceptable_patch(laid.surface, laid.rings, tris, {loop}, first_new));
  }
}

// The hub for two loops of one level (the top of an arch), and for a
// saddle's loop below and two above, of few points or many: a genus-0 patch
// with exactly the loops as its boundary, whichever side of each the node is.
TEST(FallbackPatches, AHubIsAGenusZeroPatchWithExactlyItsLoops) {
  for (const int points : {4, 24}) {
    SCOPED_TRACE(points);
    test::LaidRings arch;
    arch.add_ring(test::circle({-1, 0}, 0.25, points), 0);
    arch.add_ring(test::circle({1, 0}, 0.25, points), 0);
    const std::vector<NodeLoop> legs{{0, true}, {1, true}};
    const VertexIndex arch_new = arch.surface.vertex_count();
    std::vector<Triangle> tris;
    decoder::hub_patch(arch.context(), node_at({0, 0, 1}), legs, tris);
    // A 4 x 4 grid of vertices (3 x 3 cells, one a hole), all on its cycles.
    EXPECT_EQ(arch.surface.vertex_count(), arch_new + 16);
    EXPECT_TRUE(decoder::acceptable_patch(arch.surface, arch.rings, tris, legs, arch_new));

    test::LaidRings saddle;
    saddle.add_ring(test::circle({0, 0}, 2, points), 0);
    saddle.add_ring(test::circle({-1, 0}, 0.5, points), 1);
    saddle.add_ring(test::circle({1, 0}, 0.5, points), 1);
    const std::vector<NodeLoop> pants{{0, true}, {1, false}, {2, false}};
    const VertexIndex saddle_new = saddle.surface.vertex_count();
    tris.clear();
    decoder::hub_patch(saddle.context(), node_at({0, 0, 0.5}), pants, tris);
    EXPECT_EQ(saddle.surface.vertex_count(), saddle_new + 24);
    EXPECT_TRUE(decoder::acceptable_patch(saddle.surface, saddle.rings, tris, pants, saddle_new));
    // The grid's cycles are laid a tenth of the way from their loops to the
    // representative point: none is farther from it than 0.9 of the
    // farthest loop point, none nearer than 0.9 of the nearest.
    for (VertexIndex v = saddle_new; v < saddle.surface.vertex_count(); ++v) {
      const double d = norm(saddle.surface.positions()[v] - Vec3{0, 0, 0.5});
      EXPECT_LE(d, 0.9 * norm(Vec3{2, 0, -0.5}) + 1e-12);
      EXPECT_GE(d, 0.9 * norm(Vec3{0.5, 0, 0.5}) - 1e-12);
    }
  }
}

}  // namespace
}  // namespace ergc
