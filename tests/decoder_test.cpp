// The decoder (issue 5): every decoded surface is closed, manifold,
// consistently oriented and has the original's genus per component.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <unordered_set>

#include "compare/mesh_distance.h"
#include "container/container.h"
#include "core/topology.h"
#include "decoder/box_index.h"
#include "decoder/loop_cuts.h"
#include "decoder/patch_crossing.h"
#include "decoder/planar_patch.h"
#include "decoder/reconstruction.h"
#include "decoder/tiling.h"
#include "decoder/untangle.h"
#include "encoder/sketch_builder.h"
#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "ergc/mesh_io.h"
#include "tests/cli_runner.h"
#include "tests/helpers.h"
#include "tests/manifest.h"

namespace ergc {
namespace {

Sketch sketch_of(const Mesh& mesh, Vec3 direction = {0, 0, 1}, int slices = 32,
                 int sections_per_arc = 0) {
  auto prepared = erg::prepare_mesh(mesh);
  EXPECT_TRUE(prepared.has_value()) << prepared.status().message();
  GraphSettings options;
  options.direction = direction;
  options.slices = slices;
  auto graph = erg::build_erg(*prepared, options);
  EXPECT_TRUE(graph.has_value()) << graph.status().message();
  return encoder::build_sketch(*graph, prepared->topology, {sections_per_arc});
}

decoder::TopologyCheck decode_and_check(const Sketch& sketch, Mesh* out = nullptr,
                                        DecodeStats* stats = nullptr) {
  decoder::TopologyCheck check;
  auto mesh = decoder::decode_surface(sketch, {}, stats, &check);
  EXPECT_TRUE(mesh.has_value()) << mesh.status().message();
  if (mesh && out) *out = *mesh;
  return check;
}

void expect_genus(const decoder::TopologyCheck& check, std::vector<long> genus) {
  EXPECT_TRUE(check.ok) << check.message;
  EXPECT_TRUE(check.report.closed);
  EXPECT_TRUE(check.report.manifold);
  EXPECT_TRUE(check.report.consistently_oriented);
  std::vector<long> got;
  for (const ComponentTopology& c : check.report.components) got.push_back(c.genus.value_or(-1));
  std::sort(got.begin(), got.end());
  std::sort(genus.begin(), genus.end());
  EXPECT_EQ(got, genus);
}

double signed_volume(const Mesh& m) {
  double v = 0;
  for (const Triangle& t : m.triangles) {
    v += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]]));
  }
  return v / 6.0;
}

TEST(Decoder, SphereDecodesToOneOutwardGenusZeroComponent) {
  for (int slices : {1, 4, 32}) {
    Mesh out;
    DecodeStats stats;
    // With every section kept the tubes follow the sphere.
    expect_genus(
        decode_and_check(sketch_of(test::make_sphere(), {0, 0, 1}, slices, 1000), &out, &stats),
        {0});
    EXPECT_GT(signed_volume(out), 0.5 * 4.18879);  // outward, and roughly the ball
    EXPECT_LT(signed_volume(out), 1.05 * 4.18879);
    EXPECT_EQ(stats.planar_patches, 2u);  // both caps by triangulation, no fallback
  }
}

TEST(Decoder, TorusStandingAndLyingDecodesToGenusOne) {
  for (Vec3 axis : {Vec3{0, 0, 1}, Vec3{1, 0, 0}}) {
    const Mesh torus = test::make_torus(1.0, 0.35, 64, 32, axis);
    for (int slices : {8, 32, 128}) {
      SCOPED_TRACE(testing::Message() << "axis " << axis.x << " slices " << slices);
      Mesh out;
      expect_genus(decode_and_check(sketch_of(torus, {0, 0, 1}, slices), &out), {1});
      EXPECT_GT(signed_volume(out), 0);
    }
  }
}

TEST(Decoder, GenusThreePlateAndChainsAndSeveralComponents) {
  expect_genus(decode_and_check(sketch_of(test::make_plate_with_holes(3), {1, 0, 0})), {3});
  expect_genus(decode_and_check(sketch_of(test::make_plate_with_holes(3), {0, 0, 1})), {3});
  expect_genus(decode_and_check(sketch_of(test::make_genus_chain(2), {0, 1, 0})), {2});
  Mesh two = test::make_sphere();
  test::append(two, test::make_torus(1.0, 0.3, 48, 24, {0, 1, 0}, {4, 0, 0}));
  expect_genus(decode_and_check(sketch_of(two, {0, 0, 1}, 16)), {0, 1});
}

