#include "container/sketch_check.h"

#include <cmath>
#include <string>

#include "container/format_bounds.h"

namespace ergc::container {

Status check_sketch(const Sketch& s) {
  if (s.bits < kMinBits || s.bits > kMaxBits) {
    return usage_error("quantization bits must be between " + std::to_string(kMinBits) + " and " +
                       std::to_string(kMaxBits));
  }
  const ErrorRecord& e = s.error;
  if (!(e.max_error >= 0 && e.max_error < 1 && e.hausdorff_rel >= 0 && e.mean_rel >= 0 &&
        e.mean_rel <= e.hausdorff_rel && e.hausdorff_rel < 1e4) ||
      (e.max_error == 0 && (e.hausdorff_rel != 0 || e.mean_rel != 0))) {
    return internal_error("sketch error record out of range");
  }
  const BoundingBox& box = s.original.bounding_box;
  if (box.empty() || !(box.diagonal() > 0) || !std::isfinite(box.diagonal())) {
    return internal_error("sketch has an empty or degenerate bounding box");
  }
  if (!std::isfinite(s.direction.x) || !std::isfinite(s.direction.y) ||
      !std::isfinite(s.direction.z) || std::abs(norm(s.direction) - 1) > 1e-9) {
    return internal_error("sketch direction is not a unit vector");
  }
  for (std::size_t i = 0; i < s.levels.size(); ++i) {
    if (!std::isfinite(s.levels[i]) || (i > 0 && !(s.levels[i] > s.levels[i - 1]))) {
      return internal_error("sketch levels are not finite and ascending");
    }
  }
  for (const SketchContour& c : s.contours) {
    if (c.level >= s.levels.size()) return internal_error("contour level out of range");
    if (c.points.size() < 3) return internal_error("contour with fewer than three points");
    for (const auto& p : c.points) {
      if (!std::isfinite(p[0]) || !std::isfinite(p[1])) {
        return internal_error("non-finite contour point");
      }
    }
  }
  const std::size_t components = s.original.components();
  for (const SketchNode& n : s.nodes) {
    if (static_cast<unsigned>(n.type) > 5 || static_cast<unsigned>(n.extremum) > 2) {
      return internal_error("bad node type");
    }
    if (components > 0 && n.component >= components) {
      return internal_error("node component out of range");
    }
    for (std::uint32_t c : n.contours) {
      if (c >= s.contours.size()) return internal_error("node contour out of range");
    }
  }
  for (const SketchArc& a : s.arcs) {
    if (a.lower_node >= s.nodes.size() || a.upper_node >= s.nodes.size()) {
      return internal_error("arc node out of range");
    }
    for (std::uint32_t c : a.contours) {
      if (c >= s.contours.size()) return internal_error("arc contour out of range");
    }
  }
  if (s.contours.size() >= kMaxCount || s.nodes.size() >= kMaxCount || s.arcs.size() >= kMaxCount) {
    return internal_error("sketch too large");
  }
  return Status::ok();
}

}  // namespace ergc::container
