#include "cli/graph_command.h"

#include <cstdio>
#include <memory>

#include "cli/command_support.h"
#include "cli/graph_input.h"
#include "cli/progress.h"
#include "cli/repair_command.h"
#include "ergc/graph_export.h"
#include "ergc/reeb_graph.h"

namespace ergc::cli {
namespace {

struct GraphOptions {
  GraphInputOptions in;
  std::string output;
  bool json = false;
};

void print_summary(const ReebGraph& g, double seconds) {
  const NodeCounts n = g.node_counts();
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
  auto settings = graph_settings(options.in);
  if (!settings) return report_error(settings.status());
  auto input = read_input_mesh(options.in, options.output, options.json);
  if (!input) return report_error(input.status());
  // `seconds` excludes writing the file (DESIGN), and an error once writing
  // has begun is about the output, whose path it already names.
  std::optional<double> seconds_before_writing;
  settings->on_stage = [&](const std::string& stage) {
    if (stage.rfind("writing ", 0) == 0) seconds_before_writing = input->clock.seconds();
    show_stage(stage);
  };
  auto built = options.output.empty() ? reeb_graph(input->mesh, *settings)
                                      : write_graph(options.output, input->mesh, *settings);
  if (!built) {
    return report_error(seconds_before_writing
                            ? built.status()
                            : explain_refusal(built.status(), options.in, *input));
  }
  const double seconds = seconds_before_writing.value_or(input->clock.seconds());
  const ReebGraph& graph = *built;
  note_reoriented_faces(options.in.input, graph, options.json);
  progress.clear();
  if (options.json) {
    nlohmann::json json = nlohmann::json::parse(graph_summary_json(graph));
    json["seconds"] = seconds;
    if (input->repairs) json["repair"] = repair_json(*input->repairs);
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
