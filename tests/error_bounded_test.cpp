// The error-bounded encoder (`ergc encode --max-error`, encoder/error_bounded.h):
// every sketch it calls within the target decodes within it, by the meter
// ergc::compare uses and by an independent one; what it stores in the
// header is what it measured.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "compare/mesh_distance.h"
#include "encoder/error_bounded.h"
#include "erg/prepared_mesh.h"
#include "erg/reeb_graph.h"
#include "ergc/compare.h"
#include "ergc/decode.h"
#include "ergc/encode.h"
#include "ergc/mesh_io.h"
#include "ergc/sketch_info.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

struct Shape {
  const char* name;
  Mesh mesh;
  std::size_t nodes, minima, maxima, saddles, arcs;
  long genus;
};

std::vector<Shape> analytic_shapes() {
  return {
      {"sphere", test::make_sphere(1.0, 24, 48), 2, 1, 1, 0, 1, 0},
      // Standing on its rim: minimum, two saddles, maximum, four tubes.
      {"standing torus", test::make_torus(1.0, 0.35, 64, 32, {1, 0, 0}), 4, 1, 1, 2, 4, 1},
  };
}

EncodeSettings within(double max_error) {
  EncodeSettings settings;
  settings.max_error = max_error;
  return settings;
}

TEST(ErrorBounded, AnalyticShapesLandWithinTheTargetByTwoMeters) {
  for (const Shape& shape : analytic_shapes()) {
    // The sanitized build checks one target: the loop decodes many sketches.
    for (double target :
         test::kSanitizedBuild ? std::vector<double>{0.05} : std::vector<double>{0.05, 0.02}) {
      SCOPED_TRACE(std::string(shape.name) + " at " + std::to_string(target));
      auto encoded = encode(shape.mesh, within(target));
      ASSERT_TRUE(encoded.has_value()) << encoded.status().message();
      const EncodeReport& report = encoded->report;
      EXPECT_TRUE(report.error_met);
      EXPECT_LE(report.hausdorff_rel, target);
      EXPECT_GT(report.hausdorff_rel, 0);
      EXPECT_LT(report.mean_rel, report.hausdorff_rel);
      EXPECT_GE(report.trials, 1u);

      // The graph at the chosen slicing is the shape's own.
      const NodeCounts counts = encoded->graph.node_counts();
      EXPECT_EQ(counts.total, shape.nodes);
      EXPECT_EQ(counts.min, shape.minima);
      EXPECT_EQ(counts.max, shape.maxima);
      EXPECT_EQ(counts.saddle, shape.saddles);
      EXPECT_EQ(encoded->graph.arcs.size(), shape.arcs);
      EXPECT_EQ(encoded->graph.genus(), shape.genus);
      // Uniform levels unless the loop added some through node regions.
      if (report.added_levels == 0) {
        EXPECT_EQ(encoded->graph.requested_levels, report.slices);
      } else {
        EXPECT_GE(encoded->graph.levels.size(), report.slices + report.added_levels);
      }

      auto decoded = decode(encoded->bytes, shape.name);
      ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
      EXPECT_TRUE(decoded->topology_ok);
      EXPECT_EQ(decoded->topology.genus, shape.genus);

      // ergc compare reports what the encoder reported.
      CompareSettings compare_settings;
      compare_settings.slices = 8;
      auto comparison = compare(shape.mesh, decoded->mesh, compare_settings);
      ASSERT_TRUE(comparison.has_value());
      EXPECT_NEAR(comparison->hausdorff_rel(), report.hausdorff_rel, 1e-9);
      EXPECT_NEAR(comparison->mean_rel(), report.mean_rel, 1e-9);

      // An independent meter (CGAL's bounded-error Hausdorff distance, no
      // sampling) agrees within 5 %.
      const double diagonal = shape.mesh.bounding_box().diagonal();
      auto exact = mesh_compare::bounded_hausdorff(shape.mesh, decoded->mesh,
                                                   0.005 * report.hausdorff_rel * diagonal);
      ASSERT_TRUE(exact.has_value()) << exact.status().message();
      EXPECT_NEAR(*exact / diagonal, report.hausdorff_rel, 0.05 * report.hausdorff_rel);

      // The header holds the target and the measured values, rounded up.
      auto info = inspect(encoded->bytes, shape.name);
      ASSERT_TRUE(info.has_value());
      EXPECT_EQ(info->container.version, 5);
      EXPECT_DOUBLE_EQ(info->max_error, target);
      EXPECT_GE(info->hausdorff_rel, report.hausdorff_rel);
      EXPECT_LE(info->hausdorff_rel, report.hausdorff_rel + 1e-5);
      EXPECT_GE(info->mean_rel, report.mean_rel);
      EXPECT_LE(info->mean_rel, report.mean_rel + 1e-5);
    }
  }
}