TEST(Decoder, ContourVerticesAreKeptAndSectionsAreUsed) {
  const Sketch none = sketch_of(test::make_torus(), {1, 0, 0}, 32, 0);
  const Sketch all = sketch_of(test::make_torus(), {1, 0, 0}, 32, 1000);
  EXPECT_GT(all.contours.size(), none.contours.size());
  DecodeStats a, b;
  decode_and_check(none, nullptr, &a);
  decode_and_check(all, nullptr, &b);
  EXPECT_GT(b.tubes, a.tubes);
}

TEST(Decoder, InconsistentSketchIsBadInput) {
  Sketch s = sketch_of(test::make_sphere());
  Sketch broken = s;
  broken.arcs[0].contours.push_back(static_cast<std::uint32_t>(broken.contours.size()));
  EXPECT_EQ(decoder::reconstruct_surface(broken).status().code(), StatusCode::kBadInput);
  broken = s;
  broken.arcs.clear();
  EXPECT_EQ(decoder::reconstruct_surface(broken).status().code(), StatusCode::kBadInput);
  broken = s;
  broken.contours[0].level = 99;
  EXPECT_EQ(decoder::reconstruct_surface(broken).status().code(), StatusCode::kBadInput);
  broken = s;
  broken.nodes[0].representative.x = HUGE_VAL;
  EXPECT_EQ(decoder::reconstruct_surface(broken).status().code(), StatusCode::kBadInput);
}

TEST(Decoder, WrongOriginalGenusIsATopologyError) {
  Sketch s = sketch_of(test::make_torus());
  s.original.genus_per_component = {2};
  decoder::TopologyCheck check;
  const auto mesh = decoder::decode_surface(s, {}, nullptr, &check);
  ASSERT_FALSE(mesh.has_value());
  EXPECT_EQ(mesh.status().code(), StatusCode::kTopology);
  EXPECT_NE(mesh.status().message().find("genus 1"), std::string::npos) << mesh.status().message();
  EXPECT_NE(mesh.status().message().find("original genus 2"), std::string::npos);
}

TEST(Decoder, CollapsedContoursStillGiveAClosedSurface) {
  Sketch s = sketch_of(test::make_torus(), {0, 0, 1}, 8);
  for (SketchContour& c : s.contours) {
    for (auto& p : c.points) p = c.points.front();  // quantized to one point
  }
  expect_genus(decode_and_check(s), {1});
}

// What `ergc encode` and `ergc decode` do, in memory: the graph, the
// encoder's sketch, the container's bytes, and the surface decoded from them.
Mesh through_container(const Mesh& mesh) {
  auto prepared = erg::prepare_mesh(mesh);
  EXPECT_TRUE(prepared.has_value()) << prepared.status().message();
  auto graph = erg::build_erg(*prepared, {});
  EXPECT_TRUE(graph.has_value()) << graph.status().message();
  const Sketch sketch = encoder::encode_graph(*graph, prepared->topology, {});
  auto bytes = container::encode_sketch(sketch, {});
  EXPECT_TRUE(bytes.has_value()) << bytes.status().message();
  auto read = container::decode_sketch(*bytes, "far.erg");
  EXPECT_TRUE(read.has_value()) << read.status().message();
  auto decoded = decoder::decode_surface(*read);
  EXPECT_TRUE(decoded.has_value()) << decoded.status().message();
  return decoded ? *decoded : Mesh{};
}

double relative_hausdorff(const Mesh& a, const Mesh& b) {
  auto d = mesh_compare::mesh_distance(a, b, 20000);
  EXPECT_TRUE(d.has_value());
  return d ? d->hausdorff / a.bounding_box().diagonal() : HUGE_VAL;
}

