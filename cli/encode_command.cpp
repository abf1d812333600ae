#include "cli/encode_command.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>

#include "cli/batch_encode.h"
#include "cli/command_support.h"
#include "cli/graph_input.h"
#include "cli/progress.h"
#include "cli/repair_command.h"
#include "ergc/encode.h"
#include "ergc/files.h"
#include "ergc/graph_export.h"
#include "ergc/sketch_info.h"

namespace ergc::cli {
namespace {

nlohmann::json sections_json(const ContainerInfo& info) {
  nlohmann::json sections = nlohmann::json::object();
  for (const SectionSize& s : info.sections) sections[s.name] = s.bytes;
  return sections;
}

void print_encode_text(const EncodeResult& r) {
  std::printf("sketch      %zu bytes: ", r.bytes);
  const char* sep = "";
  for (const SectionSize& s : r.info.sections) {
    std::printf("%s%s %zu", sep, s.name.c_str(), s.bytes);
    sep = ", ";
  }
  std::printf("\ncontours    %zu with %zu points (%zu before simplifying within %g)\n",
              r.info.contours, r.info.points, r.points_before, r.tolerance);
  std::printf("graph       %zu nodes, %zu arcs, genus %ld, invariants %s\n", r.nodes, r.arcs,
              r.genus, r.morse_ok ? "ok" : "VIOLATED");
  if (r.report.max_error > 0) {
    std::printf(
        "error       %.2f%% of the diagonal (%s %g%%; mean %.3f%%), %d slices + %zu added "
        "levels, %zu intermediate sections, %zu trials\n",
        100 * r.report.hausdorff_rel, r.report.error_met ? "within" : "NOT within",
        100 * r.report.max_error, 100 * r.report.mean_rel, r.report.slices, r.report.added_levels,
        r.report.sections, r.report.trials);
  }
  if (r.info.chunks.size() > 1) {
    std::printf("chunks      %zu, decodable prefixes of", r.info.chunks.size());
    for (const ChunkInfo& c : r.info.chunks) {
      std::printf(" %zu B (%.2f%%)", c.bytes, 100 * c.hausdorff_rel);
    }
    std::printf("\n");
  }
  if (r.report.directions_tried > 1) {
    const Vec3& d = r.report.direction;
    std::printf("direction   %.4f, %.4f, %.4f (the best of %zu tried)\n", d.x, d.y, d.z,
                r.report.directions_tried);
  }
  std::printf("time        %.3f s\n", r.seconds);
  std::printf("written     %s\n", r.output.c_str());
}

int run_encode(const EncodeCliOptions& options) {
  StageProgress progress("encode", !options.json && ProgressBar::stderr_is_terminal());
  const EncodeResult result =
      encode_mesh_file(options, options.in.input, options.output, options.json);
  if (!result.status.is_ok()) return report_error(result.status);
  progress.clear();
  if (options.json) {
    print_json(result.json);
  } else {
    print_encode_text(result);
  }
  return result.exit_code;
}

}  // namespace

EncodeResult encode_mesh_file(const EncodeCliOptions& options, const std::string& input,
                              const std::string& output, bool quiet,
                              const std::function<bool()>& begin_write,
                              const std::function<void()>& end_write) {
  EncodeResult result;
  result.output = output;
  const auto fail = [&result](const Status& status) {
    result.status = status;
    result.exit_code = static_cast<int>(status.code());
    return result;
  };
  GraphInputOptions in = options.in;
  in.input = input;
  const bool auto_direction = in.direction == "auto";
  if (auto_direction) in.direction = "z";
  auto graph = graph_settings(in);
  if (!graph) return fail(graph.status());
  auto mesh = read_input_mesh(in, output, quiet);
  if (!mesh) return fail(mesh.status());

  EncodeSettings settings;
  settings.graph = std::move(*graph);
  settings.sections.sections_per_arc = options.sections;
  settings.sections.tolerance = options.tolerance;
  settings.max_error = options.max_error;
  settings.auto_direction = auto_direction;
  settings.bits = options.bits;
  settings.simplify = options.simplify;
  settings.draco = options.draco;
  auto encoded = encode(mesh->mesh, settings);
  if (!encoded) return fail(explain_refusal(encoded.status(), in, *mesh));
  const double seconds = mesh->clock.seconds();
  note_reoriented_faces(input, encoded->graph, quiet);

  const EncodeReport& bound = encoded->report;
  if (bound.max_error > 0 && !bound.error_met) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "no sketch found within %g of the diagonal; the closest is at %.4g",
                  bound.max_error, bound.hausdorff_rel);
    if (options.require_error) return fail(topology_error(input + ": " + text));
    if (!quiet) std::fprintf(stderr, "ergc: %s: %s\n", input.c_str(), text);
  }

  // The batch's interrupt check: once a signal has arrived, abandon the file
  // rather than start writing it.
  if (begin_write && !begin_write()) {
    result.abandoned = true;
    return fail(internal_error(input + ": abandoned (interrupted)"));
  }
  show_stage(std::string("writing ").append(output));
  const Status written = write_file(output, encoded->bytes);
  if (end_write) end_write();
  if (!written.is_ok()) return fail(written);

  const ReebGraph& g = encoded->graph;
  const EncodeReport& report = encoded->report;
  result.info = report.container;
  result.seconds = seconds;
  result.bytes = encoded->bytes.size();
  result.triangles = mesh->mesh.triangle_count();
  result.points_before = report.points_before_simplification;
  result.tolerance = report.simplify_tolerance;
  result.nodes = g.node_counts().total;
  result.arcs = g.arcs.size();
  result.genus = g.genus();
  result.morse_ok = g.morse_ok();
  result.report = report;
  result.exit_code = result.morse_ok ? 0 : 1;

  nlohmann::json json = nlohmann::json::parse(graph_summary_json(g));
  json["seconds"] = seconds;
  json["bytes"] = encoded->bytes.size();
  json["sections"] = sections_json(result.info);
  json["chunks"] = result.info.chunks.size();
  json["contours"] = result.info.contours;
  json["points"] = result.info.points;
  json["points_before_simplification"] = report.points_before_simplification;
  json["simplify_tolerance"] = report.simplify_tolerance;
  json["bits"] = options.bits;
  json["max_error"] = report.max_error;
  json["hausdorff_rel"] = report.hausdorff_rel;
  json["mean_rel"] = report.mean_rel;
  if (report.max_error > 0) {
    json["error_met"] = report.error_met;
    json["intermediate_sections"] = report.sections;
    json["added_levels"] = report.added_levels;
    json["trials"] = report.trials;
  }
  json["direction"] = {g.direction.x, g.direction.y, g.direction.z};
  json["directions_tried"] = report.directions_tried;
  json["draco"] = options.draco;
  json["output"] = output;
  if (mesh->repairs) json["repair"] = repair_json(*mesh->repairs);
  result.json = std::move(json);
  return result;
}

