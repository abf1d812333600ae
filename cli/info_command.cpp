#include "cli/info_command.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/command_support.h"
#include "cli/encode_command.h"
#include "cli/progress.h"
#include "ergc/embedded_sketch.h"
#include "ergc/files.h"
#include "ergc/mesh_io.h"
#include "ergc/sketch_info.h"

namespace ergc::cli {
namespace {

struct InfoOptions {
  std::string input;
  bool json = false;
};

std::string yes_no(bool value) { return value ? "yes" : "no"; }

void print_table(const std::string& path, const ergc::MeshReadInfo& read, const TopologyReport& r) {
  std::ostringstream genus;
  if (r.components.size() > 1) {
    const char* sep = "";
    for (const ComponentTopology& c : r.components) {
      genus << sep << (c.genus ? std::to_string(*c.genus) : "-");
      sep = ",";
    }
  } else {
    genus << (r.genus ? std::to_string(*r.genus) : "-");
  }
  const auto row = [](const char* key, const std::string& value) {
    std::printf("  %-22s %s\n", key, value.c_str());
  };
  std::printf("%s (%s%s)\n", path.c_str(), read.format.c_str(), read.compressed ? ", gzip" : "");
  row("vertices", std::to_string(r.vertices) +
                      (r.unreferenced_vertices
                           ? " (" + std::to_string(r.unreferenced_vertices) + " unreferenced)"
                           : ""));
  row("faces",
      std::to_string(r.faces) + (read.triangulated_polygons
                                     ? " (from " + std::to_string(read.polygons) + " polygons)"
                                     : ""));
  row("edges", std::to_string(r.edges));
  row("components", std::to_string(r.components.size()));
  row("boundary edges/loops",
      std::to_string(r.boundary_edges) + " / " + std::to_string(r.boundary_loops));
  row("non-manifold e/v",
      std::to_string(r.nonmanifold_edges) + " / " + std::to_string(r.nonmanifold_vertices));
  row("degenerate faces", std::to_string(r.degenerate_faces));
  row("closed manifold", yes_no(r.closed));
  row("orientable", yes_no(r.orientable));
  row("consistently oriented",
      yes_no(r.consistently_oriented) +
          (r.inconsistent_edges ? " (" + std::to_string(r.inconsistent_edges) + " edges disagree)"
                                : ""));
  row("euler characteristic", std::to_string(r.euler));
  row(r.components.size() > 1 ? "genus per component" : "genus", genus.str());
  if (!r.bounding_box.empty()) {
    char box[256];
    std::snprintf(box, sizeof box, "[%g %g %g] .. [%g %g %g], diagonal %g", r.bounding_box.min.x,
                  r.bounding_box.min.y, r.bounding_box.min.z, r.bounding_box.max.x,
                  r.bounding_box.max.y, r.bounding_box.max.z, r.bounding_box.diagonal());
    row("bounding box", box);
  }
}

bool has_glb_extension(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".glb";
}

// The `sketch` object of a GLB's report: what `ergc info X.erg --json`
// prints of the sketch, plus what the extension states.
nlohmann::json embedded_sketch_json(const EmbeddedSketch& embedded, const SketchInfo& info) {
  nlohmann::json json = nlohmann::json::parse(sketch_info_json(info));
  json["format_version"] = info.container.version;
  json["original_genus"] = embedded.original_genus;
  json["original_components"] = embedded.original_components;
  json["sketch_only"] = embedded.sketch_only;
  return json;
}

void print_embedded_sketch(const EmbeddedSketch& embedded, const SketchInfo& info) {
  std::printf("  %-22s %zu bytes (ERGC_sketch%s), format version %d, %zu chunk%s\n",
              "embedded sketch", embedded.bytes.size(), embedded.sketch_only ? ", no mesh" : "",
              info.container.version, info.container.chunks.size(),
              info.container.chunks.size() == 1 ? "" : "s");
  std::printf("  %-22s genus %ld in %zu component%s, %zu nodes, %zu arcs\n", "sketch of",
              embedded.original_genus, embedded.original_components,
              embedded.original_components == 1 ? "" : "s", info.nodes, info.arcs);
  if (info.max_error > 0) {
    std::printf("  %-22s %.3f%% of the diagonal (target %g%%)\n", "sketch distance",
                100 * info.hausdorff_rel, 100 * info.max_error);
  }
}

int run_info(const InfoOptions& options) {
  if (is_sketch_file(options.input)) return run_sketch_info(options.input, options.json);
  StageProgress progress("info", !options.json && ProgressBar::stderr_is_terminal());
  progress.stage(std::string("reading ").append(options.input));
  ergc::MeshReadInfo read;
  std::optional<EmbeddedSketch> embedded;
  std::optional<SketchInfo> sketch;
  double sketch_seconds = 0;
  Expected<Mesh> mesh = Status(StatusCode::kInternal, "not read");
  if (has_glb_extension(options.input)) {
    auto bytes = read_file(options.input);
    if (!bytes) return report_error(bytes.status());
    auto carried = read_embedded_sketch(*bytes, options.input);
    if (!carried) return report_error(carried.status());
    embedded = std::move(*carried);
    if (embedded) {
      const Stopwatch clock;
      auto inspected = inspect(embedded->bytes, options.input + ": embedded sketch");
      if (!inspected) return report_error(inspected.status());
      sketch = std::move(*inspected);
      sketch_seconds = clock.seconds();
    }
    if (!embedded || !embedded->sketch_only) {
      mesh = ergc::read_mesh_from_memory(*bytes, options.input, &read);
    }
  } else {
    mesh = ergc::read_mesh(options.input, &read);
  }
  if (embedded && embedded->sketch_only) {
    progress.clear();
    if (options.json) {
      print_json({{"file", options.input},
                  {"format", "GLB"},
                  {"sketch", embedded_sketch_json(*embedded, *sketch)},
                  {"seconds", sketch_seconds}});
    } else {
      std::printf("%s (GLB holding a shape sketch only)\n", options.input.c_str());
      print_embedded_sketch(*embedded, *sketch);
    }
    return 0;
  }
  if (!mesh) return report_error(mesh.status());
  const Stopwatch clock;
  progress.stage("measuring");
  const TopologyReport report = topology(*mesh);
  const double seconds = clock.seconds();
  progress.clear();
  if (options.json) {
    nlohmann::json json = nlohmann::json::parse(topology_json(report));
    json["file"] = options.input;
    json["format"] = read.format;
    json["polygons"] = read.polygons;
    json["triangulated_polygons"] = read.triangulated_polygons;
    json["seconds"] = seconds;
    if (embedded) json["sketch"] = embedded_sketch_json(*embedded, *sketch);
    print_json(json);
  } else {
    print_table(options.input, read, report);
    if (embedded) print_embedded_sketch(*embedded, *sketch);
  }
  return 0;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* verb = app.add_subcommand("info", "Topology report of a mesh");
  verb->add_option("MESH", options->input,
                   "OBJ, OFF, PLY, STL, glTF or GLB file (optionally .gz), or a .erg sketch")
      ->required();
  verb->add_flag("--json", options->json, "Print one JSON object on stdout");
  verb->callback([options, &exit_code] { exit_code = run_info(*options); });
}

}  // namespace ergc::cli
