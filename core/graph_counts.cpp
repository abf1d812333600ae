// ReebGraph's summaries (include/ergc/reeb_graph.h): node counts by type and
// the invariants summed over components.
#include <algorithm>

#include "ergc/reeb_graph.h"

namespace ergc {

NodeCounts ReebGraph::node_counts() const {
  NodeCounts counts;
  counts.total = nodes.size();
  for (const Node& node : nodes) {
    switch (node.type) {
      case NodeType::kMinimum:
        ++counts.min;
        break;
      case NodeType::kMaximum:
        ++counts.max;
        break;
      case NodeType::kSaddle:
        ++counts.saddle;
        break;
      case NodeType::kDegenerate:
        ++counts.degenerate;
        break;
      case NodeType::kHandleLike:
        ++counts.handle_like;
        break;
      case NodeType::kMacro:
        ++counts.macro;
        break;
    }
  }
  return counts;
}

long ReebGraph::euler() const {
  long sum = 0;
  for (const GraphComponent& c : components) sum += c.euler;
  return sum;
}
long ReebGraph::genus() const {
  long sum = 0;
  for (const GraphComponent& c : components) sum += c.genus;
  return sum;
}
long ReebGraph::loops() const {
  long sum = 0;
  for (const GraphComponent& c : components) sum += c.loops;
  return sum;
}
bool ReebGraph::morse_ok() const {
  return std::all_of(components.begin(), components.end(),
                     [](const GraphComponent& c) { return c.morse_ok(); });
}

}  // namespace ergc
