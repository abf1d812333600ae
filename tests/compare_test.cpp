// Mesh comparison (issue 5): sampled symmetric distances and self-intersection,
// and the decoder's fidelity measured with them.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "compare/mesh_distance.h"
#include "container/container.h"
#include "core/topology.h"
#include "decoder/patch_crossing.h"
#include "decoder/reconstruction.h"
#include "encoder/sketch_builder.h"
#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "ergc/compare.h"
#include "ergc/mesh_io.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

// A mesh prepared for the ERG, and its graph.
struct Graphed {
  erg::PreparedMesh prepared;
  ReebGraph graph;
};

// The graph of `mesh` along `direction` at `slices` levels; empty (with a
// test failure saying why) when the mesh cannot be prepared or sliced.
std::optional<Graphed> graph_of(const Mesh& mesh, Vec3 direction, int slices) {
  auto prepared = erg::prepare_mesh(mesh);
  EXPECT_TRUE(prepared.has_value()) << prepared.status().message();
  if (!prepared) return std::nullopt;
  GraphSettings options;
  options.direction = direction;
  options.slices = slices;
  auto graph = erg::build_erg(*prepared, options);
  EXPECT_TRUE(graph.has_value()) << graph.status().message();
  if (!graph) return std::nullopt;
  return Graphed{std::move(*prepared), std::move(*graph)};
}

Mesh decoded(const Mesh& mesh, Vec3 direction, int slices, int sections,
             DecodeStats* stats = nullptr) {
  const auto g = graph_of(mesh, direction, slices);
  if (!g) return Mesh{};
  auto out = decoder::decode_surface(
      encoder::build_sketch(g->graph, g->prepared.topology, {sections}), {}, stats);
  EXPECT_TRUE(out.has_value()) << out.status().message();
  return out ? *out : Mesh{};
}

// A torus tilted a little from lying flat: its lowest and highest sections
// are horseshoes that close around the hole at a saddle.
Mesh nearly_flat_torus() {
  const Vec3 axis = Vec3{0.2, 0, 1} * (1.0 / std::sqrt(1.04));
  return test::make_torus(1.0, 0.35, 64, 32, axis);
}

TEST(Compare, IdenticalMeshesAreAtDistanceZero) {
  const Mesh s = test::make_sphere();
  const auto d = mesh_compare::mesh_distance(s, s, 1000);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->hausdorff, 0.0, 1e-12);
  EXPECT_NEAR(d->mean, 0.0, 1e-12);
}

TEST(Compare, NormalDeviationIsZeroAgainstItselfAndHalfATurnReversed) {
  const Mesh s = test::make_sphere();
  const auto same = mesh_compare::mesh_distance(s, s, 5000);
  ASSERT_TRUE(same.has_value());
  EXPECT_NEAR(same->normal_deviation_deg, 0.0, 1e-5);
  Mesh reversed = s;
  for (Triangle& t : reversed.triangles) std::swap(t[1], t[2]);
  const auto flipped = mesh_compare::mesh_distance(s, reversed, 5000);
  ASSERT_TRUE(flipped.has_value());
  EXPECT_NEAR(flipped->normal_deviation_deg, 180.0, 1e-5);
}

// ergc::compare takes a closed mesh's normals pointing out: a sphere wound
// inward is at no angle from itself wound outward, and two spheres wound
// inward are not either; its distances stay those of the meshes as given.
// An open mesh keeps the winding it has.
TEST(Compare, TheVerbComparesOutwardNormalsHoweverAMeshIsWound) {
  const Mesh outward = test::make_sphere();
  Mesh inward = outward;
  for (Triangle& t : inward.triangles) std::swap(t[1], t[2]);
  CompareSettings settings;
  settings.samples_per_mesh = 5000;
  using Pair = std::pair<const Mesh*, const Mesh*>;
  for (const auto& [a, b] :
       {Pair{&inward, &outward}, Pair{&outward, &inward}, Pair{&inward, &inward}}) {
    const auto c = compare(*a, *b, settings);
    ASSERT_TRUE(c.has_value()) << c.status().message();
    EXPECT_NEAR(c->normal_deviation_deg, 0.0, 1e-5);
    EXPECT_NEAR(c->hausdorff, 0.0, 1e-12);
  }
  // The distances are those of the meshes as given, bit for bit: what the
  // encoder stores for an original wound inward is what compare gives.
  const Mesh smaller = test::make_sphere(0.9, 12, 24);
  const auto c = compare(inward, smaller, settings);
  const auto d = mesh_compare::mesh_distance(inward, smaller, 5000);
  ASSERT_TRUE(c.has_value() && d.has_value());
  EXPECT_EQ(c->hausdorff, d->hausdorff);
  EXPECT_EQ(c->mean, d->mean);
  EXPECT_LT(c->normal_deviation_deg, 20.0);
  EXPECT_GT(d->normal_deviation_deg, 160.0);
  Mesh open_outward = outward, open_inward = inward;
  open_outward.triangles.pop_back();
  open_inward.triangles.pop_back();
  const auto open = compare(open_outward, open_inward, settings);
  ASSERT_TRUE(open.has_value()) << open.status().message();
  EXPECT_NEAR(open->normal_deviation_deg, 180.0, 1e-5);
}

