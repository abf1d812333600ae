#include "decoder/patch_crossing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>

namespace ergc::decoder {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

struct Box {
  Vec3 lo, hi;
};

Box box_of(const std::vector<Vec3>& positions, const Triangle& t) {
  Box b{positions[t[0]], positions[t[0]]};
  for (int i = 1; i < 3; ++i) {
    const Vec3& p = positions[t[i]];
    b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y), std::min(b.lo.z, p.z)};
    b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y), std::max(b.hi.z, p.z)};
  }
  return b;
}

bool overlap(const Box& a, const Box& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y &&
         a.lo.z <= b.hi.z && b.lo.z <= a.hi.z;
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
    Box box;
    bool in_patch;
  };
  std::vector<Entry> entries;
  for (const Triangle& t : patch) entries.push_back({t, box_of(positions, t), true});
  for (const Triangle& t : around) entries.push_back({t, box_of(positions, t), false});
  // Sweep along x: only boxes whose x ranges overlap are compared.
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.box.lo.x < b.box.lo.x; });
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    for (std::size_t k = i + 1; k < entries.size() && entries[k].box.lo.x <= e.box.hi.x; ++k) {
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
