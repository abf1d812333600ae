// Choosing a band's tiling (decoder/band_choice.h): the default unless it
// crosses the surface built near it.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "decoder/band_choice.h"
#include "decoder/patch_crossing.h"
#include "decoder/tiling.h"
#include "tests/decoder_helpers.h"

namespace ergc {
namespace {

using decoder::BandCriterion;

// A triangle with its smallest index first, its orientation kept.
Triangle normalized(Triangle t) {
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

std::set<Triangle> as_set(const std::vector<Triangle>& tris) {
  std::set<Triangle> set;
  for (const Triangle& t : tris) set.insert(normalized(t));
  return set;
}

// An octagon at z = 0 below a pentagon at z = 1.
test::LaidRings two_rings() {
  test::LaidRings laid;
  laid.add_ring(test::circle({0, 0}, 1, 8), 0);
  laid.add_ring(test::circle({0.1, 0}, 0.6, 5, 0.3), 1);
  return laid;
}

TEST(BandChoice, WithNothingAroundTheDefaultTilingIsKept) {
  test::LaidRings laid = two_rings();
  DecodeStats stats;
  decoder::BandChoice bands(laid.surface, laid.frame.d, {}, stats);
  bands.renew_budget();
  std::vector<Triangle> expected, band;
  decoder::tile_band(laid.surface.positions(), laid.rings[0].vertices, laid.rings[1].vertices,
                     expected);
  EXPECT_TRUE(bands.tile_untangled(laid.rings[0].vertices, laid.rings[1].vertices, {}, band));
  EXPECT_EQ(band, expected);
  EXPECT_EQ(stats.retiled_bands, 0u);
}

// A small triangle pierces one triangle of the default band where another
// tiling passes clear of it: that tiling is taken, and counted.
TEST(BandChoice, ABandWhoseDefaultCrossesTheSurfaceNearItIsTiledOtherwise) {
  test::LaidRings laid = two_rings();
  const std::vector<Vec3> positions = laid.surface.positions();
  const std::vector<VertexIndex>&a = laid.rings[0].vertices, &b = laid.rings[1].vertices;
  std::vector<Triangle> fallback;
  decoder::tile_band(positions, a, b, fallback);
  // The first other tiling in the order they are tried that differs, and
  // how many are tried until it.
  std::vector<Triangle> other;
  std::size_t tries = 0;
  for (const BandCriterion criterion :
       {BandCriterion::kArea, BandCriterion::kParameter, BandCriterion::kLength}) {
    for (std::size_t quarter = 0; quarter < 4 && other.empty(); ++quarter) {
      if (criterion == BandCriterion::kArea && quarter == 0) continue;
      ++tries;
      std::vector<VertexIndex> rotated = a;
      std::rotate(rotated.begin(), rotated.begin() + static_cast<std::ptrdiff_t>(quarter * 2),
                  rotated.end());
      std::vector<Triangle> band;
      decoder::tile_band(positions, rotated, b, band, criterion);
      if (as_set(band) != as_set(fallback)) other = band;
    }
  }
  ASSERT_FALSE(other.empty());
  ASSERT_FALSE(decoder::patch_crosses(positions, other, {}));
  const std::set<Triangle> others = as_set(other);
  const auto only_default = std::find_if(fallback.begin(), fallback.end(), [&](const Triangle& t) {
    return !others.count(normalized(t));
  });
  ASSERT_NE(only_default, fallback.end());
  // A needle through that triangle's centroid along its normal, short
  // enough to miss the other tiling.
  const Vec3 p0 = positions[(*only_default)[0]], p1 = positions[(*only_default)[1]],
             p2 = positions[(*only_default)[2]];
  const Vec3 centroid = (p0 + p1 + p2) * (1.0 / 3);
  Vec3 normal = cross(p1 - p0, p2 - p0);
  normal = normal * (1 / norm(normal));
  const Vec3 side = (p1 - p0) * (1 / norm(p1 - p0));
  std::vector<Vec3> needle;
  bool misses_the_other = false;
  for (double length = 0.1; length > 1e-6 && !misses_the_other; length /= 2) {
    needle = {centroid + normal * length, centroid - normal * length + side * length,
              centroid - normal * length - side * length};
    std::vector<Vec3> all = positions;
    all.insert(all.end(), needle.begin(), needle.end());
    const std::vector<Triangle> tip{{static_cast<VertexIndex>(positions.size()),
                                     static_cast<VertexIndex>(positions.size() + 1),
                                     static_cast<VertexIndex>(positions.size() + 2)}};
    ASSERT_TRUE(decoder::patch_crosses(all, fallback, tip));
    misses_the_other = !decoder::patch_crosses(all, other, tip);
  }
  ASSERT_TRUE(misses_the_other);
  std::vector<VertexIndex> corners;
  for (const Vec3& p : needle) corners.push_back(laid.surface.add_vertex(p, false));
  laid.surface.commit(std::vector<Triangle>{{corners[0], corners[1], corners[2]}});

  DecodeStats stats;
  decoder::BandChoice bands(laid.surface, laid.frame.d, {}, stats);
  bands.renew_budget();
  std::vector<Triangle> band;
  EXPECT_TRUE(bands.tile_untangled(a, b, {}, band));
  EXPECT_EQ(band, other);
  EXPECT_EQ(stats.retiled_bands, 1u);
  // The budget is for all bands until it is renewed: once it runs out the
  // default stays, crossing.
  bands.renew_budget();
  for (std::size_t band_tiled = 0; band_tiled < decoder::kRetileBudget / tries; ++band_tiled) {
    band.clear();
    ASSERT_TRUE(bands.tile_untangled(a, b, {}, band)) << band_tiled;
  }
  band.clear();
  EXPECT_FALSE(bands.tile_untangled(a, b, {}, band));
  EXPECT_EQ(band, fallback);
}

// A plane across the whole band: every tiling crosses it, so the default
// stays and is reported crossing.
TEST(BandChoice, WhenEveryTilingCrossesTheDefaultStays) {
  test::LaidRings laid = two_rings();
  std::vector<Triangle> fallback;
  decoder::tile_band(laid.surface.positions(), laid.rings[0].vertices, laid.rings[1].vertices,
                     fallback);
  const VertexIndex p = laid.surface.add_vertex({-10, -10, 0.5}, false),
                    q = laid.surface.add_vertex({10, -10, 0.5}, false),
                    r = laid.surface.add_vertex({0, 10, 0.5}, false);
  laid.surface.commit(std::vector<Triangle>{{p, q, r}});
  DecodeStats stats;
  decoder::BandChoice bands(laid.surface, laid.frame.d, {}, stats);
  bands.renew_budget();
  std::vector<Triangle> band;
  EXPECT_FALSE(bands.tile_untangled(laid.rings[0].vertices, laid.rings[1].vertices, {}, band));
  EXPECT_EQ(band, fallback);
  EXPECT_EQ(stats.retiled_bands, 0u);
}

}  // namespace
}  // namespace ergc
