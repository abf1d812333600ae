// The branching patches (decoder/split_patch.h): a saddle's loop split for
// its partners, a macro-node's loops merged and then split.
#include <gtest/gtest.h>

#include <vector>

#include "decoder/band_choice.h"
#include "decoder/patch_acceptance.h"
#include "decoder/split_patch.h"
#include "tests/decoder_helpers.h"

namespace ergc {
namespace {

using test::node_at;

using decoder::NodeLoop;
using decoder::SplitMode;

// A pair of pants: one circle below the saddle, two above it.
TEST(SplitPatch, ASaddlesLoopIsSplitIntoHalvesTiledToItsTwoPartners) {
  for (const bool untangle : {false, true}) {
    SCOPED_TRACE(untangle ? "bands untangled" : "default bands");
    test::LaidRings laid;
    laid.add_ring(test::circle({0, 0}, 2, 32), 0);
    laid.add_ring(test::circle({-1, 0}, 0.5, 16), 1);
    laid.add_ring(test::circle({1, 0}, 0.5, 16), 1);
    const std::vector<NodeLoop> loops{{0, true}, {1, false}, {2, false}};
    DecodeStats stats;
    decoder::BandChoice bands(laid.surface, laid.frame.d, {}, stats);
    bands.renew_budget();
    decoder::SplitPatches splits(laid.context(), bands, stats);
    const SketchNode saddle = node_at({0, 0, 0.5});
    const SplitMode mode{untangle, false, decoder::kCutSlack};
    const VertexIndex first_new = laid.surface.vertex_count();
    std::vector<Triangle> tris;
    ASSERT_TRUE(splits.split_patch(saddle, loops, 0, mode, tris));
    EXPECT_TRUE(decoder::acceptable_patch(laid.surface, laid.rings, tris, loops, first_new));
    // The bridge's vertices are new and free to move.
    ASSERT_GT(laid.surface.vertex_count(), first_new);
    for (VertexIndex v = first_new; v < laid.surface.vertex_count(); ++v)
      EXPECT_TRUE(laid.surface.movable(v));
    EXPECT_EQ(test::crossing_count(laid.mesh_of(tris)), 0u);
    // No cut so far down the ranking.
    laid.surface.rollback(first_new);
    tris.clear();
    EXPECT_FALSE(splits.split_patch(saddle, loops, 1000, mode, tris));
    // One loop below: nothing to merge there.
    EXPECT_FALSE(splits.merge_patch(saddle, loops, true, 0, mode, tris));
  }
}

// A macro-node with two loops below and two above: either side's loops are
// joined and split for the other's.
TEST(SplitPatch, AMacroNodesLoopsOfEitherSideAreMergedAndSplit) {
  for (const bool merge_lower : {true, false}) {
    SCOPED_TRACE(merge_lower ? "lower merged" : "upper merged");
    test::LaidRings laid;
    laid.add_ring(test::circle({-1, 0}, 0.5, 16), 0);
    laid.add_ring(test::circle({1, 0}, 0.5, 16), 0);
    laid.add_ring(test::circle({0, -1}, 0.5, 16), 1);
    laid.add_ring(test::circle({0, 1}, 0.5, 16), 1);
    const std::vector<NodeLoop> loops{{0, true}, {1, true}, {2, false}, {3, false}};
    DecodeStats stats;
    decoder::BandChoice bands(laid.surface, laid.frame.d, {}, stats);
    bands.renew_budget();
    decoder::SplitPatches splits(laid.context(), bands, stats);
    const SketchNode node = node_at({0, 0, 0.5});
    const SplitMode mode{false, false, decoder::kCutSlack};
    const VertexIndex first_new = laid.surface.vertex_count();
    std::vector<Triangle> tris;
    EXPECT_FALSE(splits.split_patch(node, loops, 0, mode, tris));
    ASSERT_TRUE(splits.merge_patch(node, loops, merge_lower, 0, mode, tris));
    EXPECT_TRUE(decoder::acceptable_patch(laid.surface, laid.rings, tris, loops, first_new));
  }
}

}  // namespace
}  // namespace ergc