bool is_sketch_file(const std::string& path) {
  if (path.size() >= 4) {
    std::string ext = path.substr(path.size() - 4);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext == ".erg") return true;
  }
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  if (!in.read(magic, 4)) return false;
  return is_sketch(std::string_view(magic, 4));
}

int run_sketch_info(const std::string& path, bool json) {
  auto bytes = read_file(path);
  if (!bytes) return report_error(bytes.status());
  const Stopwatch clock;
  auto sketch = inspect(*bytes, path);
  if (!sketch) return report_error(sketch.status());
  const double seconds = clock.seconds();
  const SketchInfo& s = *sketch;
  const ContainerInfo& info = s.container;
  const std::size_t* counts = s.node_counts;
  const BoundingBox& box = s.original.bounding_box;
  if (json) {
    nlohmann::json j = nlohmann::json::parse(sketch_info_json(s));
    j["file"] = path;
    j["format"] = "erg";
    j["seconds"] = seconds;
    print_json(j);
    return 0;
  }
  const auto row = [](const char* key, const std::string& value) {
    std::printf("  %-22s %s\n", key, value.c_str());
  };
  std::printf("%s (ergc sketch, format version %d, %zu bytes)\n", path.c_str(), info.version,
              info.total_bytes);
  row("encoding", std::to_string(info.bits) + " bits" +
                      (info.draco ? ", points through Draco" : ", range coded"));
  std::string sections;
  for (const SectionSize& sec : info.sections) {
    sections += (sections.empty() ? "" : ", ") + sec.name + " " + std::to_string(sec.bytes);
  }
  row("sections (bytes)", sections);
  row("original vertices", std::to_string(s.original.vertices));
  row("original faces", std::to_string(s.original.faces));
  row("original euler", std::to_string(s.original.euler));
  std::string genus;
  for (std::int32_t g : s.original.genus_per_component) {
    genus += (genus.empty() ? "" : ",") + std::to_string(g);
  }
  row("components", std::to_string(s.original.components()));
  row("genus per component", genus.empty() ? "-" : genus);
  char text[256];
  std::snprintf(text, sizeof text, "[%g %g %g] .. [%g %g %g], diagonal %g", box.min.x, box.min.y,
                box.min.z, box.max.x, box.max.y, box.max.z, box.diagonal());
  row("bounding box", text);
  std::snprintf(text, sizeof text, "%g, %g, %g", s.direction.x, s.direction.y, s.direction.z);
  row("direction", text);
  row("levels", std::to_string(s.levels));
  std::string nodes = std::to_string(s.nodes) + ":";
  for (int t = 0; t < kNodeTypes; ++t) {
    if (counts[t] > 0) {
      nodes += " " + std::to_string(counts[t]) + " " + node_type_name(static_cast<NodeType>(t));
    }
  }
  row("nodes", nodes);
  row("arcs", std::to_string(s.arcs));
  row("contours / points", std::to_string(info.contours) + " / " + std::to_string(info.points));
  if (s.max_error > 0) {
    std::snprintf(text, sizeof text, "%.3f%% of the diagonal (target %g%%; mean %.3f%%)",
                  100 * s.hausdorff_rel, 100 * s.max_error, 100 * s.mean_rel);
    row("decoded distance", text);
  }
  // Each prefix of chunks a budgeted decode (--max-bytes) may read.
  std::string chunks;
  for (const ChunkInfo& c : info.chunks) {
    std::snprintf(text, sizeof text, "%s%zu B", chunks.empty() ? "" : ", ", c.bytes);
    chunks += text;
    if (s.max_error > 0) {
      std::snprintf(text, sizeof text, " %.3f%%", 100 * c.hausdorff_rel);
      chunks += text;
    }
  }
  row("chunks (prefix bytes)", std::to_string(info.chunks.size()) + ": " + chunks);
  return 0;
}

