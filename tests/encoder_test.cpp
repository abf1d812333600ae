// The encoder pipeline: section selection, grid snapping, topology-preserving
// simplification, and `ergc encode` / `ergc info FILE.erg` on the command line.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "container/container.h"
#include "core/quantization_grid.h"
#include "encoder/contour_simplification.h"
#include "encoder/quantization.h"
#include "encoder/reach_simplification.h"
#include "encoder/section_selection.h"
#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "ergc/mesh_io.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

double signed_area(const SketchContour& c) {
  double a = 0;
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const auto& p = c.points[i];
    const auto& q = c.points[(i + 1) % c.points.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a / 2;
}

bool segments_cross(const std::array<double, 2>& a, const std::array<double, 2>& b,
                    const std::array<double, 2>& c, const std::array<double, 2>& d) {
  const auto orient = [](const auto& p, const auto& q, const auto& r) {
    const double v = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    return (v > 0) - (v < 0);
  };
  return orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0;
}

//! No two non-adjacent edges of the contours of one level cross.
bool level_is_simple(const std::vector<const SketchContour*>& contours) {
  std::vector<std::pair<std::array<double, 2>, std::array<double, 2>>> edges;
  std::vector<std::pair<std::size_t, std::size_t>> owner;
  for (std::size_t k = 0; k < contours.size(); ++k) {
    const auto& p = contours[k]->points;
    for (std::size_t i = 0; i < p.size(); ++i) {
      edges.push_back({p[i], p[(i + 1) % p.size()]});
      owner.push_back({k, i});
    }
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      if (segments_cross(edges[i].first, edges[i].second, edges[j].first, edges[j].second)) {
        return false;
      }
    }
  }
  return true;
}

//! Two concentric circles and a third circle beside them on one level.
Sketch nested_circles(int n) {
  Sketch s;
  s.levels = {0.0};
  s.original.bounding_box.extend({-3, -3, -1});
  s.original.bounding_box.extend({6, 3, 1});
  const auto circle = [&](double cx, double r, bool ccw) {
    SketchContour c;
    for (int i = 0; i < n; ++i) {
      const double t = 2 * std::numbers::pi * i / n * (ccw ? 1 : -1);
      // A wobble so that the simplifier has work to do.
      const double rr = r * (1 + 0.02 * std::sin(7 * t));
      c.points.push_back({cx + rr * std::cos(t), rr * std::sin(t)});
    }
    s.contours.push_back(c);
  };
  circle(0, 2.0, true);
  circle(0, 1.9, false);  // close to the outer one: a careless simplifier would cross it
  circle(4.5, 1.0, true);
  return s;
}

TEST(SectionSelection, EvenSectionsAreStrictlyInside) {
  EXPECT_TRUE(encoder::even_sections(2, 5).empty());
  const auto three = encoder::even_sections(10, 3);
  ASSERT_EQ(three.size(), 3u);
  for (std::size_t i : three) {
    EXPECT_GT(i, 0u);
    EXPECT_LT(i, 9u);
  }
  EXPECT_EQ(encoder::even_sections(5, 100).size(), 3u);
}

TEST(SectionSelection, ToleranceKeepsSectionsWhereTheShapeChanges) {
  // A sphere's contour radius changes non-linearly with height: a small
  // tolerance keeps many sections, a large one none.
  auto prepared = erg::prepare_mesh(test::make_sphere(1.0, 48, 64));
  ASSERT_TRUE(prepared.has_value());
  GraphSettings options;
  options.slices = 24;
  auto graph = erg::build_erg(*prepared, options);
  ASSERT_TRUE(graph.has_value());
  ASSERT_EQ(graph->arcs.size(), 1u);
  const auto& chain = graph->arcs[0].contours;
  const auto fine = encoder::shape_sections(*graph, chain, 0.002);
  const auto coarse = encoder::shape_sections(*graph, chain, 0.05);
  const auto none = encoder::shape_sections(*graph, chain, 10.0);
  EXPECT_GT(fine.size(), coarse.size());
  EXPECT_GT(coarse.size(), 0u);
  EXPECT_TRUE(none.empty());
  EXPECT_TRUE(std::is_sorted(fine.begin(), fine.end()));
  // The sphere is symmetric: the chosen sections are too (roughly).
  SectionSettings with_tolerance;
  with_tolerance.tolerance = 0.01;
  const Sketch sketch = encoder::build_sketch(*graph, prepared->topology, with_tolerance);
  EXPECT_GT(sketch.arcs[0].contours.size(), 2u);
}

