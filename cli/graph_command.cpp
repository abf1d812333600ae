#include "cli/graph_command.h"

#include <cstdio>
#include <memory>

#include "cli/command_support.h"
#include "cli/repair_command.h"
#include "erg/reeb_graph.h"
#include "formats/atomic_file.h"
#include "formats/graph_export.h"
#include "formats/mesh_io.h"

namespace ergc::cli {
namespace {

struct GraphOptions {
  std::string input;
  std::string output;
  int slices = 32;
  std::string levels;
  std::string direction = "z";
  bool json = false;
  bool repair = false;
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

int run_graph(const GraphOptions& options, bool levels_given) {
  erg::ErgOptions erg_options;
  auto direction = parse_direction(options.direction);
  if (!direction) return report_error(direction.status());
  erg_options.direction = *direction;
  erg_options.slices = options.slices;
  if (levels_given) {
    auto levels = parse_levels(options.levels);
    if (!levels) return report_error(levels.status());
    erg_options.levels = *levels;
  }
  if (!options.output.empty()) {
    const Status same = formats::refuse_to_overwrite_input(options.input, options.output);
    if (!same.is_ok()) return report_error(same);
  }

  auto mesh = formats::read_mesh(options.input);
  if (!mesh) return report_error(mesh.status());
  const Stopwatch clock;
  repair::RepairReport repairs;
  if (options.repair) {
    auto repaired = repair::repair_mesh(*mesh, &repairs);
    if (!repaired) return report_error(repaired.status().with_context(options.input));
    note(options.input + ": repaired: " + repairs.summary(), options.json);
    *mesh = std::move(*repaired);
  }
  auto prepared = erg::prepare_mesh(std::move(*mesh));
  if (!prepared) return report_error(prepared.status().with_context(options.input));
  if (prepared->orientation.flipped_faces > 0) {
    note(options.input + ": reoriented " + std::to_string(prepared->orientation.flipped_faces) +
             " faces for a consistent outward winding",
         options.json);
  }
  erg::ErgTrace trace;
  const bool wants_trace = !options.output.empty();
  auto graph = erg::build_erg(*prepared, erg_options, wants_trace ? &trace : nullptr);
  if (!graph) return report_error(graph.status().with_context(options.input));
  const double seconds = clock.seconds();

  if (!options.output.empty()) {
    const Status written = formats::write_graph(options.output, *graph, *prepared, trace);
    if (!written.is_ok()) return report_error(written);
  }
  if (options.json) {
    nlohmann::json json = formats::graph_summary(*graph);
    json["seconds"] = seconds;
    if (options.repair) json["repair"] = repair_json(repairs);
    print_json(json);
  } else {
    print_summary(*graph, seconds);
    if (!options.output.empty()) std::printf("written     %s\n", options.output.c_str());
  }
  return graph->morse_ok() ? 0 : 1;
}

}  // namespace

void add_graph_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<GraphOptions>();
  CLI::App* verb = app.add_subcommand("graph", "Extended Reeb graph of a closed mesh");
  verb->add_option("MESH", options->input, "closed orientable manifold mesh")->required();
  verb->add_option("-o,--output", options->output, "write the graph: .json, .dot or .glb");
  auto* slices = verb->add_option("--slices", options->slices, "number of uniform levels")
                     ->check(CLI::Range(1, 1 << 20));
  auto* levels = verb->add_option("--levels", options->levels, "explicit heights a,b,c");
  slices->excludes(levels);
  verb->add_option("--direction", options->direction, "height direction: x, y, z or X,Y,Z");
  verb->add_flag("--json", options->json, "print one JSON object on stdout");
  verb->callback(
      [options, levels, &exit_code] { exit_code = run_graph(*options, levels->count() > 0); });
}

}  // namespace ergc::cli
