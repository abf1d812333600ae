// The decoded contours (DESIGN "Reconstruction"): each contour of a sketch
// as a ring of plane points ready to be tiled, and the loops of each node
// that its patch is bounded by.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/plane_frame.h"
#include "core/sketch.h"
#include "decoder/planar_patch.h"
#include "ergc/decode.h"
#include "ergc/mesh.h"

namespace ergc::decoder {

//! A decoded contour: its vertices in the output and their plane coordinates.
struct Ring {
  std::vector<VertexIndex> vertices;  //!< empty until the ring is laid into the surface
  std::vector<Point2> uv;
  double height = 0;
};

//! One boundary loop of a node, and whether the node lies above it.
struct NodeLoop {
  std::uint32_t contour = 0;
  bool node_above = false;
};

//! Per node of a valid sketch (core/sketch_validation.h), the arc ends that
//! are its loops: each arc's first contour for its lower node (which lies
//! below it), its last for its upper node, in arc order.
std::vector<std::vector<NodeLoop>> node_loops_of(const Sketch& sketch);

//! The length of the closed polyline through `points`.
double loop_length(const std::vector<Point2>& points);

//! Removes the tips of zero-width spikes, where the loop runs out and back
//! along the same segment (a thin contour quantized flat): the point whose
//! two neighbours coincide, and the repeat after it, until there is none or
//! fewer than three points are left. Such a spike bounds no area and gives
//! any surface through it two triangles folded onto each other.
void remove_spikes(std::vector<Point2>& points);

//! The contour `input` as a ring: without repeats and spikes, resampled by
//! arc length to `spacing` (between 8 and max(max_points, 8) points) when
//! it holds more points than that, its edges longer than
//! max(4 split_spacing, 4 length / max(max_points, 8)) split evenly, and
//! never fewer than three distinct points (a contour collapsed to a point
//! becomes a tiny triangle around it).
std::vector<Point2> ring_points(const std::vector<Point2>& input, double spacing,
                                double split_spacing, int max_points);

//! Quantization can put points of two contours of one level (or two passes
//! of one contour) on the same grid point, and the surfaces on either side
//! would then touch there. Each point of `rings` that shares its height and
//! plane position with another moves a hundredth of its shorter edge (far
//! below the grid step the contour was stored with) away from the others'
//! sides, toward its own: from the middle of the other points' neighbours
//! to the middle of its own.
void separate_touching_points(std::vector<Ring>& rings);

//! The spacing contours are resampled to: options.ring_spacing when
//! positive, else the original's bounding box diagonal / 500 (1e-3 when
//! that is not positive).
double ring_spacing(const Sketch& sketch, const DecodeSettings& options);

//! The spacing long ring edges are split by (ring_points splits edges
//! longer than four of it): a quarter of the error the sketch was encoded
//! for (its error.max_error, relative to the diagonal, at most 1/50), so
//! edges longer than the target are split, and never finer than
//! ring_spacing; ring_spacing itself when the sketch records no target,
//! options.ring_spacing is set, or the sketch comes from a file of format 4
//! or earlier (!split_rings_at_target). Splitting finer adds triangles to
//! a straight edge, not shape: a stored contour keeps its own points,
//! which the encoder chose for its error.
double split_spacing(const Sketch& sketch, const DecodeSettings& options);

//! One ring per contour of `sketch`, in order, at its level's height:
//! ring_points at ring_spacing, split_spacing and options.max_ring_points, then
//! separate_touching_points. Their vertices are left empty.
std::vector<Ring> build_rings(const Sketch& sketch, const DecodeSettings& options);

//! Where rings of one level cross (decoder/patch_crossing.h,
//! loop_crossings), lifted by `frame` to their level: no surface through
//! them is free of self-intersections there. Adds the number of levels
//! with such crossings to `crossing_levels`.
std::vector<Vec3> contour_crossings(const Sketch& sketch, const std::vector<Ring>& rings,
                                    const PlaneFrame& frame, std::size_t& crossing_levels);

//! The directed boundary a node patch must have along `loop`: the ring's
//! vertices in their order when the node lies above it (the surface above
//! is on the left), reversed when below.
std::vector<VertexIndex> patch_boundary(const std::vector<Ring>& rings, const NodeLoop& loop);

}  // namespace ergc::decoder
