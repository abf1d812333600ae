// The last step of blending (decoder/untangle.h) on shapes built to cross.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "core/topology.h"
#include "decoder/patch_crossing.h"
#include "decoder/untangle.h"
#include "tests/decoder_helpers.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

using test::crossing_count;
using test::everywhere;

// The untangling step on shapes built to cross: each must come out closed,
// manifold, consistently oriented, of the same Euler characteristic, and
// free of crossings.
void expect_same_topology_and_no_crossing(const Mesh& before, const Mesh& after) {
  const TopologyReport a = measure_topology(before), b = measure_topology(after);
  EXPECT_TRUE(b.closed && b.manifold && b.consistently_oriented) << b.defects();
  EXPECT_EQ(b.euler, a.euler);
  EXPECT_EQ(b.genus, a.genus);
  EXPECT_EQ(crossing_count(after), 0u);
}

// How many triangles of `mesh` cross, counting only the pairs with one of
// the triangles from `first` on: the shapes appended to it from there.
std::size_t crossing_from(const Mesh& mesh, std::size_t first) {
  std::vector<bool> appended(mesh.triangles.size(), false);
  std::fill(appended.begin() + static_cast<std::ptrdiff_t>(first), appended.end(), true);
  return decoder::crossing_triangles(mesh.positions, mesh.triangles, appended).size();
}

// A 4 x 4 x 1 box whose top quad over [1,2]^2 has its diagonal from (1,1) to
// (2,2) in a valley (its other corners raised to 1.5), and a spike from the
// bottom vertex (1,1,0) up to (1.5,1.5,1.25), under the valley but below
// the ridge the other diagonal makes.
Mesh box_with_a_spike_under_a_valley() {
  Mesh mesh = test::make_box({0, 0, 0}, {4, 4, 1}, 4);
  for (Vec3& p : mesh.positions) {
    const bool top = p.z == 1, bottom = p.z == 0;
    if (top && ((p.x == 2 && p.y == 1) || (p.x == 1 && p.y == 2))) p.z = 1.5;
    if (bottom && p.x == 1 && p.y == 1) p = {1.5, 1.5, 1.25};
  }
  return mesh;
}

TEST(Untangle, AFlipTakesAValleyOffASpike) {
  Mesh mesh = box_with_a_spike_under_a_valley();
  const Mesh before = mesh;
  ASSERT_GT(crossing_count(mesh), 0u);
  // Only the top face may change, so the one edit that works is the flip.
  const Mesh box = test::make_box({0, 0, 0}, {4, 4, 1}, 4);
  std::unordered_set<std::uint64_t> held;
  VertexIndex c = 0, d = 0;
  for (const Triangle& t : mesh.triangles) {
    for (int i = 0; i < 3; ++i) {
      const VertexIndex a = t[i], b = t[(i + 1) % 3];
      if (box.positions[a].z != 1 || box.positions[b].z != 1) held.insert(decoder::edge_key(a, b));
    }
  }
  for (VertexIndex v = 0; v < mesh.positions.size(); ++v) {
    if (mesh.positions[v] == Vec3{2, 1, 1.5}) c = v;
    if (mesh.positions[v] == Vec3{1, 2, 1.5}) d = v;
  }
  std::vector<std::uint8_t> movable(mesh.positions.size(), 0);
  const decoder::UntangleStats stats =
      decoder::untangle_crossings(mesh, movable, held, everywhere(mesh), 100);
  EXPECT_EQ(stats.flips, 1u);
  EXPECT_EQ(stats.splits + stats.moves, 0u);
  EXPECT_GT(stats.crossing_before, 0u);
  EXPECT_EQ(stats.crossing_after, 0u);
  const auto has_edge = [&](VertexIndex a, VertexIndex b) {
    return std::any_of(mesh.triangles.begin(), mesh.triangles.end(), [&](const Triangle& t) {
      return std::count(t.begin(), t.end(), a) + std::count(t.begin(), t.end(), b) == 2;
    });
  };
  EXPECT_TRUE(has_edge(c, d));  // the ridge diagonal
  EXPECT_EQ(mesh.positions, before.positions);
  expect_same_topology_and_no_crossing(before, mesh);
}