// A unit square and the same square turned by 30 degrees about its middle
// line: every nearest point lies on a triangle of the other plane, so every
// sample's angle is exactly 30 degrees, both ways.
TEST(Compare, NormalDeviationOfATiltedPlaneIsItsAngle) {
  Mesh flat;
  flat.positions = {{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}};
  Mesh tilted = flat;
  const double angle = 30 * M_PI / 180;
  for (Vec3& p : tilted.positions) p = {p.x, p.y * std::cos(angle), p.y * std::sin(angle)};
  const auto d = mesh_compare::mesh_distance(flat, tilted, 5000);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->normal_deviation_deg, 30.0, 1e-6);
}

// A sphere against its faceted version: the finer the facets, the smaller
// the angle, and it stays below the angle one facet spans.
TEST(Compare, NormalDeviationShrinksAsFacetsGetFiner) {
  const Mesh fine = test::make_sphere(1.0, 96, 192);
  const auto coarse = mesh_compare::mesh_distance(fine, test::make_sphere(1.0, 12, 24), 20000);
  const auto finer = mesh_compare::mesh_distance(fine, test::make_sphere(1.0, 24, 48), 20000);
  ASSERT_TRUE(coarse && finer);
  EXPECT_GT(coarse->normal_deviation_deg, 1.5 * finer->normal_deviation_deg);
  EXPECT_LT(coarse->normal_deviation_deg, 15.0);  // one of 12 rings spans 15 degrees
  EXPECT_GT(finer->normal_deviation_deg, 0.5);
}

TEST(Compare, ConcentricSpheresAreTheirRadiiApart) {
  const auto d = mesh_compare::mesh_distance(test::make_sphere(1.0, 48, 96),
                                             test::make_sphere(1.5, 48, 96), 20000);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->hausdorff, 0.5, 0.01);
  EXPECT_NEAR(d->mean, 0.5, 0.01);
}

TEST(Compare, DistancesAtEveryScaleAndOffsetTheReadersAccept) {
  // Near the readers' smallest size (1e-50) CGAL's sampling and distance
  // filters met infinities and NaNs (SIGFPE in GMP); near their largest
  // coordinates (1e38) squared distances overflowed. Concentric spheres stay
  // their radii apart, scaled, at any scale, and far from the origin.
  const Mesh inner = test::make_sphere(1.0, 48, 96), outer = test::make_sphere(1.5, 48, 96);
  const auto unit = mesh_compare::mesh_distance(inner, outer, 20000);
  ASSERT_TRUE(unit.has_value());
  struct Placement {
    double scale;
    Vec3 offset;
  };
  for (const Placement& placement :
       {Placement{1e-48, {}}, Placement{3e-40, {1e-38, 0, 0}}, Placement{2e37, {}},
        Placement{1e20, {1e30, -1e30, 0}}, Placement{1, {1e8, 0, 0}}}) {
    Mesh a = inner, b = outer;
    for (Mesh* m : {&a, &b}) {
      for (Vec3& p : m->positions) p = p * placement.scale + placement.offset;
    }
    const auto d = mesh_compare::mesh_distance(a, b, 20000);
    ASSERT_TRUE(d.has_value()) << placement.scale << ": " << d.status().message();
    // Far from the origin the spheres' own coordinates are rounded.
    const double rounding =
        std::max(std::abs(placement.offset.x), std::abs(placement.offset.y)) * 1e-15;
    EXPECT_NEAR(d->hausdorff, unit->hausdorff * placement.scale,
                1e-9 * placement.scale + 4 * rounding)
        << placement.scale;
    EXPECT_NEAR(d->mean, unit->mean * placement.scale, 1e-9 * placement.scale + 4 * rounding);
    EXPECT_EQ(mesh_compare::self_intersects(a), std::optional<bool>(false));
  }
}

// Beyond what the readers accept (1e-290 spheres at x = 1e30, which
// Python's arrays let through): the frame cannot round its centre to a
// multiple of so small a scale and keeps the exact middle, so the distance
// is that of the spheres flattened by x's rounding, not an infinity's NaN.
TEST(Compare, ATinyMeshFarOutIsMeasuredWithoutInfinities) {
  Mesh a = test::make_sphere(1.0, 12, 24), b = test::make_sphere(1.5, 12, 24);
  for (Mesh* m : {&a, &b}) {
    for (Vec3& p : m->positions) p = p * 1e-290 + Vec3{1e30, 0, 0};
  }
  const auto d = mesh_compare::mesh_distance(a, b, 1000);
  ASSERT_TRUE(d.has_value()) << d.status().message();
  EXPECT_TRUE(std::isfinite(d->hausdorff) && std::isfinite(d->mean));
  EXPECT_GT(d->hausdorff, 0.2e-290);  // the flat discs' rims, 0.5e-290 apart
  EXPECT_LT(d->hausdorff, 1e-290);
}