TEST(Decoder, FarFromTheOriginTheShapeKeepsItsPlaceAndPrecision) {
  // The sketch's box was rounded to floats, whose spacing at x = 1e11 is 8192:
  // a unit cube there decoded 57 diagonals away (1e15: 578,939) with its
  // topology intact. It now decodes as it does at the origin, give or take
  // what the coordinates themselves can resolve (their spacing, 2^-52 |x|).
  const Mesh cube = test::make_box({0, 0, 0}, {1, 1, 1}, 4);
  const Mesh torus = test::make_torus(1.0, 0.35, 48, 24);
  for (const Mesh* shape : {&cube, &torus}) {
    const double at_origin = relative_hausdorff(*shape, through_container(*shape));
    EXPECT_LT(at_origin, 0.1);
    for (const double offset : {1e11, 1e13, 1e15}) {
      if (shape == &torus && offset > 1e13) continue;  // its vertices would not be a torus
      Mesh far = *shape;
      for (Vec3& p : far.positions) p.x += offset;
      const double spacing = std::ldexp(1.0, std::ilogb(offset) - 52);
      const double far_error = relative_hausdorff(far, through_container(far));
      EXPECT_LT(far_error, at_origin * 1.05 + 8 * spacing / far.bounding_box().diagonal())
          << "offset " << offset;
    }
  }
}

TEST(Pipeline, HundredsOfComponentsOfEverySizeEncodeAndDecodeOrAreRefused) {
  // A repaired scan holds hundreds of components, some tiny and some of zero
  // volume (two triangles back to back; a sphere pressed flat), whose
  // contours ran over two points: the writer refused them with exit 1. Every
  // closed manifold now encodes and decodes to its topology, or is refused
  // with a topology error (a component lying flat in a level plane).
  std::mt19937 random(2024);
  std::uniform_real_distribution<double> unit(-1, 1), exponent(-4, 0);
  // The sanitized build (eight times slower) runs one mesh at one slicing.
  const int trials = test::kSanitizedBuild ? 1 : 3;
  const std::vector<int> slice_counts =
      test::kSanitizedBuild ? std::vector<int>{16} : std::vector<int>{8, 32};
  for (int trial = 0; trial < trials; ++trial) {
    Mesh mesh;
    for (int k = 0; k < 300; ++k) {
      Mesh part;
      switch (random() % 6) {
        case 0:  // a tetrahedron
          part.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
          part.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
          break;
        case 1:  // two triangles back to back
          part.positions = {{0, 0, -1}, {1, 0, 0}, {0, 1, 1}};
          part.triangles = {{0, 1, 2}, {0, 2, 1}};
          break;
        case 2:
          part = test::make_sphere(1.0, 3 + static_cast<int>(random() % 6),
                                   4 + static_cast<int>(random() % 8));
          break;
        case 3:
          part = test::make_torus(1.0, 0.3, 8 + static_cast<int>(random() % 16), 6);
          break;
        case 4:  // a sphere pressed flat across the levels: zero volume
          part = test::make_sphere(1.0, 6, 10);
          for (Vec3& p : part.positions) p.x = 0;
          break;
        default:  // a sphere pressed nearly flat
          part = test::make_sphere(1.0, 6, 10);
          for (Vec3& p : part.positions) p.y *= 1e-6;
          break;
      }
      const double scale = std::pow(10.0, exponent(random));
      const Vec3 center{unit(random), unit(random), unit(random)};
      test::rotate_z_to(part, Vec3{unit(random), unit(random), 0.5} *
                                  (1 / norm(Vec3{unit(random), unit(random), 0.5})));
      for (Vec3& p : part.positions) p = center + p * scale;
      test::append(mesh, part);
    }
    for (const int slices : slice_counts) {
      auto prepared = erg::prepare_mesh(mesh);
      ASSERT_TRUE(prepared.has_value()) << prepared.status().message();
      GraphSettings options;
      options.slices = slices;
      auto graph = erg::build_erg(*prepared, options);
      if (!graph) {
        EXPECT_EQ(graph.status().code(), StatusCode::kTopology) << graph.status().message();
        continue;
      }
      const Sketch sketch = encoder::encode_graph(*graph, prepared->topology, {});
      auto bytes = container::encode_sketch(sketch, {});
      ASSERT_TRUE(bytes.has_value())
          << "trial " << trial << ", " << slices << " slices: " << bytes.status().message();
      auto read = container::decode_sketch(*bytes, "parts.erg");
      ASSERT_TRUE(read.has_value()) << read.status().message();
      decoder::TopologyCheck check;
      auto decoded = decoder::decode_surface(*read, {}, nullptr, &check);
      ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
      EXPECT_TRUE(check.ok) << check.message;
      EXPECT_EQ(check.report.components.size(), 300u);
    }
  }
}

