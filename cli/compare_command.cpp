#include "cli/compare_command.h"

#include <cstdio>
#include <memory>

#include "cli/command_support.h"
#include "cli/progress.h"
#include "ergc/compare.h"
#include "ergc/embedded_sketch.h"
#include "ergc/graph_export.h"
#include "ergc/mesh_io.h"
#include "ergc/topology.h"

namespace ergc::cli {
namespace {

struct CompareOptions {
  std::string a, b;
  int slices = 32;
  std::string direction = "z";
  int samples = 100000;
  bool json = false;
  bool require_same_topology = false;
};

// The graph's one-line summary for the text report, or why there is none.
std::string graph_line(const std::optional<ReebGraph>& graph, const std::string& error) {
  if (!graph) return "no graph (" + error + ")";
  const NodeCounts n = graph->node_counts();
  char text[256];
  std::snprintf(text, sizeof text,
                "%zu nodes (%zu min, %zu max, %zu saddle, %zu degenerate, %zu handle-like, %zu "
                "macro), %zu arcs, %ld loops",
                n.total, n.min, n.max, n.saddle, n.degenerate, n.handle_like, n.macro,
                graph->arcs.size(), graph->loops());
  return text;
}

nlohmann::json graph_json(const std::optional<ReebGraph>& graph) {
  return graph ? nlohmann::json::parse(graph_summary_json(*graph)) : nlohmann::json(nullptr);
}

std::string topology_line(const TopologyReport& r) {
  std::string genus;
  for (long g : sorted_genus(r)) genus += (genus.empty() ? "" : ",") + std::to_string(g);
  return std::string(r.closed ? "closed" : "open") + (r.manifold ? " manifold" : " non-manifold") +
         ", " + std::to_string(r.components.size()) + " component(s), genus per component [" +
         genus + "], euler " + std::to_string(r.euler);
}

int run_compare(const CompareOptions& options) {
  auto direction = parse_direction(options.direction);
  if (!direction) return report_error(direction.status());
  // Large meshes take tens of seconds (mostly the distance queries): say
  // which step runs, on a terminal only.
  StageProgress progress("compare", !options.json && ProgressBar::stderr_is_terminal());
  progress.stage(std::string("reading ").append(options.a));
  auto a = ergc::read_surface(options.a);
  if (!a) return report_error(a.status());
  progress.stage(std::string("reading ").append(options.b));
  auto b = ergc::read_surface(options.b);
  if (!b) return report_error(b.status());
  const Stopwatch clock;
  CompareSettings settings;
  settings.samples_per_mesh = static_cast<std::size_t>(options.samples);
  settings.slices = options.slices;
  settings.direction = *direction;
  settings.on_stage = [&progress](const std::string& stage) { progress.stage(stage); };
  settings.on_progress = [&progress](double done) { progress.fraction(done); };
  auto compared = compare(*a, *b, settings);
  if (!compared) return report_error(compared.status());
  progress.clear();
  const double seconds = clock.seconds();
  const Comparison& c = *compared;
  const TopologyReport &ta = c.a, &tb = c.b;
  const bool equal = c.same_topology;
  const std::optional<bool>& intersects = c.b_self_intersects;

  if (options.json) {
    print_json(
        {{"topology_equal", equal},
         {"hausdorff", c.hausdorff},
         {"hausdorff_rel", c.hausdorff_rel()},
         {"hausdorff_a_to_b", c.a_to_b},
         {"hausdorff_b_to_a", c.b_to_a},
         {"mean", c.mean},
         {"mean_rel", c.mean_rel()},
         {"diagonal", c.diagonal},
         {"samples", c.samples},
         {"normal_deviation_deg", c.normal_deviation_deg},
         {"self_intersects", intersects ? nlohmann::json(*intersects) : nlohmann::json(nullptr)},
         {"a", nlohmann::json::parse(topology_json(ta))},
         {"b", nlohmann::json::parse(topology_json(tb))},
         {"graph_a", graph_json(c.graph_a)},
         {"graph_b", graph_json(c.graph_b)},
         {"seconds", seconds}});
  } else {
    std::printf("A           %s\n", topology_line(ta).c_str());
    std::printf("B           %s\n", topology_line(tb).c_str());
    std::printf("topology    %s\n", equal ? "equal" : "DIFFERENT");
    std::printf("graph A     %s\n", graph_line(c.graph_a, c.graph_a_error).c_str());
    std::printf("graph B     %s\n", graph_line(c.graph_b, c.graph_b_error).c_str());
    std::printf("hausdorff   %.6g (%.4f%% of A's diagonal %.6g; A->B %.6g, B->A %.6g)\n",
                c.hausdorff, 100 * c.hausdorff_rel(), c.diagonal, c.a_to_b, c.b_to_a);
    std::printf("mean        %.6g (%.4f%%)\n", c.mean, 100 * c.mean_rel());
    std::printf("normals     %.3g degrees apart on average\n", c.normal_deviation_deg);
    std::printf("B self-intersects  %s\n",
                intersects ? (*intersects ? "yes" : "no") : "unknown (not a polygon mesh)");
    std::printf("time        %.3f s\n", seconds);
  }
  if (options.require_same_topology && !equal) {
    return report_error(topology_error(options.b + ": topology differs from " + options.a + ": " +
                                       topology_line(tb) + " vs " + topology_line(ta)));
  }
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* verb = app.add_subcommand("compare", "Topology, graphs and distance of two meshes");
  verb->add_option("A", options->a, "reference mesh (or a GLB holding only a sketch)")->required();
  verb->add_option("B", options->b, "mesh to compare with A (or a GLB holding only a sketch)")
      ->required();
  verb->add_option("--slices", options->slices, "levels of the side-by-side graphs")
      ->check(CLI::Range(1, 1 << 20));
  verb->add_option("--direction", options->direction, "height direction: x, y, z or X,Y,Z");
  verb->add_option("--samples", options->samples, "area samples per mesh for the distances")
      ->check(CLI::Range(0, 1 << 26));
  verb->add_flag("--json", options->json, "print one JSON object on stdout");
  verb->add_flag("--require-same-topology", options->require_same_topology,
                 "exit 4 when the topologies differ");
  verb->callback([options, &exit_code] { exit_code = run_compare(*options); });
}

}  // namespace ergc::cli
