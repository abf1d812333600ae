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
#include "core/sketch_validation.h"
#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "formats/atomic_file.h"
#include "formats/erg_codec.h"
#include "formats/graph_export.h"
#include "formats/mesh_io.h"

namespace ergc::cli {
namespace {

const char* node_type_name(SketchNodeType type) {
  switch (type) {
    case SketchNodeType::kMinimum:
      return "min";
    case SketchNodeType::kMaximum:
      return "max";
    case SketchNodeType::kSaddle:
      return "saddle";
    case SketchNodeType::kDegenerate:
      return "degenerate";
    case SketchNodeType::kHandleLike:
      return "handle_like";
    default:
      return "macro";
  }
}

nlohmann::json sections_json(const formats::SketchFileInfo& info) {
  nlohmann::json sections = nlohmann::json::object();
  for (const formats::SectionSize& s : info.sections) sections[s.name] = s.bytes;
  return sections;
}

void print_encode_text(const EncodeResult& r) {
  std::printf("sketch      %zu bytes: ", r.bytes);
  const char* sep = "";
  for (const formats::SectionSize& s : r.info.sections) {
    std::printf("%s%s %zu", sep, s.name.c_str(), s.bytes);
    sep = ", ";
  }
  std::printf("\ncontours    %zu with %zu points (%zu before simplifying within %g)\n",
              r.info.contours, r.info.points, r.points_before, r.tolerance);
  std::printf("graph       %zu nodes, %zu arcs, genus %ld, invariants %s\n", r.nodes, r.arcs,
              r.genus, r.morse_ok ? "ok" : "VIOLATED");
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
  auto run = run_graph_pipeline(in, output, quiet, false);
  if (!run) return fail(run.status());
  const Stopwatch& clock = (*run)->clock;
  const erg::ReebGraph* graph = &(*run)->graph;
  const erg::PreparedMesh* prepared = &(*run)->prepared;

  show_stage("choosing, simplifying and coding the sections");
  encoder::EncodeOptions encode_options;
  encode_options.sections.sections_per_arc = options.sections;
  encode_options.sections.tolerance = options.tolerance;
  encode_options.bits = options.bits;
  encode_options.simplify = options.simplify;
  encoder::EncodeReport report;
  const Sketch sketch = encoder::encode_graph(*graph, prepared->topology, encode_options, &report);
  formats::CodecOptions codec;
  codec.bits = options.bits;
  codec.draco = options.draco;
  auto bytes = formats::encode_sketch(sketch, codec, &result.info);
  if (!bytes) return fail(bytes.status().with_context(output));
  const double seconds = clock.seconds();

  // The batch's interrupt check: once a signal has arrived, abandon the file
  // rather than start writing it.
  if (begin_write && !begin_write()) {
    result.abandoned = true;
    return fail(internal_error(input + ": abandoned (interrupted)"));
  }
  show_stage(std::string("writing ").append(output));
  const Status written = formats::write_file_atomically(output, *bytes);
  if (end_write) end_write();
  if (!written.is_ok()) return fail(written);

  result.seconds = seconds;
  result.bytes = bytes->size();
  result.triangles = sketch.original.faces;
  result.points_before = report.simplification.points_before;
  result.tolerance = report.tolerance;
  const erg::NodeCounts n = graph->node_counts();
  result.nodes = n.total;
  result.arcs = graph->arcs.size();
  result.genus = graph->genus();
  result.morse_ok = graph->morse_ok();
  result.exit_code = result.morse_ok ? 0 : 1;

  nlohmann::json json = formats::graph_summary(*graph);
  json["seconds"] = seconds;
  json["bytes"] = bytes->size();
  json["sections"] = sections_json(result.info);
  json["contours"] = result.info.contours;
  json["points"] = result.info.points;
  json["points_before_simplification"] = report.simplification.points_before;
  json["simplify_tolerance"] = report.tolerance;
  json["bits"] = options.bits;
  json["draco"] = options.draco;
  json["output"] = output;
  if ((*run)->repairs) json["repair"] = repair_json(*(*run)->repairs);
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
  return formats::has_erg_magic(std::string_view(magic, 4));
}

int run_sketch_info(const std::string& path, bool json) {
  formats::SketchFileInfo info;
  const Stopwatch clock;
  auto sketch = formats::read_sketch(path, &info);
  if (!sketch) return report_error(sketch.status());
  // The checks decode makes before it builds anything: a file one verb
  // refuses, the other refuses too.
  if (Status valid = validate_sketch(*sketch); !valid.is_ok()) {
    return report_error(valid.with_context(path));
  }
  const double seconds = clock.seconds();
  const Sketch& s = *sketch;
  std::size_t counts[6] = {};
  for (const SketchNode& n : s.nodes) ++counts[static_cast<int>(n.type)];
  const BoundingBox& box = s.original.bounding_box;
  if (json) {
    nlohmann::json j;
    j["file"] = path;
    j["format"] = "erg";
    j["version"] = info.version;
    j["bytes"] = info.total_bytes;
    j["bits"] = info.options.bits;
    j["draco"] = info.options.draco;
    j["sections"] = sections_json(info);
    j["original"] = {{"vertices", s.original.vertices},
                     {"faces", s.original.faces},
                     {"euler", s.original.euler},
                     {"components", s.original.components()},
                     {"genus", s.original.genus()},
                     {"genus_per_component", s.original.genus_per_component},
                     {"bbox_min", {box.min.x, box.min.y, box.min.z}},
                     {"bbox_max", {box.max.x, box.max.y, box.max.z}}};
    j["direction"] = {s.direction.x, s.direction.y, s.direction.z};
    j["levels"] = s.levels.size();
    j["nodes"] = {{"total", s.nodes.size()}, {"min", counts[0]},        {"max", counts[1]},
                  {"saddle", counts[2]},     {"degenerate", counts[3]}, {"handle_like", counts[4]},
                  {"macro", counts[5]}};
    j["arcs"] = s.arcs.size();
    j["loops"] = static_cast<long>(s.arcs.size()) - static_cast<long>(s.nodes.size()) +
                 static_cast<long>(s.original.components());
    j["contours"] = info.contours;
    j["points"] = info.points;
    j["genus"] = s.original.genus();
    j["euler"] = s.original.euler;
    j["components"] = s.original.components();
    j["seconds"] = seconds;
    print_json(j);
    return 0;
  }
  const auto row = [](const char* key, const std::string& value) {
    std::printf("  %-22s %s\n", key, value.c_str());
  };
  std::printf("%s (ergc sketch, format version %d, %zu bytes)\n", path.c_str(), info.version,
              info.total_bytes);
  row("encoding", std::to_string(info.options.bits) + " bits" +
                      (info.options.draco ? ", points through Draco" : ", range coded"));
  std::string sections;
  for (const formats::SectionSize& sec : info.sections) {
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
  row("levels", std::to_string(s.levels.size()));
  std::string nodes = std::to_string(s.nodes.size()) + ":";
  for (int t = 0; t < 6; ++t) {
    if (counts[t] > 0) {
      nodes +=
          " " + std::to_string(counts[t]) + " " + node_type_name(static_cast<SketchNodeType>(t));
    }
  }
  row("nodes", nodes);
  row("arcs", std::to_string(s.arcs.size()));
  row("contours / points", std::to_string(info.contours) + " / " + std::to_string(info.points));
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
  verb->callback([options, &exit_code] {
    if (is_batch(*options)) {
      exit_code = run_batch_encode(*options);
    } else {
      options->in.input = options->inputs.front();
      exit_code = run_encode(*options);
    }
  });
}

}  // namespace ergc::cli