TEST(ContourSimplification, KeepsOrientationSimplicityAndContainment) {
  Sketch s = nested_circles(400);
  std::vector<double> areas, perimeters;
  for (const auto& c : s.contours) {
    areas.push_back(signed_area(c));
    double perimeter = 0;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const auto& a = c.points[i];
      const auto& b = c.points[(i + 1) % c.points.size()];
      perimeter += std::hypot(b[0] - a[0], b[1] - a[1]);
    }
    perimeters.push_back(perimeter);
  }
  const double tolerance = 0.05;
  const auto report = encoder::simplify_contours(s, tolerance);
  EXPECT_EQ(report.points_before, 1200u);
  EXPECT_LT(report.points_after, report.points_before / 4);
  std::vector<const SketchContour*> level;
  for (std::size_t k = 0; k < s.contours.size(); ++k) {
    EXPECT_GE(s.contours[k].points.size(), 3u);
    EXPECT_EQ(signed_area(s.contours[k]) > 0, areas[k] > 0);
    // Every removed vertex is within the tolerance of the new boundary.
    EXPECT_NEAR(std::abs(signed_area(s.contours[k])), std::abs(areas[k]),
                tolerance * perimeters[k]);
    level.push_back(&s.contours[k]);
  }
  EXPECT_TRUE(level_is_simple(level));
  // A huge tolerance still leaves every contour a non-degenerate polygon
  // that crosses no other.
  Sketch t = nested_circles(100);
  encoder::simplify_contours(t, 100.0);
  level.clear();
  for (std::size_t k = 0; k < t.contours.size(); ++k) {
    EXPECT_GE(t.contours[k].points.size(), 3u);
    EXPECT_EQ(signed_area(t.contours[k]) > 0, areas[k] > 0);
    level.push_back(&t.contours[k]);
  }
  EXPECT_TRUE(level_is_simple(level));
}

TEST(ReachSimplification, KeepsFewerEvenVerticesWithinTheTolerance) {
  const Sketch circles = nested_circles(400);
  const auto& circle = circles.contours[2].points;  // radius 1, slightly wobbly
  const double tolerance = 0.01;
  const auto reached = encoder::reach_simplify(circle, tolerance);
  // Chords of a unit circle whose sagitta is the tolerance: 2 pi / 0.28, 22.
  EXPECT_LE(reached.size(), 24u);
  // A cyclic subsequence of the input from its earliest kept vertex...
  std::size_t next = 0;
  for (const auto& p : reached) {
    const auto it = std::find(circle.begin() + static_cast<std::ptrdiff_t>(next), circle.end(), p);
    ASSERT_NE(it, circle.end());
    next = static_cast<std::size_t>(it - circle.begin()) + 1;
  }
  // ...within the tolerance of every input vertex.
  for (const auto& p : circle) {
    double nearest = HUGE_VAL;
    for (std::size_t i = 0; i < reached.size(); ++i) {
      const auto& a = reached[i];
      const auto& b = reached[(i + 1) % reached.size()];
      const double dx = b[0] - a[0], dy = b[1] - a[1];
      const double t =
          std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      nearest = std::min(nearest, std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy));
    }
    EXPECT_LE(nearest, tolerance + 1e-12);
  }
  EXPECT_EQ(encoder::reach_simplify(circle, tolerance), reached);  // deterministic
}

TEST(ContourSimplification, RemovedPointsStayWithinTheTolerance) {
  Sketch s = nested_circles(300);
  const Sketch original = s;
  const double tolerance = 0.03;
  encoder::simplify_contours(s, tolerance);
  for (std::size_t k = 0; k < s.contours.size(); ++k) {
    const auto& simplified = s.contours[k].points;
    for (const auto& p : original.contours[k].points) {
      double best = HUGE_VAL;
      for (std::size_t i = 0; i < simplified.size(); ++i) {
        const auto& a = simplified[i];
        const auto& b = simplified[(i + 1) % simplified.size()];
        const double dx = b[0] - a[0], dy = b[1] - a[1];
        const double t =
            std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
        best = std::min(best, std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy));
      }
      EXPECT_LE(best, tolerance * 1.0001);
    }
  }
}

