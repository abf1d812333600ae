// Tiling between two parallel contours (decoder/tiling.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "core/topology.h"
#include "decoder/patch_crossing.h"
#include "decoder/tiling.h"

namespace ergc {
namespace {

TEST(Tiling, EveryCriterionGivesAManifoldAnnulus) {
  // A square ring of 4 below a rotated octagon of 8: each criterion must use
  // every ring edge exactly once and give m + n triangles.
  std::vector<Vec3> positions;
  std::vector<VertexIndex> a, b;
  for (int i = 0; i < 4; ++i) {
    const double t = 2 * 3.14159265358979 * i / 4;
    a.push_back(static_cast<VertexIndex>(positions.size()));
    positions.push_back({std::cos(t), std::sin(t), 0});
  }
  for (int i = 0; i < 8; ++i) {
    const double t = 2 * 3.14159265358979 * (i + 0.3) / 8;
    b.push_back(static_cast<VertexIndex>(positions.size()));
    positions.push_back({0.7 * std::cos(t), 0.7 * std::sin(t), 1});
  }
  for (const auto criterion : {decoder::BandCriterion::kArea, decoder::BandCriterion::kLength,
                               decoder::BandCriterion::kParameter}) {
    std::vector<Triangle> band;
    decoder::tile_band(positions, a, b, band, criterion);
    ASSERT_EQ(band.size(), a.size() + b.size());
    Mesh m{positions, band};
    const TopologyReport r = measure_topology(m);
    EXPECT_TRUE(r.manifold);
    EXPECT_TRUE(r.consistently_oriented);
    EXPECT_EQ(r.boundary_loops, 2u);
    EXPECT_EQ(r.boundary_edges, a.size() + b.size());
    EXPECT_FALSE(decoder::patch_crosses(positions, band, {}));
  }
}

// A unit square at height 0, its top side run at 40 points, with a finger
// 0.02 wide and 0.5 long out of its top side at x = 0.5 when `finger`.
std::vector<VertexIndex> square_ring(std::vector<Vec3>& positions, bool finger) {
  std::vector<VertexIndex> ring;
  const auto add = [&](double x, double y) {
    ring.push_back(static_cast<VertexIndex>(positions.size()));
    positions.push_back({x, y, 0});
  };
  add(0, 0);
  add(1, 0);
  for (int i = 0; i < 40; ++i) {
    const double x = 1 - i / 40.0;
    if (finger && x == 0.5) {
      for (int k = 0; k <= 20; ++k) add(0.51, 1 + k / 40.0);  // out on the right side
      for (int k = 20; k >= 0; --k) add(0.49, 1 + k / 40.0);  // back on the left
    } else {
      add(x, 1);
    }
  }
  return ring;
}

// The edges used once by `tris`, directed as used.
std::set<std::pair<VertexIndex, VertexIndex>> open_edges(const std::vector<Triangle>& tris) {
  std::set<std::pair<VertexIndex, VertexIndex>> edges;
  for (const Triangle& t : tris) {
    for (int i = 0; i < 3; ++i) {
      const std::pair<VertexIndex, VertexIndex> e{t[i], t[(i + 1) % 3]};
      if (!edges.erase({e.second, e.first})) edges.insert(e);
    }
  }
  return edges;
}

TEST(Tiling, AThinFingerIsClosedByALadderAndNothingElseIs) {
  std::vector<Vec3> positions;
  const std::vector<VertexIndex> plain = square_ring(positions, false);
  const std::vector<VertexIndex> fingered = square_ring(positions, true);
  // Straight sides and corners are no fingers, however dense the points.
  EXPECT_FALSE(decoder::zip_fingers(positions, plain, 0.03).has_value());
  // Narrower than the finger: its sides are too far apart to close.
  EXPECT_FALSE(decoder::zip_fingers(positions, fingered, 0.01).has_value());
  const auto zipped = decoder::zip_fingers(positions, fingered, 0.03);
  ASSERT_TRUE(zipped.has_value());
  // All of the finger but its two base points goes (the next rungs out, to
  // the top side's points 0.025 either side, are longer than the width),
  // and the ladder has a triangle for each point gone.
  EXPECT_EQ(zipped->ring.size(), fingered.size() - 40);
  EXPECT_EQ(zipped->ladder.size(), 40u);
  // The ring left runs in the ring's order, and the ladder is a disk whose
  // open edges are the finger's own edges as given and the chord back.
  EXPECT_TRUE(
      std::includes(fingered.begin(), fingered.end(), zipped->ring.begin(), zipped->ring.end()));
  std::set<std::pair<VertexIndex, VertexIndex>> expected;
  std::set<VertexIndex> kept(zipped->ring.begin(), zipped->ring.end());
  VertexIndex base_left = 0, base_right = 0;
  for (std::size_t i = 0; i < fingered.size(); ++i) {
    const VertexIndex p = fingered[i], q = fingered[(i + 1) % fingered.size()];
    if (kept.count(p) && kept.count(q)) continue;
    expected.insert({p, q});
    if (kept.count(p)) base_left = p;
    if (kept.count(q)) base_right = q;
  }
  expected.insert({base_right, base_left});
  EXPECT_EQ(open_edges(zipped->ladder), expected);
  const TopologyReport r = measure_topology(Mesh{positions, zipped->ladder});
  EXPECT_TRUE(r.manifold && r.consistently_oriented);
  EXPECT_EQ(r.boundary_loops, 1u);
}

TEST(Tiling, AFingerTheRingAboveLacksIsClosedNotFanned) {
  // Below: the square with its finger; above at height 0.05 (the rings'
  // distance, so the finger is thinner than they are apart): the square.
  std::vector<Vec3> positions;
  const std::vector<VertexIndex> below = square_ring(positions, true);
  std::vector<VertexIndex> above = square_ring(positions, false);
  for (const VertexIndex v : above) positions[v].z = 0.05;
  std::vector<Triangle> folded;
  decoder::tile_band(positions, below, above, folded);
  const auto zipped = decoder::zip_fingers(positions, below, 0.03);
  ASSERT_TRUE(zipped.has_value());
  std::vector<Triangle> band = zipped->ladder;
  decoder::tile_band(positions, zipped->ring, above, band);
  // The same annulus between the same two rings.
  EXPECT_EQ(open_edges(band), open_edges(folded));
  const TopologyReport r = measure_topology(Mesh{positions, band});
  EXPECT_TRUE(r.manifold && r.consistently_oriented);
  EXPECT_EQ(r.boundary_loops, 2u);
  EXPECT_EQ(r.euler, 0);
  // The plain tiling fans the whole finger, both sides, to one point above
  // (a tent over it, 43 triangles); closed, no point above has more than 4.
  const auto most_at_a_point_above = [&](const std::vector<Triangle>& tris) {
    std::map<VertexIndex, int> count;
    for (const Triangle& t : tris)
      for (const VertexIndex v : t) count[v] += positions[v].z > 0 ? 1 : 0;
    int most = 0;
    for (const auto& entry : count) most = std::max(most, entry.second);
    return most;
  };
  EXPECT_GE(most_at_a_point_above(folded), 40);
  EXPECT_LE(most_at_a_point_above(band), 4);
  EXPECT_FALSE(decoder::patch_crosses(positions, band, {}));
}

}  // namespace
}  // namespace ergc
