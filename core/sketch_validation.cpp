#include "core/sketch_validation.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace ergc {

Status validate_sketch(const Sketch& s) {
  if (!std::isfinite(s.direction.x) || !std::isfinite(s.direction.y) ||
      !std::isfinite(s.direction.z) || std::abs(norm(s.direction) - 1.0) > 1e-6) {
    return bad_input("sketch: the height direction is not a unit vector");
  }
  for (std::size_t i = 0; i < s.levels.size(); ++i) {
    if (!std::isfinite(s.levels[i]))
      return bad_input("sketch: level " + std::to_string(i) + " is not finite");
  }
  for (std::size_t c = 0; c < s.contours.size(); ++c) {
    const SketchContour& contour = s.contours[c];
    if (contour.level >= s.levels.size()) {
      return bad_input("sketch: contour " + std::to_string(c) + " names level " +
                       std::to_string(contour.level) + " of " + std::to_string(s.levels.size()));
    }
    if (contour.points.empty())
      return bad_input("sketch: contour " + std::to_string(c) + " is empty");
    for (const auto& p : contour.points) {
      if (!std::isfinite(p[0]) || !std::isfinite(p[1])) {
        return bad_input("sketch: contour " + std::to_string(c) + " has a non-finite point");
      }
    }
  }
  // Every contour bounds exactly one patch below it and one above.
  std::vector<int> below(s.contours.size(), 0), above(s.contours.size(), 0);
  std::vector<std::vector<std::uint32_t>> node_ends(s.nodes.size());
  for (std::size_t a = 0; a < s.arcs.size(); ++a) {
    const SketchArc& arc = s.arcs[a];
    const std::string name = "sketch: arc " + std::to_string(a);
    if (arc.lower_node >= s.nodes.size() || arc.upper_node >= s.nodes.size()) {
      return bad_input(name + " names a node out of range");
    }
    if (arc.contours.empty()) return bad_input(name + " has no contour");
    for (std::uint32_t c : arc.contours) {
      if (c >= s.contours.size())
        return bad_input(name + " names contour " + std::to_string(c) + " out of range");
    }
    for (std::size_t k = 0; k + 1 < arc.contours.size(); ++k) {
      ++above[arc.contours[k]];
      ++below[arc.contours[k + 1]];
    }
    ++below[arc.contours.front()];
    node_ends[arc.lower_node].push_back(arc.contours.front());
    ++above[arc.contours.back()];
    node_ends[arc.upper_node].push_back(arc.contours.back());
  }
  for (std::size_t c = 0; c < s.contours.size(); ++c) {
    if (below[c] != 1 || above[c] != 1) {
      return bad_input("sketch: contour " + std::to_string(c) + " bounds " +
                       std::to_string(below[c]) + " patches below it and " +
                       std::to_string(above[c]) + " above (a closed surface needs one each)");
    }
  }
  for (std::size_t n = 0; n < s.nodes.size(); ++n) {
    std::vector<std::uint32_t> from_arcs = node_ends[n], listed = s.nodes[n].contours;
    std::sort(from_arcs.begin(), from_arcs.end());
    std::sort(listed.begin(), listed.end());
    if (from_arcs != listed || listed.empty()) {
      return bad_input("sketch: node " + std::to_string(n) +
                       "'s contours are not the ends of its arcs");
    }
    const Vec3& r = s.nodes[n].representative;
    if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z)) {
      return bad_input("sketch: node " + std::to_string(n) +
                       " has a non-finite representative point");
    }
  }
  return Status::ok();
}

}  // namespace ergc