TEST(Quantization, SnapsOntoTheCodecGridSoTheCodecLosesNothing) {
  Sketch s = nested_circles(200);
  encoder::snap_to_grid(s, 8);
  auto bytes = container::encode_sketch(s);
  ASSERT_TRUE(bytes.has_value()) << bytes.status().message();
  auto back = container::decode_sketch(*bytes, "q.erg");
  ASSERT_TRUE(back.has_value());
  for (std::size_t k = 0; k < s.contours.size(); ++k) {
    ASSERT_EQ(back->contours[k].points.size(), s.contours[k].points.size());
    for (std::size_t i = 0; i < s.contours[k].points.size(); ++i) {
      EXPECT_NEAR(back->contours[k].points[i][0], s.contours[k].points[i][0], 1e-9);
      EXPECT_NEAR(back->contours[k].points[i][1], s.contours[k].points[i][1], 1e-9);
    }
    // No point repeats its predecessor after snapping.
    const auto& p = s.contours[k].points;
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NE(p[i], p[(i + 1) % p.size()]);
  }
}

TEST(Quantization, CoarseSubGridKeepsEachLevelsTopologyOnAFinerSubGridIfNeeded) {
  const Sketch original = nested_circles(200);
  const double diagonal = original.original.bounding_box.diagonal();
  const double step = diagonal / 4095;
  EXPECT_EQ(encoder::coarse_shift_for(original, 12, 4.5 * step), 2);
  EXPECT_EQ(encoder::coarse_shift_for(original, 12, 0.5 * step), 0);
  for (int shift : {2, 6}) {
    Sketch s = original;
    // At shift 6 the grid step (0.17) exceeds the 0.1 gap between the nested
    // circles, so the level goes onto a finer sub-grid that keeps them apart
    // (still coarser than the fine grid, so no level stays fine).
    const std::size_t fine = encoder::snap_to_coarse_grid(s, 12, shift);
    EXPECT_EQ(fine, 0u);
    std::vector<const SketchContour*> level;
    for (const auto& c : s.contours) level.push_back(&c);
    EXPECT_TRUE(level_is_simple(level));
    for (std::size_t k = 0; k < s.contours.size(); ++k) {
      EXPECT_EQ(signed_area(s.contours[k]) > 0, signed_area(original.contours[k]) > 0);
    }
    auto bytes = container::encode_sketch(s);
    ASSERT_TRUE(bytes.has_value());
    auto back = container::decode_sketch(*bytes, "q.erg");
    ASSERT_TRUE(back.has_value()) << back.status().message();
    for (std::size_t k = 0; k < s.contours.size(); ++k) {
      ASSERT_EQ(back->contours[k].points.size(), s.contours[k].points.size());
      for (std::size_t i = 0; i < s.contours[k].points.size(); ++i) {
        EXPECT_NEAR(back->contours[k].points[i][0], s.contours[k].points[i][0], 1e-9);
        EXPECT_NEAR(back->contours[k].points[i][1], s.contours[k].points[i][1], 1e-9);
      }
    }
    // Fewer bytes than the same sketch on the fine grid.
    Sketch fine_sketch = original;
    encoder::snap_to_grid(fine_sketch, 12);
    auto fine_bytes = container::encode_sketch(fine_sketch);
    ASSERT_TRUE(fine_bytes.has_value());
    EXPECT_LT(bytes->size(), fine_bytes->size());
  }
}

// The largest s <= bits - 1 such that every point of `contour` lies on the
// sub-grid of 2^s steps (what the container stores it on).
int sub_grid_of(const Sketch& sketch, const SketchContour& contour, int bits) {
  const QuantizationGrid grid(sketch.original.bounding_box, sketch.direction, bits);
  int shift = bits - 1;
  for (const auto& p : contour.points) {
    for (const auto& [value, origin] : {std::pair{p[0], grid.u_min}, std::pair{p[1], grid.v_min}}) {
      const auto q = static_cast<std::uint32_t>(grid.quantize(value, origin));
      shift = std::min(shift, std::countr_zero(q | (1u << (bits - 1))));
    }
  }
  return shift;
}

