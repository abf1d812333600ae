#include "cli/repair_command.h"

#include <cstdio>
#include <memory>

#include "cli/command_support.h"
#include "cli/progress.h"
#include "core/atomic_file.h"
#include "ergc/mesh_io.h"
#include "ergc/repair.h"

namespace ergc::cli {
namespace {

struct RepairOptions {
  std::string input;
  std::string output;
  bool json = false;
};

int run_repair(const RepairOptions& options) {
  const Status same = ergc::refuse_to_overwrite_input(options.input, options.output);
  if (!same.is_ok()) return report_error(same);
  StageProgress progress("repair", !options.json && ProgressBar::stderr_is_terminal());
  progress.stage(std::string("reading ").append(options.input));
  auto mesh = ergc::read_mesh(options.input);
  if (!mesh) return report_error(mesh.status());
  const Stopwatch clock;
  progress.stage("repairing");
  ergc::RepairReport report;
  auto repaired = ergc::repair_mesh(*mesh, &report);
  if (!repaired) return report_error(repaired.status().with_context(options.input));
  const double seconds = clock.seconds();
  progress.stage(std::string("writing ").append(options.output));
  const Status written = ergc::write_mesh(*repaired, options.output);
  if (!written.is_ok()) return report_error(written);
  const TopologyReport measured = topology(*repaired);
  progress.clear();
  if (options.json) {
    nlohmann::json json = repair_json(report);
    json["topology"] = nlohmann::json::parse(topology_json(measured));
    json["seconds"] = seconds;
    print_json(json);
  } else {
    std::printf("%s: %s\n", options.input.c_str(), report.summary().c_str());
    std::printf("result: %zu vertices, %zu faces, %zu components, genus %s, closed %s\n",
                measured.vertices, measured.faces, measured.components.size(),
                measured.genus ? std::to_string(*measured.genus).c_str() : "-",
                measured.closed ? "yes" : "no");
    std::printf("written %s\n", options.output.c_str());
  }
  return 0;
}

}  // namespace

nlohmann::json repair_json(const ergc::RepairReport& r) {
  return nlohmann::json::parse(repair_report_json(r));
}

void add_repair_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RepairOptions>();
  CLI::App* verb = app.add_subcommand("repair", "Make a mesh a closed orientable manifold");
  verb->add_option("IN", options->input, "mesh to repair")->required();
  verb->add_option("-o,--output", options->output, "repaired mesh (.obj .off .ply .stl .glb)")
      ->required();
  verb->add_flag("--json", options->json, "print one JSON object on stdout");
  verb->callback([options, &exit_code] { exit_code = run_repair(*options); });
}

}  // namespace ergc::cli
