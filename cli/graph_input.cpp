#include "cli/graph_input.h"

#include "cli/progress.h"
#include "core/atomic_file.h"
#include "ergc/mesh_io.h"
#include "ergc/topology.h"

namespace ergc::cli {

void add_graph_input_options(CLI::App* verb, GraphInputOptions& options) {
  verb->add_option("MESH", options.input, "closed orientable manifold mesh")->required();
  options.slices_option = verb->add_option("--slices", options.slices, "number of uniform levels")
                              ->check(CLI::Range(1, 1 << 20));
  options.levels_option = verb->add_option("--levels", options.levels, "explicit heights a,b,c");
  options.slices_option->excludes(options.levels_option);
  verb->add_option("--direction", options.direction,
                   "height direction: x, y, z or X,Y,Z (encode: also auto, the best of z and "
                   "the principal axes)");
  verb->add_flag("--repair", options.repair, "repair the mesh first (see ergc repair)");
}

Expected<GraphSettings> graph_settings(const GraphInputOptions& options) {
  GraphSettings settings;
  if (options.direction == "auto") {
    return usage_error(
        "--direction auto picks the direction with the smallest sketch: only "
        "encode takes it");
  }
  auto direction = parse_direction(options.direction);
  if (!direction) return direction.status();
  settings.direction = *direction;
  settings.slices = options.slices;
  if (options.levels_option && options.levels_option->count() > 0) {
    auto levels = parse_levels(options.levels);
    if (!levels) return levels.status();
    settings.levels = *levels;
  }
  settings.on_stage = [](const std::string& stage) { show_stage(stage); };
  return settings;
}

Expected<InputMesh> read_input_mesh(const GraphInputOptions& options, const std::string& output,
                                    bool quiet) {
  if (!output.empty()) {
    const Status same = refuse_to_overwrite_input(options.input, output);
    if (!same.is_ok()) return same;
  }
  show_stage(std::string("reading ").append(options.input));
  auto mesh = read_mesh(options.input);
  if (!mesh) return mesh.status();
  InputMesh input{std::move(*mesh), Stopwatch(), std::nullopt};
  if (options.repair) {
    show_stage("repairing");
    RepairReport repairs;
    auto repaired = repair_mesh(input.mesh, &repairs);
    if (!repaired) return repaired.status().with_context(options.input);
    note(options.input + ": repaired: " + repairs.summary(), quiet);
    input.mesh = std::move(*repaired);
    input.repairs = repairs;
  }
  return input;
}

Status explain_refusal(const Status& refusal, const GraphInputOptions& options,
                       const InputMesh& input) {
  const Status named = refusal.with_context(options.input);
  if (refusal.code() != StatusCode::kTopology || options.repair) return named;
  if (topology(input.mesh).is_closed_orientable_manifold()) return named;
  return {named.code(), named.message() + "; hint: ergc repair, or --repair"};
}

void note_reoriented_faces(const std::string& input, const ReebGraph& graph, bool quiet) {
  if (graph.reoriented_faces == 0) return;
  note(input + ": reoriented " + std::to_string(graph.reoriented_faces) +
           " faces for a consistent outward winding",
       quiet);
}

}  // namespace ergc::cli
