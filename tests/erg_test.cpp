#include "erg/reeb_graph.h"

#include <gtest/gtest.h>

#include "tests/helpers.h"

namespace ergc::erg {
namespace {

ReebGraph graph_of(const Mesh& mesh, GraphSettings options = {}) {
  auto prepared = prepare_mesh(mesh);
  EXPECT_TRUE(prepared.has_value()) << prepared.status().message();
  auto graph = build_erg(*prepared, options);
  EXPECT_TRUE(graph.has_value()) << graph.status().message();
  return *graph;
}

GraphSettings along(Vec3 direction, int slices = 32) {
  GraphSettings options;
  options.direction = direction;
  options.slices = slices;
  return options;
}

void expect_counts(const ReebGraph& g, std::size_t min, std::size_t max, std::size_t saddle,
                   std::size_t degenerate, std::size_t handle_like, std::size_t macro,
                   std::size_t arcs) {
  const NodeCounts n = g.node_counts();
  EXPECT_EQ(n.min, min);
  EXPECT_EQ(n.max, max);
  EXPECT_EQ(n.saddle, saddle);
  EXPECT_EQ(n.degenerate, degenerate);
  EXPECT_EQ(n.handle_like, handle_like);
  EXPECT_EQ(n.macro, macro);
  EXPECT_EQ(n.total, min + max + saddle + degenerate + handle_like + macro);
  EXPECT_EQ(g.arcs.size(), arcs);
  EXPECT_TRUE(g.morse_ok());
}

TEST(Erg, SlicingThatWouldNotFitInMemoryIsRefusedUpFront) {
  // fertility at 1,048,576 slices reached 15 GB before failing. The crossings
  // of edges by levels are counted first (exactly: each adds a vertex to T*).
  auto prepared = erg::prepare_mesh(test::make_bipyramid(48));
  ASSERT_TRUE(prepared.has_value());
  GraphSettings options;
  options.slices = 1000;
  options.memory_limit = 1 << 20;
  const auto refused = erg::build_erg(*prepared, options);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.status().code(), StatusCode::kUsage);
  // Every level crosses the 48 edges from the ring to the apex on its side.
  EXPECT_NE(refused.status().message().find("1000 levels cross the mesh's edges 48000 times"),
            std::string::npos)
      << refused.status().message();
  EXPECT_NE(refused.status().message().find("use fewer levels"), std::string::npos);
  options.memory_limit = 48000 * erg::kBytesPerLevelCrossing;  // just enough
  EXPECT_TRUE(erg::build_erg(*prepared, options).has_value());
}

TEST(Erg, SphereHasOneMinimumOneMaximumOneArc) {
  for (int slices : {1, 8, 32, 128}) {
    const ReebGraph g = graph_of(test::make_sphere(), along({0, 0, 1}, slices));
    expect_counts(g, 1, 1, 0, 0, 0, 0, 1);
    EXPECT_EQ(g.loops(), 0);
    EXPECT_EQ(g.refinements, 0);
  }
}

TEST(Erg, UprightTorusHasMinTwoSaddlesMaxFourArcs) {
  const Mesh torus = test::make_torus(1.0, 0.35, 64, 32, {1, 0, 0});
  const ReebGraph g = graph_of(torus);
  expect_counts(g, 1, 1, 2, 0, 0, 0, 4);
  EXPECT_EQ(g.loops(), 1);
  // Representative points of the extrema are the extreme vertices.
  for (const Node& node : g.nodes) {
    if (node.type == NodeType::kMinimum) {
      EXPECT_NEAR(node.representative.z, -1.35, 0.01);
    } else if (node.type == NodeType::kMaximum) {
      EXPECT_NEAR(node.representative.z, 1.35, 0.01);
    } else {
      EXPECT_NEAR(std::abs(node.representative.z), 0.65, 0.05);
    }
  }
}

TEST(Erg, UprightTorusHasMinTwoSaddlesMaxAtAnyNumberOfSlices) {
  const Mesh torus = test::make_torus(1.0, 0.35, 64, 32, {1, 0, 0});
  for (int slices : {2, 3, 4, 8, 16, 64, 256}) {
    SCOPED_TRACE(slices);
    const ReebGraph g = graph_of(torus, along({0, 0, 1}, slices));
    expect_counts(g, 1, 1, 2, 0, 0, 0, 4);
    // Two levels both miss the hole (heights -0.65 to 0.65): one is added in it.
    EXPECT_EQ(g.refinements, slices == 2 ? 1 : 0);
  }
}

TEST(Erg, UprightTorusCutThroughItsCentreHasTwoHandleLikeNodes) {
  GraphSettings options;
  options.levels = {0.0};
  const ReebGraph g = graph_of(test::make_torus(1.0, 0.35, 64, 32, {1, 0, 0}), options);
  expect_counts(g, 0, 0, 0, 0, 2, 0, 2);
  for (const Arc& arc : g.arcs) EXPECT_EQ(arc.contours.size(), 1u);  // empty arcs
  EXPECT_EQ(g.loops(), 1);
}

TEST(Erg, FlatTorusHasTwoDegenerateNodes) {
  for (int slices : {1, 2, 3, 8, 32, 128}) {
    SCOPED_TRACE(slices);
    const ReebGraph g = graph_of(test::make_torus(), along({0, 0, 1}, slices));
    expect_counts(g, 0, 0, 0, 2, 0, 0, 2);
    EXPECT_EQ(g.loops(), 1);
    EXPECT_EQ(g.refinements, 0);
  }
}

TEST(Erg, TorusInOtherDirections) {
  for (Vec3 axis : {Vec3{0, 1, 0}, Vec3{1, 1, 0}, Vec3{1, 2, 3}}) {
    const Mesh torus = test::make_torus(1.0, 0.35, 64, 32, axis);
    for (Vec3 d : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
      const ReebGraph g = graph_of(torus, along(d));
      EXPECT_TRUE(g.morse_ok());
      EXPECT_EQ(g.loops(), 1);
    }
  }
}

TEST(Erg, GenusThreePlateLyingFlatAndStanding) {
  const Mesh plate = test::make_plate_with_holes(3);
  // Lying flat: the top and bottom faces are plateaus bounded by the outer
  // loop and the three hole loops, nested: two degenerate nodes, four arcs.
  const ReebGraph flat = graph_of(plate, along({0, 0, 1}));
  expect_counts(flat, 0, 0, 0, 2, 0, 0, 4);
  EXPECT_EQ(flat.loops(), 3);
  for (const Node& node : flat.nodes) EXPECT_EQ(node.contours.size(), 4u);
  // Standing along the row of holes: a saddle under and over every hole.
  const ReebGraph standing = graph_of(plate, along({1, 0, 0}));
  expect_counts(standing, 1, 1, 6, 0, 0, 0, 10);
  // Standing across the row: the holes side by side, one macro area at
  // their common bottom and top (three saddles in one slab).
  const ReebGraph across = graph_of(plate, along({0, 1, 0}));
  EXPECT_EQ(across.loops(), 3);
  EXPECT_TRUE(across.morse_ok());
}

TEST(Erg, GenusThreeChainStandingAndLying) {
  const Mesh chain = test::make_genus_chain(3, 96);
  // Along the chain: min, max and two saddles per ring.
  expect_counts(graph_of(chain, along({1, 0, 0})), 1, 1, 6, 0, 0, 0, 10);
  for (Vec3 d : {Vec3{0, 0, 1}, Vec3{0, 1, 0}, Vec3{1, 1, 1}}) {
    const ReebGraph g = graph_of(chain, along(d));
    EXPECT_TRUE(g.morse_ok());
    EXPECT_EQ(g.loops(), 3);
  }
}

TEST(Erg, CubeWithLevelsOnItsVertexRowsIsNudged) {
  const Mesh cube = test::make_box({0, 0, 0}, {1, 1, 1}, 4);
  GraphSettings options;
  options.levels = {0.25, 0.5, 0.75};
  const ReebGraph g = graph_of(cube, options);
  EXPECT_EQ(g.nudged_levels, 3);
  EXPECT_EQ(g.levels.size(), 3u);
  for (double level : g.levels) EXPECT_NE(std::fmod(level * 4, 1.0), 0.0) << level;
  expect_counts(g, 1, 1, 0, 0, 0, 0, 1);
  // Flat bottom and top: the extrema are whole faces (non-isolated critical points).
  for (const Node& node : g.nodes) EXPECT_EQ(node.contours.size(), 1u);
}

TEST(Erg, PlateauIsOneMaximum) {
  // A box standing on a larger box: two flat tops at different heights.
  Mesh mesh = test::make_box({0, 0, 0}, {4, 4, 1}, 8);
  const ReebGraph g = graph_of(mesh, along({0, 0, 1}, 32));
  expect_counts(g, 1, 1, 0, 0, 0, 0, 1);
}

TEST(Erg, HiddenHandleIsFoundByRefinement) {
  // One slice only: the single level sees a flat torus as two concentric
  // loops; standing, a single level through the hole misses both saddles.
  const Mesh torus = test::make_torus(1.0, 0.35, 64, 32, {1, 0, 0});
  GraphSettings options;
  options.levels = {1.0};  // above the hole: the region below holds the handle
  const ReebGraph g = graph_of(torus, options);
  EXPECT_GT(g.refinements, 0);
  EXPECT_TRUE(g.morse_ok());
  EXPECT_EQ(g.loops(), 1);
}

TEST(Erg, SeveralComponentsGiveOneGraphComponentEach) {
  Mesh mesh = test::make_sphere(1.0, 16, 32);
  test::append(mesh, test::make_torus(1.0, 0.3, 48, 24, {1, 0, 0}, {4, 0, 0}));
  // A small sphere that lies inside one slab: refinement gives it levels.
  test::append(mesh, test::make_sphere(0.01, 8, 16, {8, 0, 0.004}));
  const ReebGraph g = graph_of(mesh, along({0, 0, 1}, 8));
  ASSERT_EQ(g.components.size(), 3u);
  EXPECT_TRUE(g.morse_ok());
  EXPECT_EQ(g.components[0].loops, 0);
  EXPECT_EQ(g.components[1].loops, 1);
  EXPECT_EQ(g.components[2].loops, 0);
  EXPECT_EQ(g.components[2].nodes, 2u);
  EXPECT_GT(g.refinements, 0);
}

TEST(Erg, ContoursAreOrientedWithTheSurfaceAboveOnTheLeft) {
  // On a sphere seen from above, every contour runs counter-clockwise.
  const ReebGraph g = graph_of(test::make_sphere(), along({0, 0, 1}, 8));
  for (const Contour& c : g.contours) {
    double area = 0;
    for (std::size_t i = 0, j = c.points.size() - 1; i < c.points.size(); j = i++) {
      area += c.points[j].x * c.points[i].y - c.points[i].x * c.points[j].y;
    }
    EXPECT_GT(area, 0);
  }
}

TEST(Erg, NodesGrowWithDensityAndCyclesDoNot) {
  const Mesh chain = test::make_genus_chain(2, 80);
  std::size_t previous = 0;
  for (int slices : {2, 8, 32, 128}) {
    const ReebGraph g = graph_of(chain, along({1, 1, 1}, slices));
    EXPECT_TRUE(g.morse_ok());
    EXPECT_EQ(g.loops(), 2);
    EXPECT_GE(g.node_counts().total + g.arcs.size(), previous);
    previous = g.node_counts().total + g.arcs.size();
  }
}

TEST(Erg, FlatComponentIsRefusedAlongItsNormal) {
  // A closed, zero-volume "pillow": two triangles back to back in z = 0.
  Mesh mesh = test::make_sphere(1.0, 8, 16);
  const auto base = static_cast<VertexIndex>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {{3, 0, 0.25}, {4, 0, 0.25}, {3, 1, 0.25}});
  mesh.triangles.push_back({base, base + 1, base + 2});
  mesh.triangles.push_back({base, base + 2, base + 1});
  auto prepared = prepare_mesh(mesh);
  ASSERT_TRUE(prepared.has_value()) << prepared.status().message();
  const auto flat = build_erg(*prepared, along({0, 0, 1}, 8));
  ASSERT_FALSE(flat.has_value());
  EXPECT_EQ(flat.status().code(), StatusCode::kTopology);
  EXPECT_NE(flat.status().message().find("component 1 lies flat"), std::string::npos)
      << flat.status().message();
  const auto across = build_erg(*prepared, along({1, 0, 0}, 8));
  ASSERT_TRUE(across.has_value()) << across.status().message();
  EXPECT_TRUE(across->morse_ok());
}

