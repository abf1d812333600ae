#include "core/topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/orientation.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

Expected<OrientationFix> orient(Mesh& mesh, MeshEdges& edges) {
  std::vector<std::uint32_t> component;
  const TopologyReport report = measure_topology(mesh, edges, &component);
  return orient_consistently(mesh, edges, component, report.components.size());
}

TEST(Topology, SphereIsClosedGenusZero) {
  const TopologyReport report = measure_topology(test::make_sphere());
  EXPECT_TRUE(report.closed);
  EXPECT_TRUE(report.manifold);
  EXPECT_TRUE(report.consistently_oriented);
  EXPECT_EQ(report.components.size(), 1u);
  EXPECT_EQ(report.euler, 2);
  EXPECT_EQ(report.genus, 0);
  EXPECT_EQ(report.boundary_edges, 0u);
}

TEST(Topology, TorusInEveryOrientationHasGenusOne) {
  for (Vec3 axis : {Vec3{0, 0, 1}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 2, 3}}) {
    const TopologyReport report = measure_topology(test::make_torus(1.0, 0.35, 48, 24, axis));
    EXPECT_TRUE(report.closed);
    EXPECT_EQ(report.euler, 0);
    EXPECT_EQ(report.genus, 1);
    EXPECT_EQ(report.edges, 3u * 48 * 24);
  }
}

TEST(Topology, ImplicitChainsHaveTheirGenus) {
  for (int genus : {1, 2, 3}) {
    const Mesh mesh = test::make_genus_chain(genus, 24 * genus + 24);
    const TopologyReport report = measure_topology(mesh);
    EXPECT_TRUE(report.closed) << "genus " << genus;
    EXPECT_TRUE(report.consistently_oriented) << "genus " << genus;
    EXPECT_EQ(report.components.size(), 1u);
    EXPECT_EQ(report.genus, genus);
    EXPECT_EQ(report.euler, 2 - 2 * genus);
  }
}

TEST(Topology, BoxWithFlatFacesIsASphere) {
  const TopologyReport report = measure_topology(test::make_box({0, 0, 0}, {1, 2, 3}, 3));
  EXPECT_TRUE(report.closed);
  EXPECT_EQ(report.genus, 0);
  EXPECT_EQ(report.vertices, 6u * 9 + 2);  // 6n^2 + 2 lattice points on the surface
}

TEST(Topology, ComponentsAreCountedAndNamedInOrder) {
  Mesh mesh = test::make_sphere(1.0, 8, 16);
  test::append(mesh, test::make_torus(1.0, 0.3, 24, 12, {0, 0, 1}, {5, 0, 0}));
  test::append(mesh, test::make_genus_chain(2, 40));
  const TopologyReport report = measure_topology(mesh);
  ASSERT_EQ(report.components.size(), 3u);
  EXPECT_EQ(report.components[0].genus, 0);
  EXPECT_EQ(report.components[1].genus, 1);
  EXPECT_EQ(report.components[2].genus, 2);
  EXPECT_EQ(report.genus, 3);
  EXPECT_EQ(report.euler, 2 + 0 - 2);
}

TEST(Topology, SameTopologyComparesGenusAsAMultiset) {
  Mesh sphere_then_torus = test::make_sphere(1.0, 8, 16);
  test::append(sphere_then_torus, test::make_torus(1.0, 0.3, 24, 12, {0, 0, 1}, {5, 0, 0}));
  Mesh torus_then_sphere = test::make_torus(1.0, 0.3, 24, 12);
  test::append(torus_then_sphere, test::make_sphere(1.0, 8, 16, {5, 0, 0}));
  const TopologyReport a = measure_topology(sphere_then_torus);
  const TopologyReport b = measure_topology(torus_then_sphere);
  EXPECT_EQ(sorted_genus(a), (std::vector<long>{0, 1}));
  EXPECT_EQ(sorted_genus(b), (std::vector<long>{0, 1}));
  EXPECT_TRUE(same_topology(a, b));
  EXPECT_FALSE(same_topology(a, measure_topology(test::make_genus_chain(1, 40))));
  Mesh open = test::make_sphere(1.0, 8, 16);
  open.triangles.pop_back();
  EXPECT_FALSE(
      same_topology(measure_topology(test::make_sphere(1.0, 8, 16)), measure_topology(open)));

  OriginalStats original;
  original.genus_per_component = {3, 0, 1};
  EXPECT_EQ(sorted_genus(original), (std::vector<long>{0, 1, 3}));
}

TEST(Topology, UndefinedGenusSortsFirst) {
  TopologyReport report;
  report.components.resize(3);
  report.components[0].genus = 1;
  report.components[1].genus.reset();  // a non-manifold component
  report.components[2].genus = 0;
  EXPECT_EQ(sorted_genus(report), (std::vector<long>{-1, 0, 1}));
}

