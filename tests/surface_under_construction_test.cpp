// The surface the decoder builds piece by piece
// (decoder/surface_under_construction.h): commit, rollback, what is near.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "decoder/surface_under_construction.h"

namespace ergc {
namespace {

using decoder::SurfaceUnderConstruction;

// A fixed unit square at z = 0 (vertices 0..3) and a movable apex above it
// (4), with the pyramid's four sides committed as one piece.
SurfaceUnderConstruction pyramid(bool checked) {
  SurfaceUnderConstruction surface;
  for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}})
    surface.add_vertex(p, false);
  surface.add_vertex({0.5, 0.5, 1}, true);
  const std::vector<Triangle> sides{{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  surface.commit(sides, checked);
  return surface;
}

TEST(SurfaceUnderConstruction, ARollbackRestoresTheSurfaceExactly) {
  SurfaceUnderConstruction surface = pyramid(false);
  const std::vector<Vec3> positions = surface.positions();
  const VertexIndex mark = surface.vertex_count();
  const BoundingBox everywhere{{-10, -10, -10}, {10, 10, 10}};
  const std::vector<Triangle> near = surface.triangles_near(everywhere);
  // A candidate patch below the square: its vertices are added, checked,
  // and dropped.
  const VertexIndex apex = surface.add_vertex({0.5, 0.5, -1}, true, true);
  surface.add_vertex({0.5, 0.5, -2}, false, true);
  EXPECT_EQ(apex, mark);
  EXPECT_TRUE(surface.movable(apex));
  EXPECT_TRUE(surface.hub(apex));
  surface.rollback(mark);
  EXPECT_EQ(surface.vertex_count(), mark);
  EXPECT_EQ(surface.positions(), positions);
  EXPECT_EQ(surface.triangles_near(everywhere), near);
  // The next vertex takes the first index dropped, with its own flags.
  EXPECT_EQ(surface.add_vertex({0.5, 0.5, -1}, false), mark);
  EXPECT_FALSE(surface.movable(mark));
  EXPECT_FALSE(surface.hub(mark));
  // What blending gets is the pyramid and the one vertex added since.
  const decoder::BuiltSurface built = std::move(surface).finish();
  EXPECT_EQ(built.mesh.positions.size(), 6u);
  EXPECT_EQ(built.mesh.triangles.size(), 4u);
  EXPECT_EQ(built.movable, (std::vector<std::uint8_t>{0, 0, 0, 0, 1, 0}));
  EXPECT_EQ(built.hub, (std::vector<std::uint8_t>(6, 0)));
}

TEST(SurfaceUnderConstruction, CommittedEdgesAreKnownEitherWayRound) {
  const SurfaceUnderConstruction surface = pyramid(false);
  EXPECT_TRUE(surface.has_edge(0, 1));
  EXPECT_TRUE(surface.has_edge(1, 0));
  EXPECT_TRUE(surface.has_edge(4, 2));
  EXPECT_FALSE(surface.has_edge(0, 2));  // the square's diagonal: no side has it
  EXPECT_FALSE(surface.has_edge(1, 3));
}

TEST(SurfaceUnderConstruction, TrianglesNearABoxAreThoseWhoseBoxesMeetIt) {
  SurfaceUnderConstruction surface = pyramid(true);
  // A second piece far away.
  const VertexIndex a = surface.add_vertex({5, 0, 0}, false),
                    b = surface.add_vertex({6, 0, 0}, false),
                    c = surface.add_vertex({5, 1, 0}, false);
  surface.commit(std::vector<Triangle>{{a, b, c}});
  EXPECT_EQ(surface.last_piece_box().min, (Vec3{5, 0, 0}));
  EXPECT_EQ(surface.last_piece_box().max, (Vec3{6, 1, 0}));
  // Near the middle of the square's edge y = 0: the side on it and the two
  // sides that end on it, not the side across and not the far piece.
  const std::vector<Triangle> low = surface.triangles_near({{0.4, -1, -1}, {0.6, 0.05, 2}});
  EXPECT_EQ(low, (std::vector<Triangle>{{0, 1, 4}, {1, 2, 4}, {3, 0, 4}}));
  EXPECT_EQ(surface.triangles_near({{4.5, -1, -1}, {5.5, 1, 1}}),
            (std::vector<Triangle>{{a, b, c}}));
  EXPECT_TRUE(surface.triangles_near({{2, 2, 2}, {3, 3, 3}}).empty());
  // The pyramid was committed checked, the far piece not until marked.
  decoder::BuiltSurface built = std::move(surface).finish();
  EXPECT_EQ(built.unchecked, (std::vector<bool>{false, false, false, false, true}));
}

TEST(SurfaceUnderConstruction, MarkingTheLastPieceCheckedClearsItsTriangles) {
  SurfaceUnderConstruction surface = pyramid(false);
  surface.mark_last_piece_checked();
  const decoder::BuiltSurface built = std::move(surface).finish();
  EXPECT_EQ(built.unchecked, (std::vector<bool>(4, false)));
}

}  // namespace
}  // namespace ergc