TEST(PatchCrossing, PiercingTrianglesCrossAndNeighboursDoNot) {
  // A unit triangle in z = 0, one that pierces it, one beside it sharing an
  // edge, and one above it.
  const std::vector<Vec3> positions{{0, 0, 0},     {1, 0, 0},     {0, 1, 0}, {0.2, 0.2, -1},
                                    {0.2, 0.2, 1}, {0.8, 0.8, 0}, {1, 1, 0}, {0, 0, 1},
                                    {1, 0, 1},     {0, 1, 1}};
  const std::vector<Triangle> flat{{0, 1, 2}}, piercing{{3, 4, 5}}, beside{{1, 6, 2}},
      above{{7, 8, 9}};
  EXPECT_TRUE(decoder::patch_crosses(positions, flat, piercing));
  EXPECT_FALSE(decoder::patch_crosses(positions, flat, beside));
  EXPECT_FALSE(decoder::patch_crosses(positions, flat, above));
  // Within the patch itself, too.
  EXPECT_TRUE(decoder::patch_crosses(positions, std::vector<Triangle>{{0, 1, 2}, {3, 4, 5}}, {}));
}

TEST(PatchCrossing, CrossingPointsAreTheMiddlesOfWhereTrianglesMeet) {
  // The piercing triangle of the test above meets the flat one along
  // (0.2, 0.2, 0)-(0.5, 0.5, 0): where one of its edges passes through the
  // flat triangle, and where the flat triangle's long edge passes through it.
  const std::vector<Vec3> positions{{0, 0, 0},      {1, 0, 0},     {0, 1, 0},
                                    {0.2, 0.2, -1}, {0.2, 0.2, 1}, {0.8, 0.8, 0},
                                    {1, 1, 0},      {0, 0, 1},     {1, 0, 1}};
  const std::vector<Vec3> points =
      decoder::crossing_points(positions, std::vector<Triangle>{{0, 1, 2}, {3, 4, 5}});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_LT(norm(points[0] - Vec3{0.35, 0.35, 0}), 1e-12);
  EXPECT_TRUE(
      decoder::crossing_points(positions, std::vector<Triangle>{{0, 1, 2}, {1, 6, 2}}).empty());
}

// Two unit cubes 0.0005 apart face to face: within a gap of 0.001 their
// facing sides touch and nothing else does; within 0.0001, or as one part,
// nothing does.
TEST(PatchCrossing, ContactPointsAreWherePartsComeWithinTheGap) {
  Mesh mesh = test::make_box({0, 0, 0}, {1, 1, 1}, 2);
  std::vector<std::uint32_t> part(mesh.triangles.size(), 0);
  test::append(mesh, test::make_box({1.0005, 0, 0}, {2.0005, 1, 1}, 2));
  part.resize(mesh.triangles.size(), 1);
  const std::vector<Vec3> touching =
      decoder::contact_points(mesh.positions, mesh.triangles, part, 0.001);
  ASSERT_FALSE(touching.empty());
  for (const Vec3& p : touching) EXPECT_TRUE(p.x == 1 || p.x == 1.0005) << p.x;
  EXPECT_TRUE(decoder::contact_points(mesh.positions, mesh.triangles, part, 0.0001).empty());
  const std::vector<std::uint32_t> one_part(mesh.triangles.size(), 0);
  EXPECT_TRUE(decoder::contact_points(mesh.positions, mesh.triangles, one_part, 0.001).empty());
}

