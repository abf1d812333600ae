#include "decoder/patch_crossing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>

namespace ergc::decoder {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

BoundingBox box_of(const std::vector<Vec3>& positions, const Triangle& t) {
  BoundingBox b;
  for (const VertexIndex v : t) b.extend(positions[v]);
  return b;
}

bool overlap(const BoundingBox& a, const BoundingBox& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y &&
         a.min.z <= b.max.z && b.min.z <= a.max.z;
}

bool share_vertex(const Triangle& a, const Triangle& b) {
  for (const VertexIndex u : a)
    for (const VertexIndex v : b)
      if (u == v) return true;
  return false;
}

K::Triangle_3 to_cgal(const std::vector<Vec3>& positions, const Triangle& t) {
  const auto point = [&](VertexIndex v) {
    return K::Point_3(positions[v].x, positions[v].y, positions[v].z);
  };
  return {point(t[0]), point(t[1]), point(t[2])};
}

}  // namespace

bool patch_crosses(const std::vector<Vec3>& positions, std::span<const Triangle> patch,
                   std::span<const Triangle> around) {
  struct Entry {
    Triangle triangle;
    BoundingBox box;
    bool in_patch;
  };
  std::vector<Entry> entries;
  for (const Triangle& t : patch) entries.push_back({t, box_of(positions, t), true});
  for (const Triangle& t : around) entries.push_back({t, box_of(positions, t), false});
  // Sweep along x: only boxes whose x ranges overlap are compared.
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.box.min.x < b.box.min.x; });
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    for (std::size_t k = i + 1; k < entries.size() && entries[k].box.min.x <= e.box.max.x; ++k) {
      const Entry& f = entries[k];
      if (!(e.in_patch || f.in_patch) || !overlap(e.box, f.box) ||
          share_vertex(e.triangle, f.triangle))
        continue;
      const K::Triangle_3 a = to_cgal(positions, e.triangle), b = to_cgal(positions, f.triangle);
      if (!a.is_degenerate() && !b.is_degenerate() && CGAL::do_intersect(a, b)) return true;
    }
  }
  return false;
}

}  // namespace ergc::decoder
