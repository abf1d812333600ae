// Turning the polygons a mesh file stores into triangles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "ergc/mesh.h"

namespace ergc::formats {

//! Faces as stored: `sizes[i]` corners per face, all faces' corners in order.
struct PolygonList {
  std::vector<VertexIndex> corners;
  std::vector<std::uint32_t> sizes;
};

//! Polygons with more corners than this get a constrained Delaunay
//! triangulation (O(n log n)) instead of ear clipping (quadratic).
inline constexpr std::size_t kMaxEarClippingCorners = 256;

//! Appends triangles covering the polygon with `corners` (at least three, each
//! < positions.size()) to `triangles`, with the polygon's winding. Triangles
//! stay themselves; quads are split along the diagonal that keeps both halves
//! oriented like the quad (right for concave quads); larger polygons are
//! triangulated in the plane of their Newell normal: ear-clipped up to
//! kMaxEarClippingCorners corners, with a fan for what remains when no ear
//! exists, and beyond that by a constrained Delaunay triangulation, with a fan
//! when the polygon is not simple (self-intersecting or degenerate polygons).
void triangulate_polygon(const std::vector<Vec3>& positions, std::span<const VertexIndex> corners,
                         std::vector<Triangle>* triangles);

//! Triangulates every face of `polygons` in order (see triangulate_polygon),
//! appending to `triangles`. Requires every size >= 3 and every corner valid.
//! Returns how many faces had more than three corners.
std::size_t triangulate_polygons(const std::vector<Vec3>& positions, const PolygonList& polygons,
                                 std::vector<Triangle>* triangles);

//! Triangulates faces as a reader parses them, so that triangle files go
//! straight into the triangle list with no intermediate polygon copy.
class FaceTriangulator {
 public:
  explicit FaceTriangulator(std::vector<Triangle>* triangles) : triangles_(triangles) {}

  //! Adds a face (at least three corners) whose corners are all < positions.size().
  void add(const std::vector<Vec3>& positions, std::span<const VertexIndex> corners) {
    ++faces_;
    if (corners.size() == 3) {
      triangles_->push_back({corners[0], corners[1], corners[2]});
    } else {
      triangulate_polygon(positions, corners, triangles_);
      ++triangulated_;
    }
  }

  //! Adds a face that may refer to vertices not read yet; finish() triangulates
  //! it, after the faces given to add().
  void add_deferred(std::span<const VertexIndex> corners) {
    ++faces_;
    deferred_.corners.insert(deferred_.corners.end(), corners.begin(), corners.end());
    deferred_.sizes.push_back(static_cast<std::uint32_t>(corners.size()));
  }

  //! Triangulates the deferred faces; every corner must now be valid.
  void finish(const std::vector<Vec3>& positions) {
    triangulated_ += triangulate_polygons(positions, deferred_, triangles_);
    deferred_ = {};
  }

  std::size_t faces() const { return faces_; }
  //! Faces with more than three corners.
  std::size_t triangulated() const { return triangulated_; }

 private:
  std::vector<Triangle>* triangles_;
  PolygonList deferred_;
  std::size_t faces_ = 0;
  std::size_t triangulated_ = 0;
};

}  // namespace ergc::formats