TEST(PatchCrossing, FoldsAtASharedVertexOrEdgeCrossAsCgalSays) {
  // A unit triangle in z = 0; one sharing its corner 0 whose far edge
  // pierces it; one sharing corner 0 that rises away; one sharing edge 0-1
  // folded flat onto it, and one sharing that edge on the other side.
  const std::vector<Vec3> positions{{0, 0, 0},       {1, 0, 0},     {0, 1, 0},
                                    {0.3, 0.3, -1},  {0.3, 0.3, 1}, {-0.5, -0.2, 1},
                                    {-0.2, -0.5, 1}, {0.4, 0.2, 0}, {0.4, -0.5, 0}};
  const std::vector<Triangle> flat{{0, 1, 2}};
  EXPECT_TRUE(decoder::patch_crosses(positions, flat, std::vector<Triangle>{{0, 3, 4}}));
  EXPECT_FALSE(decoder::patch_crosses(positions, flat, std::vector<Triangle>{{0, 5, 6}}));
  EXPECT_TRUE(decoder::patch_crosses(positions, flat, std::vector<Triangle>{{1, 0, 7}}));
  EXPECT_FALSE(decoder::patch_crosses(positions, flat, std::vector<Triangle>{{1, 0, 8}}));
  // crossing_triangles names both of a crossing pair, and only pairs with a subject.
  const std::vector<Triangle> soup{{0, 1, 2}, {0, 3, 4}, {0, 5, 6}};
  EXPECT_EQ(decoder::crossing_triangles(positions, soup, {true, true, true}),
            (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(decoder::crossing_triangles(positions, soup, {false, false, true}).empty());
}

std::vector<bool> everywhere(const Mesh& mesh) {
  return std::vector<bool>(mesh.triangles.size(), true);
}

std::size_t crossing_count(const Mesh& mesh) {
  return decoder::crossing_triangles(mesh.positions, mesh.triangles, everywhere(mesh)).size();
}

// The top of an arch: two legs end in loops of one level that no plane
// region joins, so the node takes the hub fallback. Its outer cycle has 12
// vertices and each loop 4 (the spacing keeps the squares as they are): laid
// on the loop by vertex index, three cycle vertices fell on each loop
// point, and the tube to the hub folded onto itself (bull.off at 32 slices).
TEST(Decoder, AHubOnALoopOfFewerPointsThanItsCycleCrossesNothing) {
  Sketch s;
  s.original.genus_per_component = {0};
  s.original.bounding_box = {{-1.5, -0.5, 0}, {1.5, 0.5, 2}};
  s.levels = {0, 1};
  const auto square = [](double x) {
    return std::vector<std::array<double, 2>>{
        {x - 0.25, -0.25}, {x + 0.25, -0.25}, {x + 0.25, 0.25}, {x - 0.25, 0.25}};
  };
  s.contours = {{1, square(-1)}, {1, square(1)}};
  s.nodes = {{NodeType::kMinimum, ExtremumKind::kMinimum, {0}, {-1, 0, 0}, 0},
             {NodeType::kMinimum, ExtremumKind::kMinimum, {1}, {1, 0, 0}, 0},
             {NodeType::kHandleLike, ExtremumKind::kNone, {0, 1}, {0, 0, 2}, 0}};
  s.arcs = {{0, 2, {0}}, {1, 2, {1}}};
  DecodeSettings options;
  options.ring_spacing = 1;
  DecodeStats stats;
  decoder::TopologyCheck check;
  auto mesh = decoder::decode_surface(s, options, &stats, &check);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  expect_genus(check, {0});
  EXPECT_EQ(stats.hub_patches, 1u);
  EXPECT_EQ(crossing_count(*mesh), 0u);
}

// A plate thinner than the slices' spacing is cut by one level only: its
// bottom and top are both patches of the same loops, a minimum's and a
// maximum's with an empty arc between them. The top must not repeat the
// bottom's chords between loop points (an edge of four triangles), so it
// splits them rather than falling back to a fan or a hub.
TEST(Decoder, AThinPlateCutOnceGetsTwoPlanarSides) {
  const auto polygon = [](double radius) {
    std::vector<std::array<double, 2>> points;
    for (int i = 0; i < 12; ++i) {
      const double a = 2 * M_PI * i / 12;
      points.push_back({radius * std::cos(a), radius * std::sin(a)});
    }
    return points;
  };
  for (const bool washer : {false, true}) {
    SCOPED_TRACE(washer ? "washer" : "disk");
    Sketch s;
    s.original.genus_per_component = {washer ? 1 : 0};
    s.original.bounding_box = {{-1, -1, -0.05}, {1, 1, 0.05}};
    s.levels = {0};
    s.contours = {{0, polygon(1)}};
    std::vector<std::uint32_t> loops{0};
    if (washer) {
      // The hole's contour runs the other way round, as a slice's does.
      std::vector<std::array<double, 2>> hole = polygon(0.6);
      std::reverse(hole.begin(), hole.end());
      s.contours.push_back({0, hole});
      loops.push_back(1);
    }
    // A washer's sides are degenerate nodes (two loops, on one side of them).
    const auto type = [&](NodeType extremum) { return washer ? NodeType::kDegenerate : extremum; };
    s.nodes = {{type(NodeType::kMinimum), ExtremumKind::kMinimum, loops, {0.8, 0, -0.05}, 0},
               {type(NodeType::kMaximum), ExtremumKind::kMaximum, loops, {0.8, 0, 0.05}, 0}};
    for (const std::uint32_t c : loops) s.arcs.push_back({0, 1, {c}});
    DecodeSettings options;
    options.ring_spacing = 1;  // keeps the 12 points: the bottom is all chords
    DecodeStats stats;
    decoder::TopologyCheck check;
    auto mesh = decoder::decode_surface(s, options, &stats, &check);
    ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
    expect_genus(check, {washer ? 1 : 0});
    EXPECT_EQ(stats.planar_patches, 2u);
    EXPECT_EQ(stats.fan_caps + stats.hub_patches, 0u);
    EXPECT_EQ(crossing_count(*mesh), 0u);
  }
}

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
  std::vector<bool> apart_only(mesh.triangles.size(), false);
  std::fill(apart_only.begin() + static_cast<std::ptrdiff_t>(first_apart_triangle),
            apart_only.end(), true);
  const std::size_t unavoidable =
      decoder::crossing_triangles(mesh.positions, mesh.triangles, apart_only).size();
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
  std::vector<bool> small_only(mesh.triangles.size(), false);
  std::fill(small_only.begin() + static_cast<std::ptrdiff_t>(big_triangles), small_only.end(),
            true);
  const std::size_t small_crossing =
      decoder::crossing_triangles(mesh.positions, mesh.triangles, small_only).size();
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

TEST(PatchCrossing, LoopCrossingsAreWhereTwoMeetOrOneMeetsItself) {
  using Loop = std::vector<std::array<double, 2>>;
  const Loop square{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, inner{{0.5, 0.5}, {1, 0.5}, {1, 1}},
      overlapping{{1, 1}, {3, 1}, {3, 3}, {1, 3}}, apart{{5, 5}, {6, 5}, {6, 6}},
      figure_eight{{0, 0}, {2, 2}, {2, 0}, {0, 2}}, touching{{2, 0}, {3, 0}, {3, 1}};
  EXPECT_TRUE(decoder::loop_crossings(std::vector<Loop>{square, inner, apart}).empty());
  EXPECT_TRUE(decoder::loop_crossings(std::vector<Loop>{square}).empty());
  // The square's right and top sides meet the other's bottom and left.
  EXPECT_EQ(decoder::loop_crossings(std::vector<Loop>{square, overlapping}),
            (Loop{{2, 1}, {1, 2}, {2, 1}, {1, 2}}));
  EXPECT_EQ(decoder::loop_crossings(std::vector<Loop>{figure_eight}), (Loop{{1, 1}, {1, 1}}));
  // A shared corner: both sides at it, on each loop.
  EXPECT_EQ(decoder::loop_crossings(std::vector<Loop>{square, touching}).size(), 4u);
}

// The index answers as testing every box would, after boxes move, are
// added and are dropped, for small and huge queries, with a few boxes too
// big for its grid.
TEST(BoxIndex, MeetsWhatTestingEveryBoxMeets) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> at(0, 10), size(0, 0.5);
  const auto random_box = [&](double scale) {
    const Vec3 lo{at(random), at(random), at(random)};
    return BoundingBox{lo, lo + Vec3{size(random), size(random), size(random)} * scale};
  };
  std::vector<BoundingBox> boxes;
  for (int i = 0; i < 2000; ++i) boxes.push_back(random_box(i % 100 == 0 ? 20 : 1));
  decoder::BoxIndex index;
  index.build(boxes);
  const auto expect_exact = [&] {
    for (int q = 0; q < 200; ++q) {
      const BoundingBox query = random_box(q % 50 == 0 ? 40 : 2);
      std::vector<std::size_t> all;
      for (std::size_t i = 0; i < boxes.size(); ++i)
        if (boxes[i].overlaps(query)) all.push_back(i);
      ASSERT_EQ(index.meeting(query, boxes), all);
    }
  };
  expect_exact();
  for (std::size_t i = 0; i < boxes.size(); i += 7) {
    boxes[i] = random_box(1);
    index.changed(i);
  }
  for (int i = 0; i < 50; ++i) {
    boxes.push_back(random_box(1));
    index.changed(boxes.size() - 1);
  }
  expect_exact();
  boxes.resize(1500);
  expect_exact();
}

// The plane geometry of a split's cut (decoder/loop_cuts.h).
TEST(LoopCuts, APeanutIsCutAtItsWaist) {
  const std::vector<decoder::Point2> peanut{{-2, 0}, {-1, 1}, {0, 0.3},  {1, 1},
                                            {2, 0},  {1, -1}, {0, -0.3}, {-1, -1}};
  EXPECT_EQ(decoder::closest_approach(peanut, {0, 0}), (std::pair<std::size_t, std::size_t>{2, 6}));
  // Off the waist, the bridge still joins opposite sides of the pinch.
  EXPECT_EQ(decoder::closest_approach(peanut, {-1, 0}),
            (std::pair<std::size_t, std::size_t>{1, 7}));
}

TEST(LoopCuts, ACircleBetweenTwoGroupsIsCutIntoTheirHalves) {
  std::vector<decoder::Point2> circle;
  for (int i = 0; i < 16; ++i)
    circle.push_back({std::cos(i * 2 * M_PI / 16), std::sin(i * 2 * M_PI / 16)});
  const std::vector<decoder::Point2> left{{-3, 0.5}, {-3, -0.5}}, right{{3, 0.5}, {3, -0.5}};
  const auto cuts = decoder::cut_candidates(circle, left, right);
  ASSERT_FALSE(cuts.empty());
  EXPECT_LE(cuts.size(), 8u);
  // The best: the points strictly between its ends on one side of x = 0,
  // those strictly beyond them on the other (points on the axis are as
  // near either group).
  const auto [p, q] = cuts.front();
  std::set<int> in_run, rest;
  for (std::size_t i = 0; i < circle.size(); ++i) {
    if (i == p || i == q || std::abs(circle[i][0]) < 1e-9) continue;
    (p < i && i < q ? in_run : rest).insert(circle[i][0] > 0 ? 1 : -1);
  }
  EXPECT_EQ(in_run.size(), 1u);
  EXPECT_EQ(rest.size(), 1u);
  EXPECT_NE(in_run, rest);
}

TEST(LoopCuts, GroupsSplitAtTheWidestGapAndHalvesKeepTheDirection) {
  // Along the axis of the farthest pair (0 and 1): 0, 2 | 3, 1.
  EXPECT_EQ(decoder::axis_grouping({{0, 0}, {10, 0}, {1, 0.2}, {9, -0.2}}), 0b1010u);
  const std::vector<int> loop{0, 1, 2, 3, 4, 5}, bridge{10, 11};
  const auto [first, second] = decoder::halves(loop, bridge, 1, 4);
  EXPECT_EQ(first, (std::vector<int>{4, 5, 0, 1, 10, 11}));
  EXPECT_EQ(second, (std::vector<int>{1, 2, 3, 4, 11, 10}));
  EXPECT_EQ(decoder::midway({{0, 0}, {5, 5}}, {{2, 0}, {9, 9}}), (decoder::Point2{1, 0}));
  EXPECT_DOUBLE_EQ(decoder::nearest_sum({{0, 0}, {3, 4}}, {{0, 0}}), 5.0);
}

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

class DecodeCorpus : public testing::TestWithParam<test::ManifestRow> {};

TEST_P(DecodeCorpus, EveryDirectionAndDensityKeepsTheGenus) {
  const test::ManifestRow& row = GetParam();
  auto mesh = ergc::read_mesh(test::shared_mesh(row.file));
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  auto prepared = erg::prepare_mesh(std::move(*mesh));
  ASSERT_TRUE(prepared.has_value()) << prepared.status().message();
  const std::array<Vec3, 3> directions = {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  const std::array<int, 3> densities = {8, 32, 128};
  for (std::size_t d = 0; d < directions.size(); ++d) {
    for (std::size_t s = 0; s < densities.size(); ++s) {
      // Under the sanitizers only the diagonal (x at 8, y at 32, z at 128):
      // every direction and every density still meets every mesh's memory
      // paths, at a third of the cost; the Release suite runs all nine.
      if (test::kSanitizedBuild && s != d) continue;
      const Vec3 direction = directions[d];
      const int slices = densities[s];
      SCOPED_TRACE(testing::Message() << "direction " << direction.x << "," << direction.y << ","
                                      << direction.z << " slices " << slices);
      GraphSettings options;
      options.direction = direction;
      options.slices = slices;
      const auto graph = erg::build_erg(*prepared, options);
      ASSERT_TRUE(graph.has_value()) << graph.status().message();
      const Sketch sketch =
          encoder::build_sketch(*graph, prepared->topology, {slices == 32 ? 1000 : 0});
      expect_genus(decode_and_check(sketch), row.genus);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Meshes, DecodeCorpus,
                         testing::ValuesIn(test::manifest_rows({"good", "valid"})),
                         test::ManifestRowName());
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(DecodeCorpus);

// The decode and compare verbs through the binary (DESIGN's CLI contract).
using test::run_ergc;
using test::temp_path;
using CliRun = test::CommandResult;

TEST(DecodeCli, JsonKeysAndEveryOutputFormat) {
  const std::string erg = temp_path("torus.erg");
  ASSERT_TRUE(test::write_sketch(erg, sketch_of(test::make_torus(), {1, 0, 0}, 32, 4), {}).is_ok());
  for (const char* ext : {"glb", "gltf", "obj", "ply", "off", "stl"}) {
    const std::string out = temp_path(std::string("torus.") + ext);
    const CliRun run = run_ergc("decode " + erg + " -o " + out + " --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out);
    for (const char* key :
         {"vertices", "faces", "closed", "manifold", "euler", "genus", "components",
          "original_genus", "original_components", "topology_ok", "seconds"}) {
      EXPECT_TRUE(json.contains(key)) << key;
    }
    EXPECT_EQ(json["genus"], 1);
    EXPECT_EQ(json["topology_ok"], true);
    auto back = ergc::read_mesh(out);
    ASSERT_TRUE(back.has_value()) << ext << ": " << back.status().message();
    const TopologyReport r = measure_topology(*back);
    EXPECT_TRUE(r.closed) << ext;
    EXPECT_EQ(r.genus.value_or(-1), 1) << ext;
    std::filesystem::remove(out);
  }
  const std::string draco = temp_path("torus_draco.glb");
  EXPECT_EQ(run_ergc("decode " + erg + " -o " + draco + " --draco").exit_code, 0);
  EXPECT_GT(std::filesystem::file_size(draco), 0u);
  std::filesystem::remove(draco);
  EXPECT_EQ(run_ergc("decode " + erg + " -o " + temp_path("x.obj") + " --draco").exit_code, 2);
  EXPECT_EQ(run_ergc("decode " + erg + " -o " + temp_path("x.xyz")).exit_code, 2);
  EXPECT_EQ(run_ergc("decode " + temp_path("missing.erg") + " -o " + temp_path("x.glb")).exit_code,
            3);
  std::filesystem::remove(erg);
}

TEST(DecodeCli, TopologyMismatchIsExitFourAndLeavesNoFile) {
  Sketch s = sketch_of(test::make_torus());
  s.original.genus_per_component = {3};
  const std::string erg = temp_path("liar.erg"), out = temp_path("liar.glb");
  ASSERT_TRUE(test::write_sketch(erg, s, {}).is_ok());
  const CliRun run = run_ergc("decode " + erg + " -o " + out);
  EXPECT_EQ(run.exit_code, 4);
  EXPECT_NE(run.err.find("genus 1"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("original genus 3"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove(erg);
}

TEST(CompareCli, KeysAndRequireSameTopology) {
  const std::string a = temp_path("a.off"), b = temp_path("b.off"), c = temp_path("c.off");
  ASSERT_TRUE(ergc::write_mesh(test::make_torus(), a).is_ok());
  ASSERT_TRUE(ergc::write_mesh(test::make_torus(1.0, 0.35, 48, 24), b).is_ok());
  ASSERT_TRUE(ergc::write_mesh(test::make_sphere(), c).is_ok());
  CliRun run = run_ergc("compare " + a + " " + b + " --json --require-same-topology");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key : {"topology_equal", "hausdorff", "hausdorff_rel", "mean", "mean_rel",
                          "diagonal", "self_intersects", "a", "b", "graph_a", "graph_b"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["topology_equal"], true);
  EXPECT_EQ(json["self_intersects"], false);
  EXPECT_LT(json["hausdorff_rel"].template get<double>(), 0.01);
  EXPECT_EQ(json["graph_a"]["loops"], 1);
  run = run_ergc("compare " + a + " " + c + " --json");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(run.out)["topology_equal"], false);
  run = run_ergc("compare " + a + " " + c + " --require-same-topology");
  EXPECT_EQ(run.exit_code, 4);
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  for (const auto& f : {a, b, c}) std::filesystem::remove(f);
}

}  // namespace
}  // namespace ergc
