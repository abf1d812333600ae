// A macro-node's loops of one side joined into one ring
// (decoder/corridors.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "decoder/corridors.h"
#include "decoder/patch_acceptance.h"
#include "tests/decoder_helpers.h"

namespace ergc {
namespace {

using decoder::NodeLoop;

// Three small circles at z = 0 joined, then capped by a fan to a new apex:
// the corridors' ladders and the cap make one genus-0 patch whose boundary
// is exactly the three loops, run the node's way, on either side of them.
TEST(Corridors, LoopsJoinIntoOneRingThatCapsToAPatchBoundedByThem) {
  for (const bool node_above : {true, false}) {
    SCOPED_TRACE(node_above ? "node above" : "node below");
    test::LaidRings laid;
    for (const double x : {-2.0, 0.0, 2.5}) laid.add_ring(test::circle({x, 0}, 0.5, 12), 0);
    const std::vector<NodeLoop> loops{{0, node_above}, {1, node_above}, {2, node_above}};
    const VertexIndex first_new = laid.surface.vertex_count();
    std::vector<Triangle> tris;
    const decoder::JoinedRing ring = decoder::join_by_corridors(laid.context(), loops, tris);
    const std::size_t rails = laid.surface.vertex_count() - first_new;
    EXPECT_GT(rails, 0u);
    // Every loop point once, and every rail vertex, each once.
    ASSERT_EQ(ring.vertices.size(), 36 + rails);
    ASSERT_EQ(ring.uv.size(), ring.vertices.size());
    EXPECT_EQ(std::set<VertexIndex>(ring.vertices.begin(), ring.vertices.end()).size(),
              ring.vertices.size());
    // Each loop's points come in the loop's own order round the ring.
    for (const decoder::Ring& loop : laid.rings) {
      std::vector<VertexIndex> seen;
      for (const VertexIndex v : ring.vertices)
        if (std::count(loop.vertices.begin(), loop.vertices.end(), v)) seen.push_back(v);
      const auto start = std::find(loop.vertices.begin(), loop.vertices.end(), seen.front());
      std::vector<VertexIndex> expected(start, loop.vertices.end());
      expected.insert(expected.end(), loop.vertices.begin(), start);
      EXPECT_EQ(seen, expected);
    }
    const VertexIndex apex = laid.surface.add_vertex({0, 0, node_above ? 1.0 : -1.0}, false);
    for (std::size_t i = 0; i < ring.vertices.size(); ++i) {
      const VertexIndex a = ring.vertices[i], b = ring.vertices[(i + 1) % ring.vertices.size()];
      tris.push_back(node_above ? Triangle{a, b, apex} : Triangle{b, a, apex});
    }
    EXPECT_TRUE(decoder::acceptable_patch(laid.surface, laid.rings, tris, loops, first_new));
  }
}

}  // namespace
}  // namespace ergc