// Real meshes, not only analytic ones: the stored distance of the default
// sketch agrees with CGAL's bounded-error Hausdorff distance within 5 %.
TEST(ErrorBounded, CorpusSketchesAgreeWithTheIndependentMeter) {
  if (test::kSanitizedBuild) GTEST_SKIP() << "the loop and the exact meter: Release suite";
  for (const char* name : {"good/unit_sphere.STL", "good/round.stl", "good/eight.off"}) {
    const std::string path = test::shared_mesh(name);
    if (path.empty()) GTEST_SKIP() << "no corpus at " << ERGC_SHARED_MESHES;
    SCOPED_TRACE(name);
    auto mesh = read_mesh(path);
    ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
    auto encoded = encode(*mesh);
    ASSERT_TRUE(encoded.has_value()) << encoded.status().message();
    EXPECT_TRUE(encoded->report.error_met);
    auto decoded = decode(encoded->bytes, name);
    ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
    const double diagonal = mesh->bounding_box().diagonal();
    const double reported = encoded->report.hausdorff_rel;
    auto exact = mesh_compare::bounded_hausdorff(*mesh, decoded->mesh, 0.005 * reported * diagonal);
    ASSERT_TRUE(exact.has_value()) << exact.status().message();
    EXPECT_NEAR(*exact / diagonal, reported, 0.05 * reported);
  }
}

// Format 5's coarser ring rule cannot bring turbine's sketch under 2 %
// (2.49 % at best); the loop then runs on format 4's finer rule, which
// can, and writes the file as format 4, so the reader decodes it that way.
TEST(ErrorBounded, TheFinerRingRuleOfFormat4TakesOverWhenTheCoarseOneMisses) {
  if (test::kSanitizedBuild) GTEST_SKIP() << "two runs of the loop: Release suite";
  const std::string path = test::shared_mesh("good/turbine.off");
  if (path.empty()) GTEST_SKIP() << "no corpus at " << ERGC_SHARED_MESHES;
  auto mesh = read_mesh(path);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  auto encoded = encode(*mesh);
  ASSERT_TRUE(encoded.has_value()) << encoded.status().message();
  EXPECT_TRUE(encoded->report.error_met);
  EXPECT_LE(encoded->report.hausdorff_rel, 0.02);
  auto info = inspect(encoded->bytes, "turbine.erg");
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->container.version, 4);
  auto decoded = decode(encoded->bytes, "turbine.erg");
  ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
  auto measured = compare(*mesh, decoded->mesh);
  ASSERT_TRUE(measured.has_value()) << measured.status().message();
  EXPECT_LE(measured->hausdorff_rel(), 0.02);
  EXPECT_NEAR(measured->hausdorff_rel(), encoded->report.hausdorff_rel, 0.05 * 0.02);
}