TEST(Topology, RemovedFaceOpensOneLoop) {
  Mesh mesh = test::make_sphere();
  mesh.triangles.erase(mesh.triangles.begin() + 10);
  const TopologyReport report = measure_topology(mesh);
  EXPECT_FALSE(report.closed);
  EXPECT_TRUE(report.manifold);
  EXPECT_EQ(report.boundary_edges, 3u);
  EXPECT_EQ(report.boundary_loops, 1u);
  EXPECT_EQ(report.genus, 0);
  EXPECT_FALSE(report.is_closed_orientable_manifold());
  EXPECT_NE(report.defects().find("1 boundary loops"), std::string::npos) << report.defects();
}

TEST(Topology, SharedVertexIsPinched) {
  Mesh mesh = test::make_sphere(1.0, 6, 8);
  Mesh other = test::make_sphere(1.0, 6, 8, {0, 0, 2});
  test::append(mesh, other);
  // Glue the top pole of the first sphere to the bottom pole of the second.
  const VertexIndex top = static_cast<VertexIndex>(6 * 8 - 8 + 1);
  const VertexIndex bottom = static_cast<VertexIndex>(6 * 8 - 8 + 2);
  for (Triangle& t : mesh.triangles) {
    for (VertexIndex& v : t) {
      if (v == bottom) v = top;
    }
  }
  const TopologyReport report = measure_topology(mesh);
  EXPECT_EQ(report.nonmanifold_vertices, 1u);
  EXPECT_EQ(report.nonmanifold_edges, 0u);
  EXPECT_EQ(report.boundary_edges, 0u);
  EXPECT_FALSE(report.closed);
  EXPECT_EQ(report.components.size(), 1u);
  EXPECT_EQ(report.unreferenced_vertices, 1u);
}

TEST(Topology, ThreeFacesOnAnEdgeAreNonManifold) {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const TopologyReport report = measure_topology(mesh);
  EXPECT_EQ(report.nonmanifold_edges, 1u);
  EXPECT_FALSE(report.manifold);
  EXPECT_FALSE(report.genus.has_value());
}

TEST(Topology, RepeatedIndexIsDegenerate) {
  Mesh mesh = test::make_sphere(1.0, 6, 8);
  mesh.triangles.push_back({1, 1, 2});
  const TopologyReport report = measure_topology(mesh);
  EXPECT_EQ(report.repeated_index_faces, 1u);
  EXPECT_EQ(report.degenerate_faces, 1u);
  EXPECT_FALSE(report.manifold);
}

TEST(Connectivity, HighValenceVerticesInAnyFaceOrder) {
  const std::size_t n = 20000;
  Mesh forward = test::make_bipyramid(n);
  Mesh reversed = forward;
  std::reverse(reversed.triangles.begin(), reversed.triangles.end());
  Mesh shuffled = forward;
  std::shuffle(shuffled.triangles.begin(), shuffled.triangles.end(), std::mt19937(7));
  for (const Mesh* mesh : {&forward, &reversed, &shuffled}) {
    const MeshEdges edges = build_edges(*mesh);
    ASSERT_EQ(edges.edge_count(), 3 * n);  // the ring's n edges and 2n spokes
    for (EdgeIndex e = 0; e < edges.edge_count(); ++e) {
      ASSERT_LT(edges.endpoints[e][0], edges.endpoints[e][1]);
      if (e > 0) {
        ASSERT_LT(edges.endpoints[e - 1], edges.endpoints[e]);  // sorted, no repeats
      }
      ASSERT_EQ(edges.face_count[e], 2u);
      for (int k = 0; k < 2; ++k) {
        const std::uint32_t corner = edges.corners[e][k];
        ASSERT_EQ(edges.triangle_edges[corner / 3][corner % 3], e);
      }
      // The two uses in face order.
      ASSERT_LT(edges.corners[e][0] / 3, edges.corners[e][1] / 3);
    }
    EXPECT_EQ(edges.same_direction_edges, 0u);
    const TopologyReport report = measure_topology(*mesh);
    EXPECT_TRUE(report.is_closed_orientable_manifold());
    EXPECT_EQ(report.genus, 0);
  }
}

TEST(Connectivity, ManyCopiesOfOneTriangleShareThreeEdges) {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles.assign(80000, Triangle{0, 1, 2});
  const MeshEdges edges = build_edges(mesh);
  ASSERT_EQ(edges.edge_count(), 3u);
  for (EdgeIndex e = 0; e < 3; ++e) {
    EXPECT_EQ(edges.face_count[e], 80000u);
    EXPECT_EQ(edges.corners[e][0] / 3, 0u);  // the first two uses, in face order
    EXPECT_EQ(edges.corners[e][1] / 3, 1u);
  }
  EXPECT_EQ(measure_topology(mesh).nonmanifold_edges, 3u);
}

