#include "decoder/reconstruction.h"

#include <cstdint>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/plane_frame.h"
#include "core/sketch_validation.h"
#include "decoder/band_choice.h"
#include "decoder/blending.h"
#include "decoder/patch_context.h"
#include "decoder/patch_search.h"
#include "decoder/rings.h"
#include "decoder/surface_under_construction.h"
#include "decoder/untangle.h"

namespace ergc::decoder {
namespace {

// Adds the rings' points to the surface as fixed vertices, ring by ring,
// and returns the rings' edges, which blending holds.
std::unordered_set<std::uint64_t> lay_rings(std::vector<Ring>& rings, const PlaneFrame& frame,
                                            SurfaceUnderConstruction& surface) {
  std::unordered_set<std::uint64_t> contour_edges;
  for (Ring& ring : rings) {
    for (const Point2& p : ring.uv)
      ring.vertices.push_back(surface.add_vertex(frame.lift(p[0], p[1], ring.height), false));
    for (std::size_t i = 0; i < ring.vertices.size(); ++i)
      contour_edges.insert(
          edge_key(ring.vertices[i], ring.vertices[(i + 1) % ring.vertices.size()]));
  }
  return contour_edges;
}

// The band between each two consecutive sections of every arc.
void build_tubes(const Sketch& sketch, const std::vector<Ring>& rings, BandChoice& bands,
                 SurfaceUnderConstruction& surface, DecodeStats& stats) {
  for (const SketchArc& arc : sketch.arcs) {
    for (std::size_t k = 0; k + 1 < arc.contours.size(); ++k) {
      bands.renew_budget();
      std::vector<Triangle> band;
      const bool clean = bands.tile_untangled(rings[arc.contours[k]].vertices,
                                              rings[arc.contours[k + 1]].vertices, {}, band);
      surface.commit(band, clean);
      ++stats.tubes;
    }
  }
}

}  // namespace

Expected<Mesh> reconstruct_surface(const Sketch& sketch, const DecodeSettings& options,
                                   DecodeStats* stats) {
  ERGC_RETURN_IF_ERROR(validate_sketch(sketch));
  DecodeStats local;
  DecodeStats& counts = stats ? *stats : local;
  const PlaneFrame frame = PlaneFrame::from_direction(sketch.direction);
  std::vector<Ring> rings = build_rings(sketch, options);
  const std::vector<Vec3> crossings =
      contour_crossings(sketch, rings, frame, counts.crossing_levels);
  SurfaceUnderConstruction surface;
  const std::unordered_set<std::uint64_t> contour_edges = lay_rings(rings, frame, surface);
  BandChoice bands(surface, frame.d, crossings, counts);
  build_tubes(sketch, rings, bands, surface, counts);
  PatchSearch search({surface, rings, frame}, bands, contour_edges, crossings,
                     options.smoothing_iterations, counts);
  const std::vector<std::vector<NodeLoop>> node_loops = node_loops_of(sketch);
  for (std::size_t n = 0; n < sketch.nodes.size(); ++n)
    search.build_node(sketch.nodes[n], node_loops[n]);
  return blend_surface(std::move(surface).finish(), contour_edges, crossings,
                       options.smoothing_iterations, counts);
}

Expected<Mesh> decode_surface(const Sketch& sketch, const DecodeSettings& options,
                              DecodeStats* stats, TopologyCheck* check) {
  auto mesh = reconstruct_surface(sketch, options, stats);
  if (!mesh) return mesh.status();
  TopologyCheck local = check_topology(*mesh, sketch.original);
  const bool ok = local.ok;
  std::string message = local.message;
  if (check) *check = std::move(local);
  if (!ok) return topology_error(message);
  return mesh;
}

}  // namespace ergc::decoder