TEST(ErrorBounded, TheSameMeshAndTargetGiveTheSameBytes) {
  const Mesh torus = test::make_torus(1.0, 0.35, 48, 24, {1, 0, 0});
  auto first = encode(torus, within(0.03));
  auto second = encode(torus, within(0.03));
  ASSERT_TRUE(first.has_value() && second.has_value());
  EXPECT_EQ(first->bytes, second->bytes);
}

TEST(ErrorBounded, AnUnreachableTargetGivesTheClosestSketchAndSaysSo) {
  if (test::kSanitizedBuild) GTEST_SKIP() << "climbs every slicing: run in the Release suite";
  const Mesh sphere = test::make_sphere(1.0, 8, 16);
  auto encoded = encode(sphere, within(1e-4));
  ASSERT_TRUE(encoded.has_value()) << encoded.status().message();
  EXPECT_FALSE(encoded->report.error_met);
  EXPECT_GT(encoded->report.hausdorff_rel, 1e-4);
  EXPECT_LT(encoded->report.hausdorff_rel, 0.05);
  auto decoded = decode(encoded->bytes, "sphere");
  ASSERT_TRUE(decoded.has_value());
  auto comparison = compare(sphere, decoded->mesh);
  ASSERT_TRUE(comparison.has_value());
  EXPECT_NEAR(comparison->hausdorff_rel(), encoded->report.hausdorff_rel, 1e-9);
  auto info = inspect(encoded->bytes, "sphere");
  ASSERT_TRUE(info.has_value());
  EXPECT_DOUBLE_EQ(info->max_error, 1e-4);
  EXPECT_GT(info->hausdorff_rel, 1e-4);
}

TEST(ErrorBounded, FixedSlicingStoresNoErrorRecord) {
  EncodeSettings fixed = within(0);
  fixed.graph.slices = 12;
  auto encoded = encode(test::make_sphere(), fixed);
  ASSERT_TRUE(encoded.has_value());
  EXPECT_EQ(encoded->report.max_error, 0);
  EXPECT_EQ(encoded->report.slices, 12);
  auto info = inspect(encoded->bytes, "sphere");
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->max_error, 0);
  EXPECT_EQ(info->hausdorff_rel, 0);
}

// The graphs of `prepared` as the loop asks for them, the last one and its
// slice count kept for a scripted meter to look at.
struct LastGraph {
  ReebGraph graph;
  int slices = 0;
};
encoder::GraphAtSlices recording_graph_at(const erg::PreparedMesh& prepared, LastGraph& last) {
  return [&prepared, &last](int slices, const std::vector<double>& levels) {
    GraphSettings settings;
    settings.slices = slices;
    settings.levels = levels;
    auto built = erg::build_erg(prepared, settings);
    if (built) last.graph = *built, last.slices = slices;
    return built;
  };
}

