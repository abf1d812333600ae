// The one mesh type every module exchanges: flat arrays of positions and
// triangles. Connectivity is derived on demand (core/connectivity.h), so a
// Mesh is cheap to build, copy and write.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "ergc/export.h"
#include "ergc/status.h"

namespace ergc {

struct Vec3 {
  double x = 0, y = 0, z = 0;

  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  bool operator==(const Vec3& o) const { return x == o.x && y == o.y && z == o.z; }
  bool operator!=(const Vec3& o) const { return !(*this == o); }
  double operator[](int axis) const { return axis == 0 ? x : axis == 1 ? y : z; }
};

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

using VertexIndex = std::uint32_t;
using Triangle = std::array<VertexIndex, 3>;

//! Axis-aligned bounding box; empty when min > max.
struct ERGC_API BoundingBox {
  Vec3 min{HUGE_VAL, HUGE_VAL, HUGE_VAL};
  Vec3 max{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};

  bool empty() const { return min.x > max.x; }
  //! The largest side; 0 for an empty box or a single point.
  double extent() const;
  //! The length of the diagonal, also where its square would underflow.
  double diagonal() const;
  void extend(const Vec3& p);
  //! Extends the box to cover `other` (an empty one adds nothing).
  void cover(const BoundingBox& other);
  //! The box widened by `margin` on every side (of a box that is not empty).
  BoundingBox grown(const Vec3& margin) const;
  //! Whether the two boxes share a point (closed boxes; never when one is empty).
  bool overlaps(const BoundingBox& other) const;
  //! Whether `p` lies in the closed box.
  bool contains(const Vec3& p) const;
  //! Whether `inner` lies in the closed box (an empty one lies in any).
  bool contains(const BoundingBox& inner) const;
};

//! The largest coordinate magnitude ergc accepts. Within it every derived
//! quantity stays finite (a diagonal, a squared distance, an orientation
//! determinant's product of three differences) and every output format holds
//! the coordinates (glTF and STL store floats, which end at 3.4e38).
inline constexpr double kMaxCoordinate = 1e38;
//! The smallest extent (largest side of the bounding box) of a mesh ergc
//! accepts, other than a single point. Above it a triangle's area and an
//! orientation determinant stay normal doubles (no underflow to denormals or
//! zero), and the container's grid step stays well above the smallest double.
inline constexpr double kMinExtent = 1e-50;

//! A triangle mesh: positions indexed by the triangles' corners.
//! Invariant kept by every reader: every index is < positions.size() and every
//! coordinate is finite and at most kMaxCoordinate in magnitude, and the
//! extent is 0 or at least kMinExtent. Nothing else (closedness,
//! manifoldness) is implied.
struct ERGC_API Mesh {
  std::vector<Vec3> positions;
  std::vector<Triangle> triangles;

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return triangles.size(); }
  BoundingBox bounding_box() const;
};

//! Where a mesh breaks the invariant of Mesh (check_mesh fills it), for
//! callers that word their own message.
struct MeshDefect {
  enum class Kind : std::uint8_t {
    kNone,
    kNonFiniteCoordinate,   //!< positions[element][axis] is NaN or infinite
    kCoordinateOutOfRange,  //!< |positions[element][axis]| > kMaxCoordinate
    kIndexOutOfRange,       //!< triangles[element][axis] >= vertex_count()
    kTooSmall,              //!< the extent `value` is > 0 and < kMinExtent
  };
  Kind kind = Kind::kNone;
  std::size_t element = 0;  //!< the vertex, or the triangle holding a bad index
  int axis = 0;             //!< the coordinate (0 x, 1 y, 2 z), or the triangle's corner
  double value = 0;         //!< the coordinate, the index or the extent
};

//! Checks the invariant of Mesh that every reader keeps and every other
//! function relies on; call it on a mesh built from arrays of your own.
//! Vertices are checked first, in order, then triangles, then the extent;
//! the first breach is reported. Errors: kBadInput with a message such as
//! "vertex 7 (counting from 0) has coordinate 1e+39, beyond the range ergc
//! accepts (magnitude at most 1e38)" or "the mesh spans only 1e-60 (the
//! largest side of its bounding box), below the smallest size ergc accepts
//! (1e-50)"; `defect`, when given, receives where (Kind::kNone when the mesh
//! is fine).
ERGC_API Status check_mesh(const Mesh& mesh, MeshDefect* defect = nullptr);

//! The box of the corners of `triangles` (vertex indices into `positions`).
ERGC_API BoundingBox bounding_box(const std::vector<Vec3>& positions,
                                  std::span<const Triangle> triangles);

}  // namespace ergc
