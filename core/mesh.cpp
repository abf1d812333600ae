#include "ergc/mesh.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

namespace ergc {

void BoundingBox::extend(const Vec3& p) {
  min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
  max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
}

double BoundingBox::extent() const {
  if (empty()) return 0.0;
  const Vec3 side = max - min;
  return std::max({side.x, side.y, side.z});
}

double BoundingBox::diagonal() const {
  if (empty()) return 0.0;
  const Vec3 side = max - min;
  const double squared = dot(side, side);
  // The plain formula wherever it is exact enough, so results elsewhere keep
  // their bits; a shape smaller than about 1e-154 needs the scaled one.
  if (squared >= DBL_MIN || squared == 0) return std::sqrt(squared);
  return std::hypot(side.x, side.y, side.z);
}

void BoundingBox::cover(const BoundingBox& other) {
  if (other.empty()) return;
  extend(other.min);
  extend(other.max);
}

BoundingBox BoundingBox::grown(const Vec3& margin) const {
  BoundingBox box = *this;
  box.extend(min - margin);
  box.extend(max + margin);
  return box;
}

bool BoundingBox::overlaps(const BoundingBox& o) const {
  return min.x <= o.max.x && o.min.x <= max.x && min.y <= o.max.y && o.min.y <= max.y &&
         min.z <= o.max.z && o.min.z <= max.z;
}

bool BoundingBox::contains(const Vec3& p) const {
  return min.x <= p.x && p.x <= max.x && min.y <= p.y && p.y <= max.y && min.z <= p.z &&
         p.z <= max.z;
}

bool BoundingBox::contains(const BoundingBox& inner) const {
  return inner.empty() || (contains(inner.min) && contains(inner.max));
}

BoundingBox bounding_box(const std::vector<Vec3>& positions, std::span<const Triangle> triangles) {
  BoundingBox box;
  for (const Triangle& t : triangles)
    for (const VertexIndex v : t) box.extend(positions[v]);
  return box;
}

BoundingBox Mesh::bounding_box() const {
  BoundingBox box;
  for (const Vec3& p : positions) box.extend(p);
  return box;
}

Status check_mesh(const Mesh& mesh, MeshDefect* defect) {
  const auto report = [defect](MeshDefect::Kind kind, std::size_t element, int axis, double value,
                               const char* text) {
    if (defect) *defect = {kind, element, axis, value};
    return bad_input(text);
  };
  char text[200];
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3& p = mesh.positions[v];
    for (int axis = 0; axis < 3; ++axis) {
      const double coordinate = p[axis];
      if (std::isfinite(coordinate) && std::fabs(coordinate) <= kMaxCoordinate) continue;
      if (!std::isfinite(coordinate)) {
        std::snprintf(text, sizeof text, "vertex %zu (counting from 0) has a non-finite coordinate",
                      v);
        return report(MeshDefect::Kind::kNonFiniteCoordinate, v, axis, coordinate, text);
      }
      std::snprintf(text, sizeof text,
                    "vertex %zu (counting from 0) has coordinate %.6g, beyond the range ergc "
                    "accepts (magnitude at most 1e38)",
                    v, coordinate);
      return report(MeshDefect::Kind::kCoordinateOutOfRange, v, axis, coordinate, text);
    }
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int corner = 0; corner < 3; ++corner) {
      const VertexIndex index = mesh.triangles[t][static_cast<std::size_t>(corner)];
      if (index < mesh.positions.size()) continue;
      std::snprintf(text, sizeof text,
                    "triangle %zu (counting from 0) has vertex index %u, out of range for the "
                    "%zu vertices",
                    t, static_cast<unsigned>(index), mesh.positions.size());
      return report(MeshDefect::Kind::kIndexOutOfRange, t, corner, index, text);
    }
  }
  const double extent = mesh.bounding_box().extent();
  if (extent > 0 && extent < kMinExtent) {
    std::snprintf(text, sizeof text,
                  "the mesh spans only %.6g (the largest side of its bounding box), below the "
                  "smallest size ergc accepts (1e-50)",
                  extent);
    return report(MeshDefect::Kind::kTooSmall, 0, 0, extent, text);
  }
  if (defect) *defect = {};
  return Status::ok();
}

}  // namespace ergc
