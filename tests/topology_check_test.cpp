// The decoder's proof (decoder/topology_check.h): components and genus per
// component compared with the original's as multisets.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "decoder/topology_check.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

OriginalStats original_of(std::vector<std::int32_t> genus_per_component) {
  OriginalStats original;
  original.genus_per_component = std::move(genus_per_component);
  return original;
}

Mesh sphere_and_torus() {
  Mesh mesh = test::make_sphere(1.0, 12, 24);
  test::append(mesh, test::make_torus(1.0, 0.3, 32, 16, {0, 0, 1}, {4, 0, 0}));
  return mesh;
}

TEST(TopologyCheck, TheSameGenusPerComponentInAnyOrderIsOk) {
  const Mesh mesh = sphere_and_torus();
  for (const auto& genus : {std::vector<std::int32_t>{0, 1}, std::vector<std::int32_t>{1, 0}}) {
    const decoder::TopologyCheck check = decoder::check_topology(mesh, original_of(genus));
    EXPECT_TRUE(check.ok) << check.message;
    EXPECT_TRUE(check.message.empty());
    EXPECT_EQ(check.report.components.size(), 2u);
    EXPECT_EQ(check.report.genus.value_or(-1), 1);
  }
}

TEST(TopologyCheck, AGenusMismatchIsReportedPerComponent) {
  const Mesh mesh = sphere_and_torus();
  const decoder::TopologyCheck check = decoder::check_topology(mesh, original_of({2, 0}));
  EXPECT_FALSE(check.ok);
  EXPECT_EQ(check.message,
            "decoded surface has genus 1 in 2 components (0,1), the original genus 2 in 2 "
            "components (0,2)");
  // The same total genus spread otherwise over the components is no match.
  Mesh two_tori = test::make_torus(1.0, 0.3, 32, 16);
  test::append(two_tori, test::make_torus(1.0, 0.3, 32, 16, {0, 0, 1}, {4, 0, 0}));
  const decoder::TopologyCheck spread = decoder::check_topology(two_tori, original_of({0, 2}));
  EXPECT_FALSE(spread.ok);
  EXPECT_EQ(spread.message,
            "decoded surface has genus 2 in 2 components (1,1), the original genus 2 in 2 "
            "components (0,2)");
  // One component each: no list.
  const decoder::TopologyCheck single =
      decoder::check_topology(test::make_torus(1.0, 0.3, 32, 16), original_of({3}));
  EXPECT_EQ(single.message,
            "decoded surface has genus 1 in 1 component, the original genus 3 in 1 component");
}

TEST(TopologyCheck, AnOpenOrMisorientedSurfaceIsNotOkWhateverItsGenus) {
  Mesh open = test::make_sphere(1.0, 12, 24);
  open.triangles.pop_back();
  const decoder::TopologyCheck check = decoder::check_topology(open, original_of({0}));
  EXPECT_FALSE(check.ok);
  EXPECT_FALSE(check.report.closed);
  EXPECT_NE(check.message.find("; it is "), std::string::npos) << check.message;
  EXPECT_NE(check.message.find(check.report.defects()), std::string::npos) << check.message;
  Mesh flipped = test::make_sphere(1.0, 12, 24);
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  const decoder::TopologyCheck turned = decoder::check_topology(flipped, original_of({0}));
  EXPECT_FALSE(turned.ok);
  EXPECT_FALSE(turned.report.consistently_oriented);
  EXPECT_NE(turned.message.find("; it is "), std::string::npos) << turned.message;
}

}  // namespace
}  // namespace ergc
