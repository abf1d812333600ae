// ergc::sketch_geometry: container bytes -> the sections, nodes and arcs a
// sketch stores, in 3D.
#include <utility>

#include "container/container.h"
#include "core/plane_frame.h"
#include "core/sketch_validation.h"
#include "ergc/sketch_info.h"

namespace ergc {

Expected<SketchGeometry> sketch_geometry(std::string_view bytes, const std::string& name) {
  auto sketch = container::decode_sketch(bytes, name);
  if (!sketch) return sketch.status();
  // Every index below is in range once the sketch is valid.
  if (Status valid = validate_sketch(*sketch); !valid.is_ok()) return valid.with_context(name);
  const PlaneFrame frame = PlaneFrame::from_direction(sketch->direction);
  SketchGeometry geometry;
  geometry.contours.reserve(sketch->contours.size());
  for (const SketchContour& contour : sketch->contours) {
    SketchSection section;
    section.height = sketch->levels[contour.level];
    section.points.reserve(contour.points.size());
    for (const auto& [u, v] : contour.points) {
      section.points.push_back(frame.lift(u, v, section.height));
    }
    geometry.contours.push_back(std::move(section));
  }
  geometry.nodes.reserve(sketch->nodes.size());
  for (const SketchNode& node : sketch->nodes) {
    geometry.nodes.push_back({node.representative, node.type});
  }
  geometry.arcs.reserve(sketch->arcs.size());
  for (const SketchArc& arc : sketch->arcs)
    geometry.arcs.push_back({arc.lower_node, arc.upper_node});
  return geometry;
}

}  // namespace ergc
