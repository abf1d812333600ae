// The decoder end to end (issue 5): every decoded surface is closed,
// manifold, consistently oriented and has the original's genus per
// component. Its units have their own <unit>_test.cpp files.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <random>

#include "compare/mesh_distance.h"
#include "container/container.h"
#include "core/topology.h"
#include "decoder/reconstruction.h"
#include "encoder/sketch_builder.h"
#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "ergc/mesh_io.h"
#include "tests/decoder_helpers.h"
#include "tests/helpers.h"
#include "tests/manifest.h"

namespace ergc {
namespace {

using test::crossing_count;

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
    expect_genus(decode_and_check(test::graph_sketch(test::make_sphere(), {0, 0, 1}, slices, 1000),
                                  &out, &stats),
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
      expect_genus(decode_and_check(test::graph_sketch(torus, {0, 0, 1}, slices), &out), {1});
      EXPECT_GT(signed_volume(out), 0);
    }
  }
}

TEST(Decoder, GenusThreePlateAndChainsAndSeveralComponents) {
  expect_genus(decode_and_check(test::graph_sketch(test::make_plate_with_holes(3), {1, 0, 0})),
               {3});
  expect_genus(decode_and_check(test::graph_sketch(test::make_plate_with_holes(3), {0, 0, 1})),
               {3});
  expect_genus(decode_and_check(test::graph_sketch(test::make_genus_chain(2), {0, 1, 0})), {2});
  Mesh two = test::make_sphere();
  test::append(two, test::make_torus(1.0, 0.3, 48, 24, {0, 1, 0}, {4, 0, 0}));
  expect_genus(decode_and_check(test::graph_sketch(two, {0, 0, 1}, 16)), {0, 1});
}

TEST(Decoder, ContourVerticesAreKeptAndSectionsAreUsed) {
  const Sketch none = test::graph_sketch(test::make_torus(), {1, 0, 0}, 32, 0);
  const Sketch all = test::graph_sketch(test::make_torus(), {1, 0, 0}, 32, 1000);
  EXPECT_GT(all.contours.size(), none.contours.size());
  DecodeStats a, b;
  decode_and_check(none, nullptr, &a);
  decode_and_check(all, nullptr, &b);
  EXPECT_GT(b.tubes, a.tubes);
}

TEST(Decoder, InconsistentSketchIsBadInput) {
  Sketch s = test::graph_sketch(test::make_sphere());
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
  Sketch s = test::graph_sketch(test::make_torus());
  s.original.genus_per_component = {2};
  decoder::TopologyCheck check;
  const auto mesh = decoder::decode_surface(s, {}, nullptr, &check);
  ASSERT_FALSE(mesh.has_value());
  EXPECT_EQ(mesh.status().code(), StatusCode::kTopology);
  EXPECT_NE(mesh.status().message().find("genus 1"), std::string::npos) << mesh.status().message();
  EXPECT_NE(mesh.status().message().find("original genus 2"), std::string::npos);
}

TEST(Decoder, CollapsedContoursStillGiveAClosedSurface) {
  Sketch s = test::graph_sketch(test::make_torus(), {0, 0, 1}, 8);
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
      // Under the sanitizers one slicing of the diagonal (x at 8, y at 32,
      // z at 128) per mesh, chosen by its face count: every direction and
      // every density still meet a third of the meshes' memory paths, at a
      // ninth of the cost; the Release suite runs all nine on every mesh.
      if (test::kSanitizedBuild && (s != d || d != static_cast<std::size_t>(row.faces % 3)))
        continue;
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

}  // namespace
}  // namespace ergc
