// The constrained Delaunay domain of a node patch (decoder/planar_patch.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "decoder/planar_patch.h"

namespace ergc {
namespace {

// A thin plate's second side: its chords are the first side's, taken, so
// each is split by a point. CGAL lists an edge with whichever of its faces
// sits first in memory; the points must not be numbered in that order, so
// every run gives the same domain.
TEST(PlanarPatch, TheDomainIsTheSameWhereverCgalsFacesSit) {
  // A strip narrower than the grid: every edge inside joins two loop points.
  std::vector<std::array<double, 2>> rectangle;
  for (int i = 0; i < 200; ++i) rectangle.push_back({i / 200.0, 0});
  for (int i = 200; i > 0; --i) rectangle.push_back({i / 200.0 - 0.0025, 0.01});
  const std::vector<std::vector<std::array<double, 2>>> loops{rectangle};
  const auto first_side = decoder::triangulate_domain(loops, 0.05, 1000);
  ASSERT_TRUE(first_side.has_value());
  const auto total = static_cast<std::uint32_t>(rectangle.size());
  std::set<std::pair<std::uint32_t, std::uint32_t>> chords;
  for (const auto& t : first_side->triangles) {
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3];
      if (a < total && b < total) chords.insert({std::min(a, b), std::max(a, b)});
    }
  }
  const decoder::ChordTaken taken = [&](std::uint32_t a, std::uint32_t b) {
    return chords.count({std::min(a, b), std::max(a, b)}) != 0;
  };
  const auto second_side = decoder::triangulate_domain(loops, 0.05, 1000, taken);
  ASSERT_TRUE(second_side.has_value());
  ASSERT_GT(second_side->steiner.size(), first_side->steiner.size());  // chords were split
  // Holes of other sizes left in the heap between the runs put CGAL's blocks
  // of faces in other orders in memory.
  std::vector<std::vector<char>> held;
  for (int run = 0; run < 8; ++run) {
    SCOPED_TRACE(run);
    std::vector<std::vector<char>> blocks;
    for (int k = 0; k < 64; ++k)
      blocks.emplace_back(static_cast<std::size_t>(512 + (k * (run + 3) * 389) % 6000));
    for (std::size_t k = 0; k < blocks.size(); k += 2) held.push_back(std::move(blocks[k]));
    blocks.clear();  // the others are the holes
    const auto again = decoder::triangulate_domain(loops, 0.05, 1000, taken);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(again->steiner, second_side->steiner);
    EXPECT_EQ(again->triangles, second_side->triangles);
  }
}

}  // namespace
}  // namespace ergc