TEST(Quantization, EachContourGoesOntoTheCoarsestSubGridItsLevelAllows) {
  // The nested circles (0.1 apart) cannot share a grid of step 0.17 (shift
  // 6), the lone circle can, and so can it beside a contour too small for
  // any sub-grid: neither keeps it on a finer grid than it needs.
  Sketch s = nested_circles(200);
  SketchContour speck;
  for (int i = 0; i < 6; ++i) {
    const double t = 2 * std::numbers::pi * i / 6;
    speck.points.push_back({4.5 + 0.004 * std::cos(t), 2.0 + 0.004 * std::sin(t)});
  }
  s.contours.push_back(speck);
  const Sketch original = s;
  EXPECT_EQ(encoder::snap_to_coarse_grid(s, 12, 6), 0u);
  EXPECT_LT(sub_grid_of(s, s.contours[0], 12), 6);
  EXPECT_LT(sub_grid_of(s, s.contours[1], 12), 6);
  EXPECT_EQ(sub_grid_of(s, s.contours[2], 12), 6);
  EXPECT_LE(sub_grid_of(s, s.contours[3], 12), 1);  // 0.008 across, the fine step 0.0026
  EXPECT_GE(s.contours[3].points.size(), 3u);
  std::vector<const SketchContour*> level;
  for (const auto& c : s.contours) level.push_back(&c);
  EXPECT_TRUE(level_is_simple(level));
  for (std::size_t k = 0; k < s.contours.size(); ++k) {
    EXPECT_EQ(signed_area(s.contours[k]) > 0, signed_area(original.contours[k]) > 0) << k;
  }
}

TEST(Quantization, APairOfContoursStaysApartExactlyWhenItsLevelWould) {
  const Sketch s = nested_circles(64);  // outer r 2, inner r 1.9 (reversed), lone r 1 at x 4.5
  const SketchContour &outer = s.contours[0], &inner = s.contours[1], &lone = s.contours[2];
  const auto moved = [](const SketchContour& c, double dx, double scale) {
    std::vector<std::array<double, 2>> out;
    for (const auto& p : c.points) out.push_back({p[0] * scale + dx, p[1] * scale});
    return out;
  };
  const auto agree = [&](const SketchContour& a, const SketchContour& b,
                         const std::vector<std::array<double, 2>>& a_after,
                         const std::vector<std::array<double, 2>>& b_after) {
    const bool pair = encoder::pair_stays_apart(a, b, a_after, b_after);
    EXPECT_EQ(pair, encoder::level_stays_consistent({&a, &b}, {a_after, b_after}));
    return pair;
  };
  EXPECT_TRUE(agree(outer, lone, outer.points, lone.points));
  EXPECT_TRUE(agree(outer, inner, outer.points, inner.points));
  EXPECT_FALSE(agree(outer, lone, outer.points, moved(lone, -2.0, 1.0)));   // crossing
  EXPECT_FALSE(agree(outer, inner, outer.points, moved(inner, 0, 1.1)));    // crossing
  EXPECT_FALSE(agree(outer, inner, outer.points, moved(inner, 0, 1.2)));    // no longer inside
  EXPECT_FALSE(agree(outer, lone, outer.points, moved(lone, -2.25, 0.5)));  // now inside
  std::vector<std::array<double, 2>> touching = lone.points;
  touching[0] = outer.points[0];  // a shared vertex
  EXPECT_FALSE(agree(outer, lone, outer.points, touching));
}

TEST(Quantization, BoxIsRoundedOutwardToShortFloats) {
  Sketch s;
  s.original.bounding_box.extend({-0.1, 1.0 / 3, -1e-9});
  s.original.bounding_box.extend({0.7, 2.0 / 3, 1});
  const BoundingBox before = s.original.bounding_box;
  encoder::round_box_to_float(s);
  const BoundingBox& box = s.original.bounding_box;
  const double allowed = 1e-4 * before.diagonal();
  for (int a = 0; a < 3; ++a) {
    const double lo[2] = {(&before.min.x)[a], (&box.min.x)[a]};
    const double hi[2] = {(&before.max.x)[a], (&box.max.x)[a]};
    EXPECT_LE(lo[1], lo[0]);
    EXPECT_GE(hi[1], hi[0]);
    EXPECT_NEAR(lo[1], lo[0], allowed);
    EXPECT_NEAR(hi[1], hi[0], allowed);
    // Floats whose low mantissa byte is zero: three bytes each in the file.
    for (double v : {lo[1], hi[1]}) {
      EXPECT_EQ(static_cast<double>(static_cast<float>(v)), v);
      EXPECT_EQ(std::bit_cast<std::uint32_t>(static_cast<float>(v)) & 0xffu, 0u) << v;
    }
  }
  EXPECT_EQ(box.max.z, 1.0);  // already short: unchanged

  // Far from the origin, short floats would grow the box too much: floats.
  Sketch far;
  far.original.bounding_box.extend({1000.1, 0, 0});
  far.original.bounding_box.extend({1000.3, 0.2, 0.2});
  encoder::round_box_to_float(far);
  EXPECT_NE(
      std::bit_cast<std::uint32_t>(static_cast<float>(far.original.bounding_box.min.x)) & 0xffu,
      0u);
  EXPECT_NEAR(far.original.bounding_box.min.x, 1000.1, 1e-4);
}

