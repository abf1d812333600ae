#include "ergc/mesh.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace ergc {

void BoundingBox::extend(const Vec3& p) {
  min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
  max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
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

}  // namespace ergc