TEST(Orientation, FlippedFacesAreFoundAndFixed) {
  Mesh mesh = test::make_torus(1.0, 0.35, 32, 16);
  for (std::size_t t = 0; t < mesh.triangles.size(); t += 7)
    std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
  const TopologyReport before = measure_topology(mesh);
  EXPECT_FALSE(before.consistently_oriented);
  EXPECT_TRUE(before.orientable);
  EXPECT_TRUE(before.closed);
  MeshEdges edges = build_edges(mesh);
  const auto fix = orient(mesh, edges);
  ASSERT_TRUE(fix.has_value());
  EXPECT_EQ(fix->flipped_faces, (mesh.triangles.size() + 6) / 7);
  const TopologyReport after = measure_topology(mesh);
  EXPECT_TRUE(after.consistently_oriented);
  EXPECT_EQ(after.genus, 1);
  // The edges were kept in step with the flips.
  const MeshEdges rebuilt = build_edges(mesh);
  EXPECT_EQ(rebuilt.triangle_edges, edges.triangle_edges);
  EXPECT_EQ(rebuilt.same_direction_edges, 0u);
  for (EdgeIndex e = 0; e < rebuilt.edge_count(); ++e) {
    auto a = rebuilt.corners[e], b = edges.corners[e];
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    ASSERT_EQ(a, b) << "edge " << e;
  }
}

TEST(Orientation, InsideOutComponentIsTurned) {
  Mesh mesh = test::make_sphere();
  for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  MeshEdges edges = build_edges(mesh);
  const auto fix = orient(mesh, edges);
  ASSERT_TRUE(fix.has_value());
  EXPECT_EQ(fix->flipped_components, 1u);
  EXPECT_EQ(fix->flipped_faces, mesh.triangles.size());
}

TEST(Orientation, MoebiusBandIsRefused) {
  // A strip of quads whose ends are glued with a half twist.
  Mesh mesh;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.14159265358979 * i / n;
    for (int s : {-1, 1}) {
      const double w = 0.3 * s;
      mesh.positions.push_back({(1 + w * std::cos(a / 2)) * std::cos(a),
                                (1 + w * std::cos(a / 2)) * std::sin(a), w * std::sin(a / 2)});
    }
  }
  for (int i = 0; i < n; ++i) {
    VertexIndex a0 = 2 * i, a1 = 2 * i + 1;
    VertexIndex b0 = 2 * ((i + 1) % n), b1 = 2 * ((i + 1) % n) + 1;
    if (i == n - 1) std::swap(b0, b1);
    mesh.triangles.push_back({a0, b0, b1});
    mesh.triangles.push_back({a0, b1, a1});
  }
  const TopologyReport report = measure_topology(mesh);
  EXPECT_FALSE(report.orientable);
  EXPECT_EQ(report.boundary_loops, 1u);
  MeshEdges edges = build_edges(mesh);
  const auto fix = orient(mesh, edges);
  ASSERT_FALSE(fix.has_value());
  EXPECT_EQ(fix.status().code(), StatusCode::kTopology);
}

// Closed boxes: a shared face or corner counts; an empty box meets nothing
// and lies in any box.
TEST(BoundingBox, OverlapsAndContainsAreClosed) {
  const BoundingBox unit{{0, 0, 0}, {1, 1, 1}}, face{{1, 0, 0}, {2, 1, 1}},
      inner{{0, 0.5, 0}, {1, 1, 0.5}}, apart{{1.5, 0, 0}, {2, 1, 1}}, empty;
  EXPECT_TRUE(unit.overlaps(face));
  EXPECT_FALSE(unit.overlaps(apart));
  EXPECT_FALSE(unit.overlaps(empty));
  EXPECT_TRUE(unit.contains(inner));
  EXPECT_TRUE(unit.contains(unit));
  EXPECT_FALSE(unit.contains(face));
  EXPECT_FALSE(inner.contains(unit));
  EXPECT_TRUE(unit.contains(empty));
  EXPECT_TRUE(unit.contains(Vec3{1, 1, 1}));
  EXPECT_FALSE(unit.contains(Vec3{1, 1, 1.000001}));
}

TEST(BoundingBox, CoversABoxAndGrows) {
  BoundingBox box{{0, 0, 0}, {1, 1, 1}};
  box.cover(BoundingBox{});  // empty: adds nothing
  EXPECT_EQ(box.min, (Vec3{0, 0, 0}));
  EXPECT_EQ(box.max, (Vec3{1, 1, 1}));
  box.cover(BoundingBox{{-1, 0.5, 0.5}, {0.5, 2, 0.5}});
  EXPECT_EQ(box.min, (Vec3{-1, 0, 0}));
  EXPECT_EQ(box.max, (Vec3{1, 2, 1}));
  const BoundingBox grown = box.grown({0.5, 0, 1});
  EXPECT_EQ(grown.min, (Vec3{-1.5, 0, -1}));
  EXPECT_EQ(grown.max, (Vec3{1.5, 2, 2}));
}

}  // namespace
}  // namespace ergc
