// Decimation after blending (decoder/decimation.h, issue 19): fewer
// triangles, the genus kept, the distance to the undecimated surface within
// the bound as CGAL's bounded-error Hausdorff distance measures it.
#include "decoder/decimation.h"

#include <gtest/gtest.h>

#include <string>

#include "compare/mesh_distance.h"
#include "core/topology.h"
#include "ergc/decode.h"
#include "ergc/files.h"
#include "ergc/mesh_io.h"
#include "formats/compact_glb.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

// The meter ergc::decode uses, at fewer samples (the test checks the result
// independently).
decoder::DistanceMeter meter_for(const Mesh& reference) {
  return [&reference](const Mesh& candidate) -> Expected<double> {
    auto d = mesh_compare::mesh_distance(reference, candidate, 20000);
    if (!d) return d.status();
    return d->hausdorff;
  };
}

void expect_same_topology(const Mesh& a, const Mesh& b) {
  const TopologyReport ra = measure_topology(a), rb = measure_topology(b);
  EXPECT_TRUE(rb.closed);
  EXPECT_TRUE(rb.manifold);
  EXPECT_TRUE(rb.consistently_oriented);
  EXPECT_EQ(rb.euler, ra.euler);
  EXPECT_EQ(rb.components.size(), ra.components.size());
  EXPECT_EQ(rb.genus, ra.genus);
}

TEST(Decimation, SphereWithinTheBoundByBoundedHausdorff) {
  const Mesh sphere = test::make_sphere(1.0, 24, 48);
  const double bound = 0.01;
  decoder::DecimationReport report;
  auto out = decoder::decimate_surface(sphere, {bound, 0}, meter_for(sphere), &report);
  ASSERT_TRUE(out.has_value()) << out.status().message();
  EXPECT_EQ(report.triangles_before, sphere.triangles.size());
  EXPECT_LT(out->triangles.size(), sphere.triangles.size() * 6 / 10);
  expect_same_topology(sphere, *out);
  EXPECT_LE(report.distance, bound);
  auto exact = mesh_compare::bounded_hausdorff(sphere, *out, bound / 100);
  ASSERT_TRUE(exact.has_value()) << exact.status().message();
  EXPECT_LE(*exact, bound);
}

// The guard holds both directions, so the meter finds the first try within
// the bound: holding only the undecimated surface near the result let faces
// bridge folds of a decoded surface (fertility's first try was at 1.3x the
// bound), and on some meshes every retry then missed too.
TEST(Decimation, TheFirstTryMeetsTheBoundOnADecodedSurface) {
  if (test::kSanitizedBuild) GTEST_SKIP() << "decodes and decimates a golden sketch";
  auto bytes = read_file(std::string(ERGC_TEST_DATA) + "/fertility_v5.erg");
  ASSERT_TRUE(bytes.has_value());
  DecodeSettings full;
  full.max_error = 0;
  auto decoded = decode(*bytes, "fertility_v5.erg", full);
  ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
  auto info = inspect(*bytes, "fertility_v5.erg");
  ASSERT_TRUE(info.has_value());
  const Mesh& surface = decoded->mesh;
  const double bound =
      info->max_error * kDefaultDecimationShare * info->original.bounding_box.diagonal();
  decoder::DecimationReport report;
  auto out = decoder::decimate_surface(surface, {bound, 0}, meter_for(surface), &report);
  ASSERT_TRUE(out.has_value()) << out.status().message();
  EXPECT_EQ(report.attempts, 1);
  EXPECT_LT(out->triangles.size(), surface.triangles.size() / 2);
  expect_same_topology(surface, *out);
  auto exact = mesh_compare::bounded_hausdorff(surface, *out, bound / 100);
  ASSERT_TRUE(exact.has_value()) << exact.status().message();
  EXPECT_LE(*exact, bound);
}

TEST(Decimation, TorusToATriangleBudgetKeepsGenusOne) {
  const Mesh torus = test::make_torus(1.0, 0.35, 64, 32);
  for (std::size_t budget : {2000u, 500u, 100u}) {
    auto out = decoder::decimate_surface(torus, {0, budget}, meter_for(torus));
    ASSERT_TRUE(out.has_value()) << out.status().message();
    EXPECT_LE(out->triangles.size(), budget);
    EXPECT_GE(out->triangles.size(), budget - 2);  // a collapse removes two
    expect_same_topology(torus, *out);
  }
}

