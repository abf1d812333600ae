#include "cli/encode_command.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>

#include "cli/command_support.h"
#include "cli/graph_input.h"
#include "cli/repair_command.h"
#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "formats/atomic_file.h"
#include "formats/erg_codec.h"
#include "formats/graph_export.h"
#include "formats/mesh_io.h"

namespace ergc::cli {
namespace {

struct EncodeCliOptions {
  GraphInputOptions in;
  std::string output;
  int sections = 0;
  double tolerance = 0;
  int bits = 12;
  bool draco = false;
  double simplify = -1;
  bool json = false;
};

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

int run_encode(const EncodeCliOptions& options) {
  auto run = run_graph_pipeline(options.in, options.output, options.json, false);
  if (!run) return report_error(run.status());
  const Stopwatch& clock = (*run)->clock;
  const erg::ReebGraph* graph = &(*run)->graph;
  const erg::PreparedMesh* prepared = &(*run)->prepared;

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
  formats::SketchFileInfo info;
  auto bytes = formats::encode_sketch(sketch, codec, &info);
  if (!bytes) return report_error(bytes.status().with_context(options.output));
  const double seconds = clock.seconds();

  const Status written = formats::write_file_atomically(options.output, *bytes);
  if (!written.is_ok()) return report_error(written);

  if (options.json) {
    nlohmann::json json = formats::graph_summary(*graph);
    json["seconds"] = seconds;
    json["bytes"] = bytes->size();
    json["sections"] = sections_json(info);
    json["contours"] = info.contours;
    json["points"] = info.points;
    json["points_before_simplification"] = report.simplification.points_before;
    json["simplify_tolerance"] = report.tolerance;
    json["bits"] = options.bits;
    json["draco"] = options.draco;
    json["output"] = options.output;
    if ((*run)->repairs) json["repair"] = repair_json(*(*run)->repairs);
    print_json(json);
  } else {
    std::printf("sketch      %zu bytes: ", bytes->size());
    const char* sep = "";
    for (const formats::SectionSize& s : info.sections) {
      std::printf("%s%s %zu", sep, s.name.c_str(), s.bytes);
      sep = ", ";
    }
    std::printf("\ncontours    %zu with %zu points (%zu before simplifying within %g)\n",
                info.contours, info.points, report.simplification.points_before, report.tolerance);
    const erg::NodeCounts n = graph->node_counts();
    std::printf("graph       %zu nodes, %zu arcs, genus %ld, invariants %s\n", n.total,
                graph->arcs.size(), graph->genus(), graph->morse_ok() ? "ok" : "VIOLATED");
    std::printf("time        %.3f s\n", seconds);
    std::printf("written     %s\n", options.output.c_str());
  }
  return graph->morse_ok() ? 0 : 1;
}

}  // namespace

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
  verb->add_option("-o,--output", options->output, "the .erg file to write")->required();
  auto* sections = verb->add_option("--sections", options->sections,
                                    "intermediate sections per arc, spread evenly")
                       ->check(CLI::Range(0, 1 << 20));
  auto* tolerance =
      verb->add_option("--tolerance", options->tolerance,
                       "choose intermediate sections where the shape changes by more than T "
                       "(relative to the bounding-box diagonal)")
          ->check(CLI::PositiveNumber);
  sections->excludes(tolerance);
  verb->add_option("--bits", options->bits, "quantization bits (4..24, default 12)")
      ->check(CLI::Range(4, 24));
  verb->add_flag("--draco", options->draco, "store the contour points through Draco");
  verb->add_option("--simplify", options->simplify,
                   "contour simplification tolerance relative to the bounding-box diagonal "
                   "(0: off; default half the level spacing)")
      ->check(CLI::NonNegativeNumber);
  verb->add_flag("--json", options->json, "print one JSON object on stdout");
  verb->callback([options, &exit_code] { exit_code = run_encode(*options); });
}

}  // namespace ergc::cli