TEST(Erg, ErrorsSpeakInLibraryTermsNotCommandLineFlags) {
  auto sphere = prepare_mesh(test::make_sphere());
  ASSERT_TRUE(sphere.has_value());
  const auto no_slice = build_erg(*sphere, along({0, 0, 1}, 0));
  ASSERT_FALSE(no_slice.has_value());
  EXPECT_EQ(no_slice.status().code(), StatusCode::kUsage);
  EXPECT_EQ(no_slice.status().message(), "the number of slices must be at least 1");

  // Only a zero-volume pillow: every vertex at one height.
  Mesh pillow;
  pillow.positions = {{0, 0, 0.5}, {1, 0, 0.5}, {0, 1, 0.5}};
  pillow.triangles = {{0, 1, 2}, {0, 2, 1}};
  auto flat = prepare_mesh(pillow);
  ASSERT_TRUE(flat.has_value()) << flat.status().message();
  const auto along_normal = build_erg(*flat, along({0, 0, 1}, 8));
  ASSERT_FALSE(along_normal.has_value());
  EXPECT_EQ(along_normal.status().code(), StatusCode::kTopology);
  const std::string& message = along_normal.status().message();
  EXPECT_NE(message.find("the mesh is flat"), std::string::npos) << message;
  EXPECT_NE(message.find("; choose another direction"), std::string::npos) << message;
  EXPECT_EQ(message.find("--"), std::string::npos) << message;

  Mesh open = test::make_sphere();
  open.triangles.pop_back();
  const auto refused = prepare_mesh(open);
  ASSERT_FALSE(refused.has_value());
  const std::string& why = refused.status().message();
  EXPECT_NE(why.find("(it may be repairable)"), std::string::npos) << why;
  EXPECT_EQ(why.find("--"), std::string::npos) << why;
  EXPECT_EQ(why.find("ergc"), std::string::npos) << why;
}

TEST(Erg, OpenMeshIsRefused) {
  Mesh mesh = test::make_sphere();
  mesh.triangles.pop_back();
  const auto prepared = prepare_mesh(mesh);
  ASSERT_FALSE(prepared.has_value());
  EXPECT_EQ(prepared.status().code(), StatusCode::kTopology);
  EXPECT_NE(prepared.status().message().find("1 boundary loops"), std::string::npos);
}

TEST(Erg, FlippedWindingIsFixedBeforeSlicing) {
  Mesh mesh = test::make_torus(1.0, 0.35, 48, 24, {1, 0, 0});
  for (std::size_t t = 0; t < mesh.triangles.size(); t += 3)
    std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
  auto prepared = prepare_mesh(mesh);
  ASSERT_TRUE(prepared.has_value());
  EXPECT_EQ(prepared->orientation.flipped_faces, mesh.triangles.size() / 3);
  const auto g = build_erg(*prepared, {});
  ASSERT_TRUE(g.has_value());
  expect_counts(*g, 1, 1, 2, 0, 0, 0, 4);
}

}  // namespace
}  // namespace ergc::erg