TEST(Compare, EmptyMeshIsAUsageError) {
  EXPECT_EQ(mesh_compare::mesh_distance(Mesh{}, test::make_sphere()).status().code(),
            StatusCode::kUsage);
}

TEST(Compare, ParallelQueriesAreReproducibleAndReportMonotoneProgress) {
  // Enough samples for dozens of query chunks shared by the worker threads.
  const Mesh inner = test::make_sphere(1.0, 24, 48), outer = test::make_sphere(1.5, 24, 48);
  std::vector<double> seen;
  const auto first =
      mesh_compare::mesh_distance(inner, outer, 60000, [&](double done) { seen.push_back(done); });
  const auto second = mesh_compare::mesh_distance(inner, outer, 60000);
  ASSERT_TRUE(first.has_value() && second.has_value());
  EXPECT_NEAR(first->hausdorff, 0.5, 0.02);
  EXPECT_EQ(first->hausdorff, second->hausdorff);
  EXPECT_EQ(first->mean, second->mean);  // per-chunk sums added in order
  EXPECT_EQ(first->samples, second->samples);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_GE(seen[i], i ? seen[i - 1] : 0.0);
    EXPECT_LE(seen[i], 1.0);
  }
}

// The encoder's full check reuses the original's tree and samples: it must
// report what mesh_distance (and so `ergc compare`) does, to the last bit,
// for a mesh inside the reference's box, one bulging out of it (a decoded
// surface: the same frame, so the reference's samples are reused) and,
// through mesh_distance itself, for one far outside it.
TEST(Compare, AReferenceDistanceIsMeshDistanceBitForBit) {
  const Mesh reference = test::make_torus(1.0, 0.35, 48, 24);
  auto meter = mesh_compare::ReferenceDistance::build(reference, 20000);
  ASSERT_TRUE(meter.has_value()) << meter.status().message();
  Mesh far_away = test::make_sphere(0.5, 12, 24);
  for (Vec3& p : far_away.positions) p = p + Vec3{5, 0, 0};
  for (const Mesh& mesh :
       {test::make_sphere(0.3, 12, 24), test::make_torus(1.0, 0.3, 24, 12),
        test::make_torus(1.02, 0.37, 24, 12), test::make_sphere(1.6, 12, 24), far_away}) {
    const auto reused = meter->measure(mesh);
    const auto fresh = mesh_compare::mesh_distance(reference, mesh, 20000);
    ASSERT_TRUE(reused.has_value() && fresh.has_value());
    EXPECT_EQ(reused->hausdorff, fresh->hausdorff);
    EXPECT_EQ(reused->a_to_b, fresh->a_to_b);
    EXPECT_EQ(reused->b_to_a, fresh->b_to_a);
    EXPECT_EQ(reused->mean, fresh->mean);
    EXPECT_EQ(reused->samples, fresh->samples);
    EXPECT_EQ(reused->normal_deviation_deg, fresh->normal_deviation_deg);
  }
  EXPECT_EQ(meter->measure(Mesh{}).status().code(), StatusCode::kUsage);
  EXPECT_EQ(mesh_compare::ReferenceDistance::build(Mesh{}, 100).status().code(),
            StatusCode::kUsage);
}

// The distance from `p` to triangle a-b-c, found independently of the
// meter: to its plane where the foot lies inside, else to the nearest edge.
double brute_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto segment = [&](const Vec3& s, const Vec3& e) {
    const Vec3 d = e - s;
    const double t = std::clamp(dot(p - s, d) / dot(d, d), 0.0, 1.0);
    const Vec3 off = p - (s + d * t);
    return std::sqrt(dot(off, off));
  };
  const Vec3 n = cross(b - a, c - a);
  const double height = dot(p - a, n) / std::sqrt(dot(n, n));
  const Vec3 foot = p - n * (dot(p - a, n) / dot(n, n));
  const bool inside = dot(cross(b - a, foot - a), n) >= 0 && dot(cross(c - b, foot - b), n) >= 0 &&
                      dot(cross(a - c, foot - c), n) >= 0;
  if (inside) return std::abs(height);
  return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

double brute_distance(const Vec3& p, const Mesh& mesh) {
  double best = HUGE_VAL;
  for (const Triangle& t : mesh.triangles) {
    best = std::min(
        best, brute_distance(p, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]));
  }
  return best;
}