TEST(Untangle, HeldEdgesFixedVerticesAndVouchedTrianglesAreLeftAlone) {
  Mesh mesh = box_with_a_spike_under_a_valley();
  const Mesh before = mesh;
  std::unordered_set<std::uint64_t> held;
  for (const Triangle& t : mesh.triangles) {
    for (int i = 0; i < 3; ++i) held.insert(decoder::edge_key(t[i], t[(i + 1) % 3]));
  }
  std::vector<std::uint8_t> movable(mesh.positions.size(), 0);
  const decoder::UntangleStats stats =
      decoder::untangle_crossings(mesh, movable, held, everywhere(mesh), 100);
  EXPECT_EQ(stats.flips + stats.splits + stats.moves, 0u);
  EXPECT_EQ(stats.crossing_after, stats.crossing_before);
  EXPECT_EQ(mesh.triangles, before.triangles);
  EXPECT_EQ(mesh.positions, before.positions);
  // Nor is a crossing searched among triangles the caller vouches for.
  const decoder::UntangleStats vouched = decoder::untangle_crossings(
      mesh, movable, {}, std::vector<bool>(mesh.triangles.size(), false), 100);
  EXPECT_EQ(vouched.crossing_before, 0u);
  EXPECT_EQ(mesh.triangles, before.triangles);
}

TEST(Untangle, AVertexPulledThroughTheShapeIsMovedBack) {
  Mesh mesh = test::make_sphere(1.0, 12, 24);
  const Mesh before = mesh;
  const VertexIndex v = 100;  // on the sphere, away from the poles
  const Vec3 home = mesh.positions[v];
  mesh.positions[v] = home * -1.5;  // out through the far side
  ASSERT_GT(crossing_count(mesh), 0u);
  std::vector<std::uint8_t> movable(mesh.positions.size(), 0);
  movable[v] = 1;
  const decoder::UntangleStats stats =
      decoder::untangle_crossings(mesh, movable, {}, everywhere(mesh), 100);
  EXPECT_GE(stats.moves, 1u);
  EXPECT_EQ(stats.crossing_after, 0u);
  EXPECT_LT(norm(mesh.positions[v] - home), 0.2);
  expect_same_topology_and_no_crossing(before, mesh);
}

// Two tangles: a vertex pulled through its sphere, which a move undoes, and
// two spheres through each other (as where the original crosses itself),
// which no local edit undoes. The first is untangled; the second is left
// exactly as built, however many of its edits lessened it for a while.
TEST(Untangle, EachTangleIsUndoneWhollyOrLeftAsBuilt) {
  Mesh mesh = test::make_sphere(1.0, 12, 24);
  const VertexIndex v = 100;
  const Vec3 home = mesh.positions[v];
  mesh.positions[v] = home * -1.5;
  const std::size_t first_apart = mesh.positions.size(),
                    first_apart_triangle = mesh.triangles.size();
  for (const Vec3 center : {Vec3{5, 0, 0}, Vec3{5.5, 0.3, 0.2}})
    test::append(mesh, test::make_sphere(1.0, 12, 24, center));
  const Mesh before = mesh;
  const std::size_t unavoidable = crossing_from(mesh, first_apart_triangle);
  ASSERT_GT(unavoidable, 0u);
  std::vector<std::uint8_t> movable(mesh.positions.size(), 0);
  movable[v] = 1;
  const decoder::UntangleStats stats =
      decoder::untangle_crossings(mesh, movable, {}, everywhere(mesh), 4000);
  EXPECT_GE(stats.moves, 1u);
  EXPECT_LT(norm(mesh.positions[v] - home), 0.2);
  EXPECT_EQ(stats.crossing_after, unavoidable);
  ASSERT_EQ(mesh.positions.size(), before.positions.size());
  EXPECT_TRUE(std::equal(mesh.positions.begin() + static_cast<std::ptrdiff_t>(first_apart),
                         mesh.positions.end(),
                         before.positions.begin() + static_cast<std::ptrdiff_t>(first_apart)));
  EXPECT_EQ(mesh.triangles, before.triangles);
}

