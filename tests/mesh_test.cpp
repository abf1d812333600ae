// The Mesh invariant as check_mesh states it: what it accepts, what it
// reports first, and in which words.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ergc/mesh.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

Mesh triangle(double scale = 1.0) {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {scale, 0, 0}, {0, scale, 0}};
  mesh.triangles = {{0, 1, 2}};
  return mesh;
}

TEST(Mesh, ExtentIsTheLargestSide) {
  EXPECT_EQ(BoundingBox{}.extent(), 0.0);
  BoundingBox box;
  box.extend({1, 2, 3});
  EXPECT_EQ(box.extent(), 0.0);
  box.extend({2, 6, 3.5});
  EXPECT_EQ(box.extent(), 4.0);
}

TEST(Mesh, CheckMeshAcceptsWhatReadersGive) {
  MeshDefect defect;
  EXPECT_TRUE(check_mesh(test::make_torus(), &defect).is_ok());
  EXPECT_EQ(defect.kind, MeshDefect::Kind::kNone);
  EXPECT_TRUE(check_mesh(triangle(kMaxCoordinate)).is_ok());
  EXPECT_TRUE(check_mesh(triangle(kMinExtent)).is_ok());
  EXPECT_TRUE(check_mesh(Mesh{}).is_ok());
  Mesh point = triangle(0.0);  // extent 0: a single point is allowed
  EXPECT_TRUE(check_mesh(point).is_ok());
}

TEST(Mesh, CheckMeshReportsTheFirstBadCoordinate) {
  Mesh mesh = triangle();
  mesh.positions[2].y = 1e39;
  mesh.positions[1].z = -std::numeric_limits<double>::infinity();
  MeshDefect defect;
  Status status = check_mesh(mesh, &defect);
  EXPECT_EQ(status.code(), StatusCode::kBadInput);
  EXPECT_EQ(status.message(), "vertex 1 (counting from 0) has a non-finite coordinate");
  EXPECT_EQ(defect.kind, MeshDefect::Kind::kNonFiniteCoordinate);
  EXPECT_EQ(defect.element, 1u);
  EXPECT_EQ(defect.axis, 2);

  mesh.positions[1].z = 0;
  status = check_mesh(mesh, &defect);
  EXPECT_EQ(status.message(),
            "vertex 2 (counting from 0) has coordinate 1e+39, beyond the range ergc accepts "
            "(magnitude at most 1e38)");
  EXPECT_EQ(defect.kind, MeshDefect::Kind::kCoordinateOutOfRange);
  EXPECT_EQ(defect.element, 2u);
  EXPECT_EQ(defect.axis, 1);
  EXPECT_EQ(defect.value, 1e39);
}

TEST(Mesh, CheckMeshReportsIndicesThenTheExtent) {
  Mesh mesh = triangle(1e-60);
  mesh.triangles.push_back({0, 2, 3});
  MeshDefect defect;
  Status status = check_mesh(mesh, &defect);
  EXPECT_EQ(status.message(),
            "triangle 1 (counting from 0) has vertex index 3, out of range for the 3 vertices");
  EXPECT_EQ(defect.kind, MeshDefect::Kind::kIndexOutOfRange);
  EXPECT_EQ(defect.element, 1u);
  EXPECT_EQ(defect.axis, 2);

  mesh.triangles.pop_back();
  status = check_mesh(mesh, &defect);
  EXPECT_EQ(status.message(),
            "the mesh spans only 1e-60 (the largest side of its bounding box), below the "
            "smallest size ergc accepts (1e-50)");
  EXPECT_EQ(defect.kind, MeshDefect::Kind::kTooSmall);
  EXPECT_EQ(defect.value, 1e-60);
}

}  // namespace
}  // namespace ergc
