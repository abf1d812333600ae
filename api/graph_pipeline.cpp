#include "api/graph_pipeline.h"

#include <algorithm>
#include <cmath>

namespace ergc::api {

Expected<Vec3> unit_direction(const Vec3& d) {
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z)) {
    return usage_error("the direction must be a finite vector");
  }
  const double largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (!(largest > 0)) return usage_error("the direction must not be zero");
  const Vec3 scaled{d.x / largest, d.y / largest, d.z / largest};
  return scaled * (1.0 / norm(scaled));
}

Expected<GraphRun> run_graph(Mesh mesh, const GraphSettings& settings, bool keep_trace) {
  const auto stage = [&settings](const char* name) {
    if (settings.on_stage) settings.on_stage(name);
  };
  auto direction = unit_direction(settings.direction);
  if (!direction) return direction.status();
  GraphSettings unit = settings;
  unit.direction = *direction;

  stage("checking topology and orientation");
  auto prepared = erg::prepare_mesh(std::move(mesh));
  if (!prepared) return prepared.status();
  GraphRun run;
  run.prepared = std::move(*prepared);
  stage("building the Reeb graph");
  auto graph = erg::build_erg(run.prepared, unit, keep_trace ? &run.trace : nullptr);
  if (!graph) return graph.status();
  run.graph = std::move(*graph);
  run.graph.reoriented_faces = run.prepared.orientation.flipped_faces;
  return run;
}

}  // namespace ergc::api