// A candidate patch only needs to know whether every crossing can go: all
// or nothing stops at the first tangle left as it came (fewest triangles
// first), here two spheres through each other with their edges held and
// their vertices fixed, before the two pulled vertices the full run moves
// back.
TEST(Untangle, AllOrNothingStopsAtTheFirstTangleItCannotUndo) {
  Mesh mesh = test::make_sphere(1.0, 12, 24);
  // Two neighbours pulled through the sphere: one tangle of more triangles.
  const std::array<VertexIndex, 2> pulled_vertices = {100, 101};
  for (const VertexIndex v : pulled_vertices) mesh.positions[v] = mesh.positions[v] * -1.5;
  const std::size_t pulled =
      decoder::crossing_triangles(mesh.positions, mesh.triangles, everywhere(mesh)).size();
  const std::size_t first_apart_triangle = mesh.triangles.size();
  for (const Vec3 center : {Vec3{5, 0, 0}, Vec3{6.9, 0.1, 0.1}})
    test::append(mesh, test::make_sphere(1.0, 6, 12, center));
  const std::size_t unavoidable = crossing_from(mesh, first_apart_triangle);
  ASSERT_GT(unavoidable, 0u);
  ASSERT_LT(unavoidable, pulled);  // the overlap is the first tangle tried
  std::unordered_set<std::uint64_t> held;
  for (std::size_t t = first_apart_triangle; t < mesh.triangles.size(); ++t) {
    for (int i = 0; i < 3; ++i)
      held.insert(decoder::edge_key(mesh.triangles[t][i], mesh.triangles[t][(i + 1) % 3]));
  }
  for (const bool all_or_nothing : {false, true}) {
    SCOPED_TRACE(all_or_nothing ? "all or nothing" : "every tangle");
    Mesh edited = mesh;
    std::vector<std::uint8_t> movable(edited.positions.size(), 0);
    for (const VertexIndex v : pulled_vertices) movable[v] = 1;
    const decoder::UntangleStats stats = decoder::untangle_crossings(
        edited, movable, held, everywhere(edited), 4000, {}, all_or_nothing);
    EXPECT_EQ(stats.crossing_before, unavoidable + pulled);
    if (all_or_nothing) {
      EXPECT_EQ(stats.moves + stats.flips + stats.splits, 0u);
      EXPECT_EQ(stats.crossing_after, stats.crossing_before);
      EXPECT_EQ(edited.positions, mesh.positions);
    } else {
      EXPECT_GE(stats.moves, 1u);
      EXPECT_EQ(stats.crossing_after, unavoidable);
    }
  }
}

// Where contours cross no surface is clean, so a tangle holding such a
// point is left as built without an edit tried. Two small spheres through
// each other, which edits could pull apart, are left so when the caller
// says contours cross there; the vertex pulled through the big sphere is
// still moved back.
TEST(Untangle, ATangleHoldingAnUnavoidablePointIsLeftUntried) {
  Mesh mesh = test::make_sphere(1.0, 12, 24);
  const VertexIndex v = 100;
  const Vec3 home = mesh.positions[v];
  mesh.positions[v] = home * -1.5;
  const std::size_t big = mesh.positions.size(), big_triangles = mesh.triangles.size();
  for (const Vec3 center : {Vec3{5, 0, 0}, Vec3{5.3, 0, 0}})
    test::append(mesh, test::make_sphere(0.2, 6, 8, center));
  const std::size_t small_crossing = crossing_from(mesh, big_triangles);
  ASSERT_GT(small_crossing, 0u);
  const std::vector<Vec3> where_contours_cross{{5.15, 0, 0}};
  for (const bool told : {false, true}) {
    SCOPED_TRACE(told ? "told" : "not told");
    Mesh m = mesh;
    std::vector<std::uint8_t> movable(m.positions.size(), 1);
    std::fill_n(movable.begin(), big, 0);
    movable[v] = 1;
    const decoder::UntangleStats stats = decoder::untangle_crossings(
        m, movable, {}, everywhere(m), 4000, told ? where_contours_cross : std::vector<Vec3>{});
    EXPECT_LT(norm(m.positions[v] - home), 0.2);
    EXPECT_EQ(stats.crossing_after, told ? small_crossing : 0u);
    if (told) {
      EXPECT_EQ(stats.flips + stats.splits, 0u);
      EXPECT_TRUE(std::equal(m.positions.begin() + static_cast<std::ptrdiff_t>(big),
                             m.positions.end(),
                             mesh.positions.begin() + static_cast<std::ptrdiff_t>(big)));
    }
  }
}

TEST(Untangle, ACleanSurfaceIsNotTouched) {
  Mesh mesh = test::make_torus();
  const Mesh before = mesh;
  std::vector<std::uint8_t> movable(mesh.positions.size(), 1);
  const decoder::UntangleStats stats =
      decoder::untangle_crossings(mesh, movable, {}, everywhere(mesh), 100);
  EXPECT_EQ(stats.crossing_before, 0u);
  EXPECT_EQ(stats.flips + stats.splits + stats.moves, 0u);
  EXPECT_EQ(mesh.triangles, before.triangles);
  EXPECT_EQ(mesh.positions, before.positions);
}

}  // namespace
}  // namespace ergc