// A torus whose tube is pushed in and out along its length: distances to a
// plain torus that vary from sample to sample.
Mesh wavy_torus() {
  Mesh m = test::make_torus(1.0, 0.35, 48, 24);
  for (Vec3& p : m.positions) {
    const double angle = std::atan2(p.y, p.x);
    const Vec3 centre{std::cos(angle), std::sin(angle), 0};
    p = centre + (p - centre) * (1 + 0.15 * std::sin(5 * angle));
  }
  return m;
}

// The loop's meter searches only for samples that may lie farther than
// its threshold: every far sample it reports is at its true distance (a
// search over every triangle), and with a threshold it reports exactly
// the far samples it reports without one, above that threshold.
TEST(Compare, TheLoopMetersFarSamplesAreExactAndOnlySkippedBelowTheThreshold) {
  const Mesh reference = test::make_torus(1.0, 0.35, 48, 24), mesh = wavy_torus();
  auto meter = mesh_compare::ReferenceMeter::build(reference, 3000, 3000);
  ASSERT_TRUE(meter.has_value()) << meter.status().message();
  const auto all = meter->measure(mesh, 0, 100000);
  ASSERT_TRUE(all.has_value()) << all.status().message();
  ASSERT_GT(all->far.size(), 5000u);
  for (std::size_t i = 0; i < all->far.size(); i += 37) {
    const mesh_compare::FarSample& f = all->far[i];
    EXPECT_NEAR(f.distance, brute_distance(f.point, f.on_reference ? mesh : reference), 1e-12) << i;
  }
  const double threshold = 0.03;  // the largest distance is about 0.05
  ASSERT_GT(all->hausdorff(), threshold);
  const auto above = meter->measure(mesh, threshold, 100000);
  ASSERT_TRUE(above.has_value());
  // The same samples at the same distances (equal distances, frequent on a
  // torus, may come in either order).
  using Key = std::tuple<double, double, double, double, bool>;
  const auto keys = [&](const std::vector<mesh_compare::FarSample>& far) {
    std::vector<Key> out;
    for (const mesh_compare::FarSample& f : far) {
      if (f.distance > threshold) {
        out.emplace_back(f.distance, f.point.x, f.point.y, f.point.z, f.on_reference);
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(keys(above->far).size(), above->far.size());
  EXPECT_EQ(keys(above->far), keys(all->far));
  EXPECT_EQ(above->reference_to_mesh, all->reference_to_mesh);
  EXPECT_EQ(above->mesh_to_reference, all->mesh_to_reference);
  // Above the largest distance nothing is far, and the bound stays below it.
  const auto none = meter->measure(mesh, 1.0, 100000);
  ASSERT_TRUE(none.has_value());
  EXPECT_TRUE(none->far.empty());
  EXPECT_LE(none->hausdorff(), 1.0);
}

// The decimation check's meter searches only samples that could be the
// farthest: it must still find the one far sample of a single bump (a
// sample skipped that should not be is missed), in either direction, and
// give mesh_distance's value.
TEST(Compare, TheHausdorffOnlyMeterFindsASingleBump) {
  const Mesh sphere = test::make_sphere(1.0, 24, 48);
  const Mesh bumped = [&] {
    Mesh out = sphere;
    out.positions[300] = out.positions[300] * 1.2;
    return out;
  }();
  for (const auto& [a, b] : {std::pair{&sphere, &bumped}, std::pair{&bumped, &sphere}}) {
    const auto full = mesh_compare::mesh_distance(*a, *b, 20000);
    const auto largest = mesh_compare::hausdorff_distance(*a, *b, 20000);
    ASSERT_TRUE(full.has_value() && largest.has_value());
    EXPECT_GT(full->hausdorff, 0.15);  // the bump's apex, a vertex sample
    EXPECT_NEAR(*largest, full->hausdorff, 1e-12 * full->hausdorff);
  }
  const auto twisted = mesh_compare::mesh_distance(wavy_torus(), test::make_torus(), 20000);
  const auto twisted_largest =
      mesh_compare::hausdorff_distance(wavy_torus(), test::make_torus(), 20000);
  ASSERT_TRUE(twisted.has_value() && twisted_largest.has_value());
  EXPECT_NEAR(*twisted_largest, twisted->hausdorff, 1e-12 * twisted->hausdorff);
}

// The encoder's loop meter shares the full meter's tree of the original:
// it measures what a meter built on its own does.
TEST(Compare, ALoopMeterSharingTheFullMetersTreeMeasuresTheSame) {
  const Mesh reference = test::make_torus(1.0, 0.35, 48, 24), mesh = wavy_torus();
  auto own = mesh_compare::ReferenceMeter::build(reference, 3000, 500);
  auto exact = mesh_compare::ReferenceDistance::build(reference, 5000);
  ASSERT_TRUE(own.has_value() && exact.has_value());
  auto shared = mesh_compare::ReferenceMeter::build(*exact, 3000, 500);
  ASSERT_TRUE(shared.has_value());
  const auto a = own->measure(mesh, 0.02), b = shared->measure(mesh, 0.02);
  ASSERT_TRUE(a.has_value() && b.has_value());
  ASSERT_GT(a->far.size(), 100u);
  EXPECT_EQ(a->reference_to_mesh, b->reference_to_mesh);
  EXPECT_EQ(a->mesh_to_reference, b->mesh_to_reference);
  ASSERT_EQ(a->far.size(), b->far.size());
  for (std::size_t i = 0; i < a->far.size(); ++i) {
    EXPECT_EQ(a->far[i].distance, b->far[i].distance) << i;
    EXPECT_EQ(a->far[i].point.x, b->far[i].point.x) << i;
  }
}

// compare's search of the nearest point (nearer boxes first, pruned by
// squared distances in doubles) finds the nearest triangle: every vertex
// of a torus and of a wavy one shifted is at the distance a search of
// every triangle of the other gives.
TEST(Compare, NearestPointsAreThoseOfASearchOverEveryTriangle) {
  const Mesh a = wavy_torus();
  Mesh b = test::make_torus(1.0, 0.35, 40, 20);
  for (Vec3& p : b.positions) p = p + Vec3{0.01, -0.02, 0.015};
  auto meter = mesh_compare::ReferenceMeter::build(a, 0, 0);
  ASSERT_TRUE(meter.has_value());
  const auto m = meter->measure(b, 0, 1000000);
  ASSERT_TRUE(m.has_value());
  ASSERT_EQ(m->far.size(), a.positions.size() + b.positions.size());  // none at distance 0
  for (const mesh_compare::FarSample& f : m->far) {
    ASSERT_NEAR(f.distance, brute_distance(f.point, f.on_reference ? b : a), 1e-12);
  }
}

TEST(Compare, SelfIntersectionIsFound) {
  EXPECT_EQ(mesh_compare::self_intersects(test::make_torus()), std::optional<bool>(false));
  Mesh two = test::make_sphere();
  test::append(two, test::make_sphere(1.0, 24, 48, {0.5, 0, 0}));
  EXPECT_EQ(mesh_compare::self_intersects(two), std::optional<bool>(true));
}

// One analytic shape per case, so that the five run in parallel and a failure
// names its shape.
struct AnalyticShape {
  const char* name;
  Mesh (*make)();
};

const AnalyticShape kAnalyticShapes[] = {{"sphere", [] { return test::make_sphere(); }},
                                         {"torus_standing",
                                          [] {
                                            return test::make_torus(1.0, 0.35, 64, 32, {1, 0, 0});
                                          }},
                                         {"torus_lying", [] { return test::make_torus(); }},
                                         {"torus_tilted", nearly_flat_torus},
                                         {"plate", [] { return test::make_plate_with_holes(3); }}};

void PrintTo(const AnalyticShape& shape, std::ostream* out) { *out << shape.name; }

class MoreSections : public testing::TestWithParam<AnalyticShape> {};

TEST_P(MoreSections, GiveASmallerDistance) {
  const Mesh shape = GetParam().make();
  const double diagonal = shape.bounding_box().diagonal();
  double coarse = 0, fine = 0;
  for (int slices : {8, 128}) {
    const Mesh out = decoded(shape, {0, 0, 1}, slices, 1000);
    const auto d = mesh_compare::mesh_distance(shape, out, 20000);
    ASSERT_TRUE(d.has_value());
    (slices == 8 ? coarse : fine) = d->hausdorff;
  }
  EXPECT_LT(fine, coarse);
  EXPECT_LT(fine / diagonal, 0.02);
  const auto none = mesh_compare::mesh_distance(shape, decoded(shape, {0, 0, 1}, 32, 0), 20000);
  const auto all = mesh_compare::mesh_distance(shape, decoded(shape, {0, 0, 1}, 32, 1000), 20000);
  ASSERT_TRUE(none.has_value() && all.has_value());
  EXPECT_LE(all->hausdorff, none->hausdorff * 1.0001);
}

INSTANTIATE_TEST_SUITE_P(AnalyticShapes, MoreSections, testing::ValuesIn(kAnalyticShapes),
                         [](const auto& info) { return std::string(info.param.name); });

// Each saddle's horseshoe is cut at its tips, the outer arc tiled to the
// outer loop and the inner arc to the hole. (A bridge straight across the
// section through the saddle point was 16% away and self-intersecting.)
TEST(Compare, HorseshoeSaddlesAreCutAtTheirTips) {
  const Mesh torus = nearly_flat_torus();
  const double diagonal = torus.bounding_box().diagonal();
  for (int slices : {32, 128}) {
    SCOPED_TRACE(slices);
    DecodeStats stats;
    const Mesh out = decoded(torus, {0, 0, 1}, slices, 1000, &stats);
    EXPECT_EQ(stats.split_patches, 2u);
    EXPECT_EQ(stats.hub_patches, 0u);
    const auto d = mesh_compare::mesh_distance(torus, out, 20000);
    ASSERT_TRUE(d.has_value());
    EXPECT_LT(d->hausdorff / diagonal, 0.01);
    EXPECT_EQ(mesh_compare::self_intersects(out), std::optional<bool>(false));
  }
}

// Bull along z has macro-nodes with loops on both sides (3 + 3 among them):
// their loops are joined by corridors and split, no hub patch is needed,
// and the surface stays close (the hubs were 6% away).
TEST(Compare, MacroNodesAreJoinedByCorridorsNotHubs) {
  auto mesh = ergc::read_mesh(test::shared_mesh("good/bull.off"));
  if (!mesh) GTEST_SKIP() << mesh.status().message();
  DecodeStats stats;
  const Mesh out = decoded(*mesh, {0, 0, 1}, 128, 1000, &stats);
  EXPECT_GE(stats.merged_patches, 3u);
  EXPECT_EQ(stats.hub_patches, 0u);
  const auto d = mesh_compare::mesh_distance(*mesh, out, 20000);
  ASSERT_TRUE(d.has_value());
  EXPECT_LT(d->hausdorff / mesh->bounding_box().diagonal(), 0.02);
}

// A contour that runs out to a point and back along the same segment (a thin
// contour quantized flat) bounds no area there: the decoder drops the spike,
// so the surface neither folds onto itself nor loses its genus.
TEST(Compare, ZeroWidthSpikesInAContourAreDropped) {
  const auto g = graph_of(test::make_torus(), {0, 0, 1}, 16);
  ASSERT_TRUE(g.has_value());
  Sketch sketch = encoder::build_sketch(g->graph, g->prepared.topology, {1000});
  for (SketchContour& c : sketch.contours) {
    const std::array<double, 2> p = c.points[0], q = c.points[1];
    const std::array<double, 2> tip{p[0] + 3 * (p[0] - q[0]), p[1] + 3 * (p[1] - q[1])};
    c.points.insert(c.points.begin() + 1, {tip, p});
  }
  auto out = decoder::decode_surface(sketch);
  ASSERT_TRUE(out.has_value()) << out.status().message();
  EXPECT_EQ(mesh_compare::self_intersects(*out), std::optional<bool>(false));
}

// What `ergc encode` then `ergc decode` give: simplified, quantized contours
// through the container's bytes.
std::optional<Mesh> product_decoded(const Mesh& mesh, int slices, int sections,
                                    DecodeStats& stats) {
  const auto g = graph_of(mesh, {0, 0, 1}, slices);
  if (!g) return std::nullopt;
  EncodeSettings encode;
  encode.sections.sections_per_arc = sections;
  auto bytes =
      container::encode_sketch(encoder::encode_graph(g->graph, g->prepared.topology, encode), {});
  EXPECT_TRUE(bytes.has_value());
  if (!bytes) return std::nullopt;
  auto sketch = container::decode_sketch(*bytes, "test.erg");
  EXPECT_TRUE(sketch.has_value());
  if (!sketch) return std::nullopt;
  auto out = decoder::decode_surface(*sketch, {}, &stats);
  EXPECT_TRUE(out.has_value()) << out.status().message();
  if (!out) return std::nullopt;
  return std::move(*out);
}

// Through the product path (default encoding, the container's bytes) at 128
// slices with every section, these decoded surfaces crossed themselves:
// spot's spiky contours folded the default tiling of one band over itself
// (retiled now); armadillo had such a band and a saddle whose best cut
// crossed its own bands (another cut now); homer has two contours of one
// level quantized onto a common point (moved apart now); knot2 has a thin
// contour quantized to a zero-width spike (removed now).
TEST(Compare, ProductPathDecodesTheseWithoutSelfIntersection) {
  for (const char* name :
       {"good/spot.obj", "good/armadillo.off", "good/homer.obj", "valid/knot2.off"}) {
    SCOPED_TRACE(name);
    auto mesh = ergc::read_mesh(test::shared_mesh(name));
    if (!mesh) GTEST_SKIP() << mesh.status().message();
    DecodeStats stats;
    const auto out = product_decoded(*mesh, 128, 1000, stats);
    ASSERT_TRUE(out.has_value());
    if (std::string(name) == "good/spot.obj") {
      EXPECT_GE(stats.retiled_bands, 1u);
    }
    EXPECT_EQ(mesh_compare::self_intersects(*out), std::optional<bool>(false));
  }
}

// Product-path cases whose node patches crossed themselves with every cut
// and retiling the decoder tries, and which smoothing did not undo: mostly
// triangles with only contour corners (a split loop's halves tiled to
// partners at the next level, a macro-node's corridors), which the
// untangling step flips or splits apart. Each must come out clean and as
// close as before (its README row).
struct UntangledCase {
  const char* mesh;
  int slices, sections;
  double max_hausdorff_rel;
};
void PrintTo(const UntangledCase& c, std::ostream* out) {
  *out << c.mesh << " at " << c.slices << (c.sections ? " with sections" : "");
}

// Decodes `mesh` as case `c` through the product path, into `stats`, and
// expects the surface not to self-intersect and to stay within c's bound.
void expect_clean_and_close(const Mesh& mesh, const UntangledCase& c, DecodeStats& stats) {
  const auto out = product_decoded(mesh, c.slices, c.sections, stats);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(mesh_compare::self_intersects(*out), std::optional<bool>(false));
  const auto d = mesh_compare::mesh_distance(mesh, *out, 20000);
  ASSERT_TRUE(d.has_value());
  EXPECT_LT(d->hausdorff / mesh.bounding_box().diagonal(), c.max_hausdorff_rel);
}

class UntangledAfterBlending : public testing::TestWithParam<UntangledCase> {};

TEST_P(UntangledAfterBlending, DecodesWithoutSelfIntersection) {
  auto mesh = ergc::read_mesh(test::shared_mesh(GetParam().mesh));
  if (!mesh) GTEST_SKIP() << mesh.status().message();
  DecodeStats stats;
  expect_clean_and_close(*mesh, GetParam(), stats);
  EXPECT_GE(stats.untangle_edits, 1u);
}

// Every patch of one node crossed the surface around it as built, and the
// best-ranked one still crossed once blended; another ranked cut at any
// cost, smoothed on its own, crosses nothing.
class ChosenOnceBlended : public testing::TestWithParam<UntangledCase> {};

TEST_P(ChosenOnceBlended, DecodesWithoutSelfIntersection) {
  auto mesh = ergc::read_mesh(test::shared_mesh(GetParam().mesh));
  if (!mesh) GTEST_SKIP() << mesh.status().message();
  DecodeStats stats;
  expect_clean_and_close(*mesh, GetParam(), stats);
  EXPECT_GE(stats.blended_choices, 1u);
  EXPECT_EQ(stats.crossing_levels, 0u);
}

constexpr UntangledCase kChosenCases[] = {
    {"good/bull.off", 128, 1000, 0.02},
    {"valid/3torus.off", 32, 0, 0.14},
    {"valid/3torus.off", 32, 1000, 0.03},
};
INSTANTIATE_TEST_SUITE_P(ProductPath, ChosenOnceBlended, testing::ValuesIn(kChosenCases));

// The box's inner walls cross its outer ones: contours of one level cross,
// so no surface through them is clean and no patch is searched for one
// near them.
TEST(Compare, CrossingContoursAreCountedAndNotSearchedNearby) {
  auto mesh = ergc::read_mesh(test::shared_mesh("valid/box.STL"));
  if (!mesh) GTEST_SKIP() << mesh.status().message();
  DecodeStats stats;
  const auto out = product_decoded(*mesh, 32, 0, stats);
  ASSERT_TRUE(out.has_value());
  EXPECT_GE(stats.crossing_levels, 1u);
  EXPECT_GE(stats.unsearched_nodes, 1u);
  EXPECT_EQ(mesh_compare::self_intersects(*out), std::optional<bool>(true));
}

// bull.off crosses itself in one place (4 triangles), and its contours
// cross at that level; a node elsewhere whose every patch crossed is still
// searched for one clean once blended (when any crossing level stopped
// every search, 39 triangles crossed at the other end of the bull). What
// crosses is where the original does: every point where two triangles
// cross within 2 % of the diagonal of one where the original's do.
TEST(Compare, OnlyWhereTheOriginalCrossesItselfDoesTheDecodedSurface) {
  auto mesh = ergc::read_mesh(test::shared_mesh("good/bull.off"));
  if (!mesh) GTEST_SKIP() << mesh.status().message();
  DecodeStats stats;
  const Mesh out = decoded(*mesh, {0, 0, 1}, 128, 1000, &stats);
  EXPECT_GE(stats.crossing_levels, 1u);
  EXPECT_GE(stats.blended_choices, 1u);
  const std::vector<Vec3> original = decoder::crossing_points(mesh->positions, mesh->triangles),
                          crossing = decoder::crossing_points(out.positions, out.triangles);
  ASSERT_FALSE(original.empty());
  ASSERT_FALSE(crossing.empty());
  const double diagonal = mesh->bounding_box().diagonal();
  for (const Vec3& p : crossing) {
    double nearest = HUGE_VAL;
    for (const Vec3& q : original) nearest = std::min(nearest, norm(p - q));
    EXPECT_LT(nearest, 0.02 * diagonal) << p.x << " " << p.y << " " << p.z;
  }
}

// Where the original crosses itself, or two of its components come within
// 0.1 % of the diagonal of each other, every crossing point of the decoded
// surface (product path) lies within 2 % of the diagonal of such a place.
struct CrossingCase {
  const char* mesh;
  int slices, sections;
};
void PrintTo(const CrossingCase& c, std::ostream* out) {
  *out << c.mesh << " at " << c.slices << (c.sections ? " with sections" : "");
}
class CrossesOnlyWhereTheOriginalDoes : public testing::TestWithParam<CrossingCase> {};

TEST_P(CrossesOnlyWhereTheOriginalDoes, OrWhereItsPartsTouch) {
  auto mesh = ergc::read_mesh(test::shared_mesh(GetParam().mesh));
  if (!mesh) GTEST_SKIP() << mesh.status().message();
  DecodeStats stats;
  const auto out = product_decoded(*mesh, GetParam().slices, GetParam().sections, stats);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(stats.fan_caps + stats.hub_patches, 0u);
  const double diagonal = mesh->bounding_box().diagonal();
  const std::vector<Vec3> original = decoder::crossing_or_contact_points(*mesh, 1e-3 * diagonal);
  const std::vector<Vec3> crossing = decoder::crossing_points(out->positions, out->triangles);
  ASSERT_FALSE(crossing.empty());
  std::size_t far = 0;
  for (const Vec3& p : crossing) {
    double nearest = HUGE_VAL;
    for (const Vec3& q : original) nearest = std::min(nearest, norm(p - q));
    far += nearest > 0.02 * diagonal ? 1 : 0;
  }
  EXPECT_EQ(far, 0u) << "of " << crossing.size();
}

// box.STL is ten CAD plates: they cross at the lid's and the floor's
// joints, and the walls' finger joints come within 0.05 % of the diagonal
// of each other at the corners. At 32 slices the lid, the floor and four
// corner plates are each cut by one level; their second sides once fell
// back to fans and hubs that crossed themselves 23 % of the diagonal from
// anything in the original. bones.off at 32 slices with sections had a band
// that crossed itself 4.2 % away, kept because every other tiling crossed
// the bones around it too. cow.off's contour at one level has a finger
// thinner than the slice spacing whose sides cross (the neck); the band
// above fanned its second side to one point, across the first, 5.6 % away
// at 32 slices. box at 32 slices without sections crossed 8 % away in a
// wall, until a finger there was closed too.
constexpr CrossingCase kCrossingCases[] = {
    {"valid/box.STL", 32, 1000}, {"valid/box.STL", 32, 0},   {"valid/bones.off", 32, 1000},
    {"good/cow.off", 32, 0},     {"good/cow.off", 32, 1000},
};
INSTANTIATE_TEST_SUITE_P(ProductPath, CrossesOnlyWhereTheOriginalDoes,
                         testing::ValuesIn(kCrossingCases));

constexpr UntangledCase kUntangledCases[] = {
    {"good/fixed_top.ply", 32, 0, 0.06},     {"good/fertility.off", 32, 1000, 0.02},
    {"good/nefertiti.obj", 128, 1000, 0.02}, {"good/elephant.obj", 128, 1000, 0.02},
    {"good/ADIS16480.STL", 128, 1000, 0.02},
};
INSTANTIATE_TEST_SUITE_P(ProductPath, UntangledAfterBlending, testing::ValuesIn(kUntangledCases));

// 1002_tray_bottom at 32 slices: a band in a patch folded a thin finger of
// its lower ring over itself, and only untangling took that out. With the
// finger closed the surface is clean as built.
class ClosedFingers : public testing::TestWithParam<UntangledCase> {};

TEST_P(ClosedFingers, DecodeWithoutSelfIntersectionOrUntangling) {
  auto mesh = ergc::read_mesh(test::shared_mesh(GetParam().mesh));
  if (!mesh) GTEST_SKIP() << mesh.status().message();
  DecodeStats stats;
  expect_clean_and_close(*mesh, GetParam(), stats);
  EXPECT_GE(stats.closed_fingers, 1u);
  EXPECT_EQ(stats.untangle_edits, 0u);
}

constexpr UntangledCase kClosedFingerCases[] = {
    {"good/1002_tray_bottom.STL", 32, 0, 0.02},
    {"good/1002_tray_bottom.STL", 32, 1000, 0.02},
};
INSTANTIATE_TEST_SUITE_P(ProductPath, ClosedFingers, testing::ValuesIn(kClosedFingerCases));

}  // namespace
}  // namespace ergc