// The loop under a scripted meter that decodes nothing coarser than 16
// slices and there shows one far place a round, the lowest contour of the
// arc without a section, the distance falling by a tenth of the target
// with each section: only a section at each of its 14 inner contours
// brings it within the target, after 15 rounds. The loop once gave up a
// slicing after 12 (fandisk at 1 % stayed at 1.83 %).
TEST(ErrorBounded, ASlicingGetsAsManyRoundsAsItsSectionsKeepHelping) {
  Mesh tall = test::make_sphere(1.0, 24, 48);
  for (Vec3& p : tall.positions) p.z *= 4;
  auto prepared = erg::prepare_mesh(tall);
  ASSERT_TRUE(prepared.has_value());
  const double target = 0.01 * prepared->topology.bounding_box.diagonal();
  LastGraph last;
  const encoder::GraphAtSlices graph_at = recording_graph_at(*prepared, last);
  const encoder::SketchMeter measure = [&](const Sketch& sketch, bool decode, double far_from) {
    encoder::SketchTrial trial;
    trial.bytes = 100 + 10 * sketch.contours.size();
    if (!decode || last.slices < 16) return Expected<encoder::SketchTrial>(trial);
    trial.decoded = true;
    std::size_t missing = 0;
    for (const Arc& arc : last.graph.arcs) {
      for (std::size_t k = 1; k + 1 < arc.contours.size(); ++k) {
        const Contour& c = last.graph.contours[arc.contours[k]];
        const bool kept = std::any_of(sketch.contours.begin(), sketch.contours.end(),
                                      [&](const SketchContour& s) {
                                        return std::abs(sketch.levels[s.level] - c.height) < 1e-9;
                                      });
        if (!kept && missing++ == 0) trial.far.push_back({c.points.front(), 2 * far_from});
      }
    }
    trial.hausdorff = missing == 0 ? 0.5 * far_from : far_from * (1 + 0.1 * double(missing));
    return Expected<encoder::SketchTrial>(trial);
  };
  auto bounded =
      encoder::encode_within(target, 0.5, prepared->topology, within(0.01), graph_at, measure);
  ASSERT_TRUE(bounded.has_value()) << bounded.status().message();
  EXPECT_TRUE(bounded->met);
  EXPECT_EQ(bounded->slices, 16);
  ASSERT_EQ(bounded->graph.arcs.size(), 1u);
  EXPECT_EQ(bounded->graph.arcs[0].contours.size(), 16u);
  EXPECT_EQ(bounded->sections, 14u);
}

// What the bare critical sections of a slicing cost is far from monotone
// in the slice count on CAD shapes (ADIS16480 turned 30 and 20 degrees:
// 412 B at 8 slices, 2,550 B at 32, 746 B at 64), so a slicing dearer
// than the best sketch so far is passed over, not the end of the climb.
// Under a meter that finds every sketch within the target, the cheapest
// slicing after a dearer one is chosen (the loop once stopped at 8 and
// kept 6).
TEST(ErrorBounded, ASlicingDearerThanTheBestDoesNotEndTheClimb) {
  auto prepared = erg::prepare_mesh(test::make_sphere(1.0, 24, 48));
  ASSERT_TRUE(prepared.has_value());
  const double target = 0.02 * prepared->topology.bounding_box.diagonal();
  LastGraph last;
  const encoder::GraphAtSlices graph_at = recording_graph_at(*prepared, last);
  const encoder::SketchMeter measure = [&](const Sketch&, bool decode, double far_from) {
    encoder::SketchTrial trial;
    trial.bytes = last.slices == 6 ? 500 : last.slices == 8 ? 900 : last.slices == 12 ? 300 : 1000;
    trial.decoded = decode;
    trial.hausdorff = 0.5 * far_from;
    return Expected<encoder::SketchTrial>(trial);
  };
  auto bounded =
      encoder::encode_within(target, 0.5, prepared->topology, within(0.02), graph_at, measure);
  ASSERT_TRUE(bounded.has_value()) << bounded.status().message();
  EXPECT_TRUE(bounded->met);
  EXPECT_EQ(bounded->slices, 12);
  EXPECT_EQ(bounded->trial.bytes, 300u);
  EXPECT_EQ(last.slices, 24);  // two dearer slicings after the best end the climb
}

TEST(ErrorBounded, SettingsOutOfRangeAreRefused) {
  const Mesh sphere = test::make_sphere(1.0, 8, 16);
  for (double bad : {-0.01, 1.0, 1e-6, std::nan("")}) {
    auto encoded = encode(sphere, within(bad));
    ASSERT_FALSE(encoded.has_value()) << bad;
    EXPECT_EQ(encoded.status().code(), StatusCode::kUsage);
  }
  EncodeSettings with_levels = within(0.02);
  with_levels.graph.levels = {-0.5, 0.0, 0.5};
  auto encoded = encode(sphere, with_levels);
  ASSERT_FALSE(encoded.has_value());
  EXPECT_EQ(encoded.status().code(), StatusCode::kUsage);
}

}  // namespace
}  // namespace ergc
