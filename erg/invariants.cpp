#include "erg/invariants.h"

#include "core/connectivity.h"

namespace ergc::erg {

std::vector<GraphComponent> measure_invariants(const std::vector<Node>& nodes,
                                               const std::vector<Arc>& arcs,
                                               const std::vector<ComponentTopology>& components) {
  std::vector<GraphComponent> graph(components.size());
  UnionFind joined(nodes.size());
  for (const Arc& arc : arcs) {
    joined.unite(arc.lower_node, arc.upper_node);
    ++graph[nodes[arc.lower_node].component].arcs;
  }
  for (std::uint32_t n = 0; n < nodes.size(); ++n) {
    GraphComponent& c = graph[nodes[n].component];
    ++c.nodes;
    c.node_sum += 2 - static_cast<long>(nodes[n].contours.size());
    if (joined.find(n) == n) ++c.graph_components;
  }
  for (std::size_t i = 0; i < components.size(); ++i) {
    GraphComponent& c = graph[i];
    c.euler = components[i].euler;
    c.genus = components[i].genus.value_or(0);
    c.loops = static_cast<long>(c.arcs) - static_cast<long>(c.nodes) +
              static_cast<long>(c.graph_components);
  }
  return graph;
}

}  // namespace ergc::erg
