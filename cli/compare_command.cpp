#include "cli/compare_command.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "cli/command_support.h"
#include "cli/progress.h"
#include "compare/mesh_distance.h"
#include "erg/levels.h"
#include "erg/reeb_graph.h"
#include "formats/graph_export.h"
#include "formats/mesh_io.h"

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

std::vector<long> sorted_genus(const TopologyReport& r) {
  std::vector<long> g;
  for (const ComponentTopology& c : r.components) g.push_back(c.genus.value_or(-1));
  std::sort(g.begin(), g.end());
  return g;
}

bool same_topology(const TopologyReport& a, const TopologyReport& b) {
  return a.closed == b.closed && a.manifold == b.manifold && a.orientable == b.orientable &&
         a.boundary_loops == b.boundary_loops && a.euler == b.euler &&
         sorted_genus(a) == sorted_genus(b);
}

// The ERG of `mesh` at explicit `levels` along `direction`, or why there is none.
nlohmann::json graph_of(const Mesh& mesh, const Vec3& direction, const std::vector<double>& levels,
                        std::string& line) {
  auto prepared = erg::prepare_mesh(mesh);
  if (!prepared) {
    line = "no graph (" + prepared.status().message() + ")";
    return nullptr;
  }
  erg::ErgOptions options;
  options.direction = direction;
  options.levels = levels;
  auto graph = erg::build_erg(*prepared, options);
  if (!graph) {
    line = "no graph (" + graph.status().message() + ")";
    return nullptr;
  }
  const erg::NodeCounts n = graph->node_counts();
  char text[256];
  std::snprintf(text, sizeof text,
                "%zu nodes (%zu min, %zu max, %zu saddle, %zu degenerate, %zu handle-like, %zu "
                "macro), %zu arcs, %ld loops",
                n.total, n.min, n.max, n.saddle, n.degenerate, n.handle_like, n.macro,
                graph->arcs.size(), graph->loops());
  line = text;
  return formats::graph_summary(*graph);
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
  auto a = formats::read_mesh(options.a);
  if (!a) return report_error(a.status());
  progress.stage(std::string("reading ").append(options.b));
  auto b = formats::read_mesh(options.b);
  if (!b) return report_error(b.status());
  const Stopwatch clock;

  progress.stage("topology and graphs");
  const TopologyReport ta = measure_topology(*a), tb = measure_topology(*b);
  const bool equal = same_topology(ta, tb);

  // Both graphs at A's levels, so their nodes and arcs line up.
  double hmin = HUGE_VAL, hmax = -HUGE_VAL;
  for (const Vec3& p : a->positions) {
    hmin = std::min(hmin, dot(p, *direction));
    hmax = std::max(hmax, dot(p, *direction));
  }
  const std::vector<double> levels = erg::uniform_levels(hmin, hmax, options.slices);
  std::string graph_a, graph_b;
  nlohmann::json ga = graph_of(*a, *direction, levels, graph_a);
  nlohmann::json gb = graph_of(*b, *direction, levels, graph_b);

  progress.stage("distances");
  auto distance = compare::mesh_distance(*a, *b, static_cast<std::size_t>(options.samples),
                                         [&](double done) { progress.fraction(done); });
  if (!distance) return report_error(distance.status());
  progress.stage(std::string("self-intersection of ").append(options.b));
  const std::optional<bool> intersects = compare::self_intersects(*b);
  progress.clear();
  const double diagonal = ta.bounding_box.diagonal();
  const double seconds = clock.seconds();
  const auto rel = [&](double x) { return diagonal > 0 ? x / diagonal : 0.0; };

  if (options.json) {
    print_json(
        {{"topology_equal", equal},
         {"hausdorff", distance->hausdorff},
         {"hausdorff_rel", rel(distance->hausdorff)},
         {"hausdorff_a_to_b", distance->a_to_b},
         {"hausdorff_b_to_a", distance->b_to_a},
         {"mean", distance->mean},
         {"mean_rel", rel(distance->mean)},
         {"diagonal", diagonal},
         {"samples", distance->samples},
         {"self_intersects", intersects ? nlohmann::json(*intersects) : nlohmann::json(nullptr)},
         {"a", topology_json(ta)},
         {"b", topology_json(tb)},
         {"graph_a", ga},
         {"graph_b", gb},
         {"seconds", seconds}});
  } else {
    std::printf("A           %s\n", topology_line(ta).c_str());
    std::printf("B           %s\n", topology_line(tb).c_str());
    std::printf("topology    %s\n", equal ? "equal" : "DIFFERENT");
    std::printf("graph A     %s\n", graph_a.c_str());
    std::printf("graph B     %s\n", graph_b.c_str());
    std::printf("hausdorff   %.6g (%.4f%% of A's diagonal %.6g; A->B %.6g, B->A %.6g)\n",
                distance->hausdorff, 100 * rel(distance->hausdorff), diagonal, distance->a_to_b,
                distance->b_to_a);
    std::printf("mean        %.6g (%.4f%%)\n", distance->mean, 100 * rel(distance->mean));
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
  verb->add_option("A", options->a, "reference mesh")->required();
  verb->add_option("B", options->b, "mesh to compare with A")->required();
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
