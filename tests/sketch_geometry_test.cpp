// ergc::sketch_geometry (ergc/sketch_info.h): the sections, nodes and arcs a
// sketch stores, in 3D, for viewers (the WebAssembly decoder's contours,
// nodes and arcs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ergc/sketch_info.h"
#include "formats/gzip_input.h"

namespace ergc {
namespace {

std::string golden_bytes(const std::string& file) {
  auto bytes = formats::read_file_bytes(std::string(ERGC_TEST_DATA) + "/" + file);
  EXPECT_TRUE(bytes.has_value()) << file;
  return bytes ? *bytes : std::string();
}

// Every section lies in its level plane, the counts are what inspect()
// reports, and the stored graph has as many independent cycles as the
// original has handles (torus 2 nodes, 2 arcs; fertility 14 and 17).
TEST(SketchGeometry, GoldenSketchesLiftToTheirLevelsWithTheStoredGraph) {
  for (const std::string file : {"torus_v3.erg", "torus_v4.erg", "fertility_v4.erg"}) {
    SCOPED_TRACE(file);
    const std::string bytes = golden_bytes(file);
    auto info = inspect(bytes, file);
    ASSERT_TRUE(info.has_value()) << info.status().message();
    auto geometry = sketch_geometry(bytes, file);
    ASSERT_TRUE(geometry.has_value()) << geometry.status().message();

    ASSERT_EQ(geometry->contours.size(), info->container.contours);
    std::size_t points = 0;
    const double tolerance = 1e-9 * info->original.bounding_box.diagonal();
    for (const SketchSection& section : geometry->contours) {
      EXPECT_GE(section.points.size(), 3u);
      points += section.points.size();
      for (const Vec3& p : section.points) {
        EXPECT_NEAR(dot(p, info->direction), section.height, tolerance);
      }
    }
    EXPECT_EQ(points, info->container.points);

    ASSERT_EQ(geometry->nodes.size(), info->nodes);
    for (int type = 0; type < kNodeTypes; ++type) {
      EXPECT_EQ(std::count_if(
                    geometry->nodes.begin(), geometry->nodes.end(),
                    [type](const SketchGraphNode& n) { return static_cast<int>(n.type) == type; }),
                static_cast<long>(info->node_counts[type]))
          << node_type_name(static_cast<NodeType>(type));
    }
    ASSERT_EQ(geometry->arcs.size(), info->arcs);
    for (const auto& [lower, upper] : geometry->arcs) {
      ASSERT_LT(lower, geometry->nodes.size());
      ASSERT_LT(upper, geometry->nodes.size());
      EXPECT_LE(dot(geometry->nodes[lower].position, info->direction),
                dot(geometry->nodes[upper].position, info->direction));
    }
    EXPECT_EQ(info->loops(), info->original.genus());
  }
}

TEST(SketchGeometry, CorruptSketchGivesInspectsError) {
  std::string bytes = golden_bytes("torus_v4.erg");
  bytes.resize(bytes.size() / 2);
  auto geometry = sketch_geometry(bytes, "cut.erg");
  ASSERT_FALSE(geometry.has_value());
  auto info = inspect(bytes, "cut.erg");
  ASSERT_FALSE(info.has_value());
  EXPECT_EQ(geometry.status().code(), StatusCode::kBadInput);
  EXPECT_EQ(geometry.status().message(), info.status().message());
}

}  // namespace
}  // namespace ergc
