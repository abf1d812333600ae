#include "erg/prepared_mesh.h"

namespace ergc::erg {

Expected<PreparedMesh> prepare_mesh(Mesh mesh) {
  PreparedMesh prepared;
  prepared.edges = build_edges(mesh);
  prepared.topology = measure_topology(mesh, prepared.edges, &prepared.vertex_component);
  if (!prepared.topology.is_closed_orientable_manifold()) {
    return topology_error("not a closed orientable 2-manifold: " + prepared.topology.defects() +
                          " (it may be repairable)");
  }
  auto fix = orient_consistently(mesh, prepared.edges, prepared.vertex_component,
                                 prepared.topology.components.size());
  if (!fix) return fix.status();
  prepared.orientation = *fix;
  prepared.mesh = std::move(mesh);
  return prepared;
}

}  // namespace ergc::erg