void add_encode_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<EncodeCliOptions>();
  CLI::App* verb = app.add_subcommand("encode", "Shape sketch (.erg) of a closed mesh");
  add_graph_input_options(verb, options->in);
  // Batch mode takes several meshes or directories where the shared options
  // take one MESH.
  verb->remove_option(verb->get_option("MESH"));
  verb->add_option("MESH", options->inputs,
                   "closed orientable manifold mesh; or several, or directories (batch mode)")
      ->required();
  verb->add_option("-o,--output", options->output,
                   "the .erg file to write; in batch mode the output directory (created if "
                   "missing), each output DIR/<relative path>.erg")
      ->required();
  auto* sections = verb->add_option("--sections", options->sections,
                                    "intermediate sections per arc, spread evenly")
                       ->check(CLI::Range(0, 1 << 20));
  auto* tolerance =
      verb->add_option("--tolerance", options->tolerance,
                       "choose intermediate sections where the shape changes by more than T "
                       "(relative to the bounding-box diagonal)")
          ->check(finite_number())
          ->check(CLI::PositiveNumber);
  sections->excludes(tolerance);
  auto* max_error =
      verb->add_option("--max-error", options->max_error,
                       "error-bounded encoding (the default, at 0.02): choose the slicing and "
                       "sections until the decoded surface is within E of the original "
                       "(symmetric Hausdorff distance relative to the bounding-box diagonal)")
          ->check(finite_number())
          ->check(CLI::Range(1e-5, 0.99));
  max_error->excludes(sections)->excludes(tolerance)->excludes(options->in.slices_option);
  max_error->excludes(options->in.levels_option);
  verb->add_flag("--require-error", options->require_error,
                 "exit 4 and write nothing when no sketch within --max-error is found (else "
                 "the closest is written, exit 0, with the achieved distance reported)");
  verb->add_option("--bits", options->bits, "quantization bits (4..24, default 12)")
      ->check(CLI::Range(4, 24));
  verb->add_flag("--draco", options->draco, "store the contour points through Draco");
  verb->add_option("--simplify", options->simplify,
                   "contour simplification tolerance relative to the bounding-box diagonal "
                   "(0: off; default half the level spacing)")
      ->check(finite_number())
      ->check(CLI::NonNegativeNumber);
  verb->add_flag("--json", options->json,
                 "print one JSON object on stdout (batch: one per file, then a summary)");
  verb->add_option("-j,--jobs", options->jobs,
                   "batch: files encoded in parallel (default: all cores)")
      ->check(CLI::Range(1, 4096));
  verb->add_option("--shard", options->shard,
                   "batch: encode only share I of N (0 <= I < N): the inputs whose index in "
                   "the sorted list of relative paths is I modulo N");
  verb->footer(std::string(kBatchHelp));
  verb->callback([options, sections, tolerance, &exit_code] {
    if (options->in.slices_option->count() > 0 || options->in.levels_option->count() > 0 ||
        sections->count() > 0 || tolerance->count() > 0) {
      options->max_error = 0;  // the paper's fixed slicing
    }
    if (is_batch(*options)) {
      exit_code = run_batch_encode(*options);
    } else {
      options->in.input = options->inputs.front();
      exit_code = run_encode(*options);
    }
  });
}

}  // namespace ergc::cli
