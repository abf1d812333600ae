// ergc::reeb_graph, ergc::topology and the graph exports of the public API.
#include "ergc/reeb_graph.h"

#include "api/graph_pipeline.h"
#include "core/atomic_file.h"
#include "core/topology.h"
#include "ergc/graph_export.h"
#include "ergc/topology.h"
#include "graph_export/graph_export.h"

namespace ergc {

TopologyReport topology(const Mesh& mesh) { return measure_topology(mesh); }

Expected<ReebGraph> reeb_graph(const Mesh& mesh, const GraphSettings& settings) {
  auto run = api::run_graph(mesh, settings, false);
  if (!run) return run.status();
  return std::move(run->graph);
}

std::string graph_summary_json(const ReebGraph& graph) {
  return graph_export::graph_summary(graph).dump();
}

Expected<ReebGraph> write_graph(const std::string& path, const Mesh& mesh,
                                const GraphSettings& settings) {
  auto run = api::run_graph(mesh, settings, true);
  if (!run) return run.status();
  if (settings.on_stage) settings.on_stage("writing " + path);
  const Status written = graph_export::write_graph(path, run->graph, run->prepared, run->trace);
  if (!written.is_ok()) return written;
  return std::move(run->graph);
}

}  // namespace ergc
