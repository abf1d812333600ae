// The Sketch: everything a .erg container holds, and all the decoder may use
// (DESIGN "Sketch"). Flat arrays with plain indices; no pointers into meshes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace ergc {

//! The original mesh's statistics, so the decoder can prove its output keeps them.
struct OriginalStats {
  std::uint64_t vertices = 0;
  std::uint64_t faces = 0;
  std::int64_t euler = 0;
  std::vector<std::int32_t> genus_per_component;  //!< in order of first triangle
  BoundingBox bounding_box;

  std::size_t components() const { return genus_per_component.size(); }
  std::int64_t genus() const {
    std::int64_t sum = 0;
    for (std::int32_t g : genus_per_component) sum += g;
    return sum;
  }
};

//! Node types, numbered as stored (values are part of the format).
enum class SketchNodeType : std::uint8_t {
  kMinimum = 0,
  kMaximum = 1,
  kSaddle = 2,
  kDegenerate = 3,
  kHandleLike = 4,
  kMacro = 5,
};
//! For degenerate and handle-like nodes: on which side of its loops the node lies.
enum class SketchExtremum : std::uint8_t { kNone = 0, kMinimum = 1, kMaximum = 2 };

//! A closed polygon in a level plane, as 2D coordinates in that plane's frame
//! (PlaneFrame::from_direction(direction)). Oriented as the surface induces:
//! walking along it, the surface above the level lies on the left when seen
//! from outside (so an outer loop runs counter-clockwise seen from above).
struct SketchContour {
  std::uint32_t level = 0;  //!< index into Sketch::levels
  std::vector<std::array<double, 2>> points;
};

struct SketchNode {
  SketchNodeType type = SketchNodeType::kMinimum;
  SketchExtremum extremum = SketchExtremum::kNone;
  std::vector<std::uint32_t> contours;  //!< its boundary loops (the critical sections)
  Vec3 representative;                  //!< extreme vertex of an extremum, saddle vertex otherwise
  std::uint32_t component = 0;
};

//! A tube of the surface from a lower node to an upper one through the
//! listed sections, lowest first: front() is a boundary contour of
//! lower_node, back() one of upper_node (the same contour when the arc is
//! empty), and any contours between are intermediate sections.
struct SketchArc {
  std::uint32_t lower_node = 0, upper_node = 0;
  std::vector<std::uint32_t> contours;
};

struct Sketch {
  OriginalStats original;
  Vec3 direction{0, 0, 1};     //!< unit height direction
  std::vector<double> levels;  //!< heights along `direction`, ascending
  std::vector<SketchContour> contours;
  std::vector<SketchNode> nodes;
  std::vector<SketchArc> arcs;
};

}  // namespace ergc
