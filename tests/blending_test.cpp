// Blending (decoder/blending.h): smoothing with the contours held, and
// untangling where the surface may cross.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "decoder/blending.h"
#include "tests/decoder_helpers.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

TEST(Blending, SmoothingMovesOnlyTheFreeVertices) {
  Mesh mesh = test::make_sphere(1.0, 12, 24);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    mesh.positions[v] = mesh.positions[v] * (1 + 0.1 * static_cast<double>(v % 3));
  const Mesh before = mesh;
  std::vector<std::uint8_t> movable(mesh.positions.size(), 0), hub(mesh.positions.size(), 0);
  for (std::size_t v = 0; v < movable.size(); v += 2) movable[v] = 1;
  hub[1] = 1;
  decoder::smooth_blend(mesh, hub, movable, 0);
  EXPECT_EQ(mesh.positions, before.positions);
  decoder::smooth_blend(mesh, hub, movable, 10);
  std::size_t moved = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    if (movable[v] || hub[v]) {
      moved += mesh.positions[v] != before.positions[v] ? 1 : 0;
    } else {
      EXPECT_EQ(mesh.positions[v], before.positions[v]) << v;
    }
  }
  EXPECT_GT(moved, movable.size() / 4);
  EXPECT_NE(mesh.positions[1], before.positions[1]);
}

// A vertex pulled through its sphere: untangling moves it back when its
// triangles may cross (committed unchecked, or moved in smoothing), and
// does not look where every piece was checked and nothing moved.
TEST(Blending, UntanglingLooksWhereTheSurfaceMayCross) {
  for (const bool unchecked : {false, true}) {
    SCOPED_TRACE(unchecked ? "unchecked" : "checked");
    decoder::BuiltSurface built;
    built.mesh = test::make_sphere(1.0, 12, 24);
    const VertexIndex v = 100;
    const Vec3 home = built.mesh.positions[v];
    built.mesh.positions[v] = home * -1.5;
    built.movable.assign(built.mesh.positions.size(), 0);
    built.movable[v] = 1;
    built.hub.assign(built.mesh.positions.size(), 0);
    built.unchecked.assign(built.mesh.triangles.size(), unchecked);
    DecodeStats stats;
    const Mesh out = decoder::blend_surface(built, {}, {}, 0, stats);
    if (unchecked) {
      EXPECT_GE(stats.untangle_edits, 1u);
      EXPECT_EQ(test::crossing_count(out), 0u);
      EXPECT_LT(norm(out.positions[v] - home), 0.2);
    } else {
      EXPECT_EQ(stats.untangle_edits, 0u);
      EXPECT_EQ(out.positions, built.mesh.positions);
    }
  }
}

// A cap (a fan to a free apex) on a circle, and a wall through it that no
// smoothing of the cap takes out: judged alone, the surface is not changed.
TEST(Blending, ACandidateIsJudgedAloneAndTheSurfaceLeftAsItWas) {
  test::LaidRings laid;
  laid.add_ring(test::circle({0, 0}, 1, 16), 0);
  const VertexIndex wall_first = laid.surface.vertex_count();
  for (const Vec3& p : {Vec3{0.9, -0.05, -0.5}, Vec3{0.9, 0.05, -0.5}, Vec3{0.9, 0, 2}})
    laid.surface.add_vertex(p, false);
  const std::vector<Triangle> wall{{wall_first, wall_first + 1, wall_first + 2}};
  laid.surface.commit(wall);
  const VertexIndex first_new = laid.surface.vertex_count();
  const VertexIndex apex = laid.surface.add_vertex({0, 0, 1}, true);
  std::vector<Triangle> cap;
  const std::vector<VertexIndex>& ring = laid.rings[0].vertices;
  for (std::size_t i = 0; i < ring.size(); ++i)
    cap.push_back({ring[i], ring[(i + 1) % ring.size()], apex});
  const std::vector<Vec3> positions = laid.surface.positions();
  const decoder::CandidateCrossings alone =
      decoder::blend_candidate(laid.surface, cap, first_new, {}, {}, 10, 100);
  EXPECT_EQ(alone.smoothed, 0u);
  EXPECT_EQ(alone.untangled, 0u);
  const decoder::CandidateCrossings walled =
      decoder::blend_candidate(laid.surface, cap, first_new, wall, {}, 10, 0);
  EXPECT_GT(walled.smoothed, 0u);
  EXPECT_EQ(walled.untangled, walled.smoothed);  // no budget: nothing untangled
  EXPECT_EQ(laid.surface.positions(), positions);
}

}  // namespace
}  // namespace ergc
