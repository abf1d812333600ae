#include "cli/graph_command.h"

#include <cstdio>
#include <memory>

#include "cli/command_support.h"
#include "cli/graph_input.h"
#include "cli/progress.h"
#include "cli/repair_command.h"
#include "erg/reeb_graph.h"
#include "formats/atomic_file.h"
#include "formats/graph_export.h"
#include "formats/mesh_io.h"

namespace ergc::cli {
namespace {

struct GraphOptions {
  GraphInputOptions in;
  std::string output;
  bool json = false;
};

void print_summary(const erg::ReebGraph& g, double seconds) {
  const erg::NodeCounts n = g.node_counts();
  std::printf("levels      %zu (%d asked, %d nudged off vertex heights, %d added by refinement)\n",
              g.levels.size(), g.requested_levels, g.nudged_levels, g.refinements);
  std::printf(
      "nodes       %zu: %zu min, %zu max, %zu saddle, %zu degenerate, %zu handle-like, %zu macro\n",
      n.total, n.min, n.max, n.saddle, n.degenerate, n.handle_like, n.macro);
  std::printf("arcs        %zu (%zu contours)\n", g.arcs.size(), g.contours.size());
  std::printf("loops       %ld (genus %ld, euler %ld)\n", g.loops(), g.genus(), g.euler());
  std::printf("invariants  %s (sum of 2 - degree = euler, loops = genus, per component)\n",
              g.morse_ok() ? "ok" : "VIOLATED");
  std::printf("time        %.3f s\n", seconds);
}

int run_graph(const GraphOptions& options) {
  StageProgress progress("graph", !options.json && ProgressBar::stderr_is_terminal());
  auto run = run_graph_pipeline(options.in, options.output, options.json, !options.output.empty());
  if (!run) return report_error(run.status());
  const double seconds = (*run)->clock.seconds();
  const erg::ReebGraph& graph = (*run)->graph;

  if (!options.output.empty()) {
    progress.stage(std::string("writing ").append(options.output));
    const Status written =
        formats::write_graph(options.output, graph, (*run)->prepared, (*run)->trace);
    if (!written.is_ok()) return report_error(written);
  }
  progress.clear();
  if (options.json) {
    nlohmann::json json = formats::graph_summary(graph);
    json["seconds"] = seconds;
    if ((*run)->repairs) json["repair"] = repair_json(*(*run)->repairs);
    print_json(json);
  } else {
    print_summary(graph, seconds);
    if (!options.output.empty()) std::printf("written     %s\n", options.output.c_str());
  }
  return graph.morse_ok() ? 0 : 1;
}

}  // namespace

void add_graph_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<GraphOptions>();
  CLI::App* verb = app.add_subcommand("graph", "Extended Reeb graph of a closed mesh");
  add_graph_input_options(verb, options->in);
  verb->add_option("-o,--output", options->output, "write the graph: .json, .dot or .glb");
  verb->add_flag("--json", options->json, "print one JSON object on stdout");
  verb->callback([options, &exit_code] { exit_code = run_graph(*options); });
}

}  // namespace ergc::cli
