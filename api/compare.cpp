// ergc::compare: topology, graphs at shared levels, distances, self-intersection.
#include "ergc/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "api/graph_pipeline.h"
#include "compare/mesh_distance.h"
#include "core/topology.h"
#include "erg/levels.h"

namespace ergc {
namespace {

// The graph of `mesh` at `levels`, or why there is none. `reversed`
// receives, per triangle, whether orienting the mesh for its graph turned
// it to point out (a closed mesh wound inward, as horse.ply is); empty when
// none was turned.
std::optional<ReebGraph> graph_at(const Mesh& mesh, const GraphSettings& settings,
                                  std::string& error, std::vector<std::uint8_t>& reversed) {
  auto run = api::run_graph(mesh, settings, false);
  if (!run) {
    error = run.status().message();
    return std::nullopt;
  }
  if (run->prepared.orientation.flipped_faces > 0 &&
      run->prepared.mesh.triangles.size() == mesh.triangles.size()) {
    const std::vector<Triangle>& outward = run->prepared.mesh.triangles;
    reversed.resize(mesh.triangles.size());
    for (std::size_t t = 0; t < reversed.size(); ++t)
      reversed[t] = outward[t] != mesh.triangles[t] ? 1 : 0;
  }
  return std::move(run->graph);
}

}  // namespace

Expected<Comparison> compare(const Mesh& a, const Mesh& b, const CompareSettings& settings) {
  const auto stage = [&settings](const char* step) {
    if (settings.on_stage) settings.on_stage(step);
  };
  if (settings.slices < 1) return usage_error("the number of slices must be at least 1");
  auto direction = api::unit_direction(settings.direction);
  if (!direction) return direction.status();

  stage("topology and graphs");
  Comparison c;
  c.a = measure_topology(a);
  c.b = measure_topology(b);
  c.same_topology = same_topology(c.a, c.b);
  // Both graphs at A's levels, so their nodes and arcs line up.
  double hmin = HUGE_VAL, hmax = -HUGE_VAL;
  for (const Vec3& p : a.positions) {
    hmin = std::min(hmin, dot(p, *direction));
    hmax = std::max(hmax, dot(p, *direction));
  }
  GraphSettings graph;
  graph.direction = *direction;
  graph.levels = erg::uniform_levels(hmin, hmax, settings.slices);
  mesh_compare::ReversedNormals reversed;
  c.graph_a = graph_at(a, graph, c.graph_a_error, reversed.a);
  c.graph_b = graph_at(b, graph, c.graph_b_error, reversed.b);

  stage("distances");
  // Normals are compared pointing out: a mesh wound inward is otherwise
  // about 160 degrees from its own decoded sketch. The distances are
  // measured on the meshes as given (the encoder stores what this gives).
  auto distance =
      mesh_compare::mesh_distance(a, b, settings.samples_per_mesh, settings.on_progress, reversed);
  if (!distance) return distance.status();
  c.hausdorff = distance->hausdorff;
  c.a_to_b = distance->a_to_b;
  c.b_to_a = distance->b_to_a;
  c.mean = distance->mean;
  c.samples = distance->samples;
  c.normal_deviation_deg = distance->normal_deviation_deg;
  c.diagonal = c.a.bounding_box.diagonal();
  stage("self-intersection of B");
  c.b_self_intersects = mesh_compare::self_intersects(b);
  return c;
}

}  // namespace ergc
