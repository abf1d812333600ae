#include "cli/graph_input.h"

#include "cli/progress.h"
#include "formats/atomic_file.h"
#include "formats/mesh_io.h"

namespace ergc::cli {

void add_graph_input_options(CLI::App* verb, GraphInputOptions& options) {
  verb->add_option("MESH", options.input, "closed orientable manifold mesh")->required();
  auto* slices = verb->add_option("--slices", options.slices, "number of uniform levels")
                     ->check(CLI::Range(1, 1 << 20));
  options.levels_option = verb->add_option("--levels", options.levels, "explicit heights a,b,c");
  slices->excludes(options.levels_option);
  verb->add_option("--direction", options.direction, "height direction: x, y, z or X,Y,Z");
  verb->add_flag("--repair", options.repair, "repair the mesh first (see ergc repair)");
}

Expected<std::unique_ptr<GraphRun>> run_graph_pipeline(const GraphInputOptions& options,
                                                       const std::string& output, bool quiet,
                                                       bool keep_trace) {
  erg::ErgOptions erg_options;
  auto direction = parse_direction(options.direction);
  if (!direction) return direction.status();
  erg_options.direction = *direction;
  erg_options.slices = options.slices;
  if (options.levels_option && options.levels_option->count() > 0) {
    auto levels = parse_levels(options.levels);
    if (!levels) return levels.status();
    erg_options.levels = *levels;
  }
  if (!output.empty()) {
    const Status same = formats::refuse_to_overwrite_input(options.input, output);
    if (!same.is_ok()) return same;
  }

  show_stage(std::string("reading ").append(options.input));
  auto mesh = formats::read_mesh(options.input);
  if (!mesh) return mesh.status();
  auto run = std::make_unique<GraphRun>();
  if (options.repair) {
    show_stage("repairing");
    repair::RepairReport repairs;
    auto repaired = repair::repair_mesh(*mesh, &repairs);
    if (!repaired) return repaired.status().with_context(options.input);
    note(options.input + ": repaired: " + repairs.summary(), quiet);
    *mesh = std::move(*repaired);
    run->repairs = repairs;
  }
  show_stage("checking topology and orientation");
  auto prepared = erg::prepare_mesh(std::move(*mesh));
  if (!prepared) return prepared.status().with_context(options.input);
  if (prepared->orientation.flipped_faces > 0) {
    note(options.input + ": reoriented " + std::to_string(prepared->orientation.flipped_faces) +
             " faces for a consistent outward winding",
         quiet);
  }
  run->prepared = std::move(*prepared);
  show_stage("building the Reeb graph");
  auto graph = erg::build_erg(run->prepared, erg_options, keep_trace ? &run->trace : nullptr);
  if (!graph) return graph.status().with_context(options.input);
  run->graph = std::move(*graph);
  return run;
}

}  // namespace ergc::cli
