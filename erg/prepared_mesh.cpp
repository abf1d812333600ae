#include "erg/prepared_mesh.h"

namespace ergc::erg {

Expected<PreparedMesh> prepare_mesh(Mesh mesh) {
  PreparedMesh prepared;
  prepared.edges = build_edges(mesh);
  prepared.topology = measure_topology(mesh, prepared.edges);
  if (!prepared.topology.is_closed_orientable_manifold()) {
    return topology_error("not a closed orientable 2-manifold: " + prepared.topology.defects() +
                          " (hint: ergc repair, or --repair)");
  }
  auto fix = orient_consistently(mesh, prepared.edges);
  if (!fix) return fix.status();
  prepared.orientation = *fix;

  UnionFind joined(mesh.positions.size());
  for (const Triangle& t : mesh.triangles) {
    joined.unite(t[0], t[1]);
    joined.unite(t[1], t[2]);
  }
  prepared.vertex_component.assign(mesh.positions.size(), kNoIndex);
  std::vector<std::uint32_t> component_of_root(mesh.positions.size(), kNoIndex);
  std::uint32_t next = 0;
  for (const Triangle& t : mesh.triangles) {
    const std::uint32_t root = joined.find(t[0]);
    if (component_of_root[root] == kNoIndex) component_of_root[root] = next++;
  }
  for (VertexIndex v = 0; v < mesh.positions.size(); ++v) {
    prepared.vertex_component[v] = component_of_root[joined.find(v)];
  }
  prepared.mesh = std::move(mesh);
  return prepared;
}

}  // namespace ergc::erg