TEST(Quantization, RepresentativesGoOntoTheCoarseGridButStayOnTheirSide) {
  Sketch s = nested_circles(40);
  s.levels = {0.0, 0.56};
  s.contours[2].level = 1;
  SketchNode max_node, min_node;
  max_node.type = NodeType::kMaximum;
  max_node.contours = {2};
  max_node.representative = {4.5, 0.01, 0.57};  // the coarse grid would put it at 0.547
  min_node.type = NodeType::kMinimum;
  min_node.contours = {0};
  min_node.representative = {0.03, 0.02, -0.4};
  s.nodes = {max_node, min_node};
  const int shift = 6;  // a coarse step of ~0.17, far more than 0.02
  EXPECT_EQ(encoder::snap_representatives(s, 12, shift), 1u);
  const double step = s.original.bounding_box.diagonal() / 4095;
  const BoundingBox& box = s.original.bounding_box;
  // The minimum went onto the coarse grid; the maximum stayed fine, above 0.56.
  const Vec3& coarse = s.nodes[1].representative;
  for (double offset : {coarse.x - box.min.x, coarse.y - box.min.y, coarse.z - box.min.z}) {
    const double units = offset / (step * 64);
    EXPECT_NEAR(units, std::nearbyint(units), 1e-9);
  }
  EXPECT_GT(s.nodes[0].representative.z, 0.56);
  EXPECT_LT(norm(s.nodes[0].representative - max_node.representative), step);
  // The codec stores both without further loss.
  auto bytes = container::encode_sketch(s);
  ASSERT_TRUE(bytes.has_value()) << bytes.status().message();
  auto back = container::decode_sketch(*bytes, "r.erg");
  ASSERT_TRUE(back.has_value()) << back.status().message();
  for (std::size_t n = 0; n < 2; ++n) {
    EXPECT_LT(norm(back->nodes[n].representative - s.nodes[n].representative), 1e-9);
  }
}

TEST(EncodePipeline, KeepsTheGraphAndShrinksTheContours) {
  auto prepared = erg::prepare_mesh(test::make_genus_chain(3));
  ASSERT_TRUE(prepared.has_value());
  GraphSettings options;
  options.slices = 16;
  auto graph = erg::build_erg(*prepared, options);
  ASSERT_TRUE(graph.has_value());
  encoder::SketchReport report;
  const Sketch sketch = encoder::encode_graph(*graph, prepared->topology, {}, &report);
  EXPECT_EQ(sketch.nodes.size(), graph->nodes.size());
  EXPECT_EQ(sketch.arcs.size(), graph->arcs.size());
  EXPECT_EQ(sketch.original.genus(), 3);
  EXPECT_GT(report.tolerance, 0);
  EXPECT_LT(report.simplification.points_after, report.simplification.points_before);
  std::map<std::uint32_t, std::vector<const SketchContour*>> levels;
  for (const SketchContour& c : sketch.contours) {
    EXPECT_GE(c.points.size(), 3u);
    levels[c.level].push_back(&c);
  }
  for (const auto& [level, contours] : levels) EXPECT_TRUE(level_is_simple(contours)) << level;
  EncodeSettings off;
  off.simplify = 0;
  encoder::SketchReport unsimplified;
  encoder::encode_graph(*graph, prepared->topology, off, &unsimplified);
  EXPECT_EQ(unsimplified.simplification.points_after, unsimplified.simplification.points_before);
}

}  // namespace
}  // namespace ergc