TEST(Decimation, AnUnreachableBudgetIsAUsageErrorNamingTheLeastCount) {
  const Mesh torus = test::make_torus(1.0, 0.35, 32, 16);
  // A torus needs at least 7 vertices, hence 14 triangles.
  auto out = decoder::decimate_surface(torus, {0, 8}, meter_for(torus));
  ASSERT_FALSE(out.has_value());
  EXPECT_EQ(out.status().code(), StatusCode::kUsage);
  EXPECT_NE(out.status().message().find("without changing the topology"), std::string::npos)
      << out.status().message();
}

TEST(Decimation, ABoundOfZeroOrAFlatBudgetKeepsEveryTriangle) {
  const Mesh box = test::make_box({0, 0, 0}, {1, 1, 1}, 4);
  auto same = decoder::decimate_surface(box, {0, 0}, meter_for(box));
  ASSERT_TRUE(same.has_value());
  EXPECT_EQ(same->triangles, box.triangles);
  auto within = decoder::decimate_surface(box, {0, box.triangles.size()}, meter_for(box));
  ASSERT_TRUE(within.has_value());
  EXPECT_EQ(within->triangles, box.triangles);
}

// The golden sketches decode with --decimate's bound: fewer triangles,
// the original's topology, and within half the encoding error of the
// undecimated decode.
TEST(Decimation, GoldenSketchesDecodeWithinTheirDefaultBound) {
  if (test::kSanitizedBuild) GTEST_SKIP() << "decodes three sketches twice";
  for (const char* name : {"fertility_v3.erg", "torus_v3.erg", "sphere_v3.erg"}) {
    SCOPED_TRACE(name);
    auto bytes = read_file(std::string(ERGC_TEST_DATA) + "/" + name);
    ASSERT_TRUE(bytes.has_value());
    DecodeSettings full;
    full.max_error = 0;
    auto undecimated = decode(*bytes, name, full);
    ASSERT_TRUE(undecimated.has_value()) << undecimated.status().message();
    auto info = inspect(*bytes, name);
    ASSERT_TRUE(info.has_value());
    DecodeSettings within_sketch_error;
    within_sketch_error.decimate = true;
    auto decimated = decode(*bytes, name, within_sketch_error);
    ASSERT_TRUE(decimated.has_value()) << decimated.status().message();
    EXPECT_TRUE(decimated->topology_ok);
    EXPECT_EQ(decimated->triangles_before_decimation, undecimated->mesh.triangles.size());
    EXPECT_LT(decimated->mesh.triangles.size(), undecimated->mesh.triangles.size());
    const double relative =
        info->max_error > 0 ? info->max_error * kDefaultDecimationShare : kDefaultDecimationError;
    const double bound = relative * info->original.bounding_box.diagonal();
    auto d = mesh_compare::mesh_distance(undecimated->mesh, decimated->mesh, 200000);
    ASSERT_TRUE(d.has_value());
    EXPECT_LE(d->hausdorff, bound);
    EXPECT_NEAR(decimated->decimation_error * info->original.bounding_box.diagonal(), d->hausdorff,
                0.2 * bound);
    // The GLB's quantization at the bits the decode picked rounds within a
    // tenth of the bound, with fewer bits than the 14 of a fixed default,
    // and the file reads back as the same closed surface.
    EXPECT_LT(decimated->position_bits, 14);
    auto glb = formats::write_compact_glb(decimated->mesh, {decimated->position_bits, true, true});
    ASSERT_TRUE(glb.has_value()) << glb.status().message();
    auto back = read_mesh_from_memory(*glb, "decimated.glb");
    ASSERT_TRUE(back.has_value()) << back.status().message();
    const TopologyReport topology = measure_topology(*back);
    EXPECT_TRUE(topology.is_closed_orientable_manifold());
    EXPECT_EQ(topology.genus, decimated->topology.genus);
    auto rounding = mesh_compare::mesh_distance(decimated->mesh, *back, 20000);
    ASSERT_TRUE(rounding.has_value());
    EXPECT_LE(rounding->hausdorff, 0.1 * bound);
  }
}

TEST(Decimation, ATriangleBudgetHoldsOnAGoldenSketch) {
  if (test::kSanitizedBuild) GTEST_SKIP() << "decodes fertility";
  auto bytes = read_file(std::string(ERGC_TEST_DATA) + "/fertility_v3.erg");
  ASSERT_TRUE(bytes.has_value());
  DecodeSettings settings;
  settings.max_triangles = 400;
  auto decoded = decode(*bytes, "fertility_v3.erg", settings);
  ASSERT_TRUE(decoded.has_value()) << decoded.status().message();
  EXPECT_TRUE(decoded->topology_ok);
  EXPECT_LE(decoded->mesh.triangles.size(), 400u);
  EXPECT_EQ(decoded->topology.genus, 4);
}

}  // namespace
}  // namespace ergc
