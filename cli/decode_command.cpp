#include "cli/decode_command.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <memory>

#include "cli/command_support.h"
#include "decoder/reconstruction.h"
#include "formats/atomic_file.h"
#include "formats/draco_glb.h"
#include "formats/erg_codec.h"
#include "formats/gltf_io.h"
#include "formats/mesh_io.h"

namespace ergc::cli {
namespace {

struct DecodeOptions {
  std::string input;
  std::string output;
  bool draco = false;
  bool json = false;
};

std::string extension_of(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

Status write_output(const Mesh& mesh, const std::string& path, bool draco) {
  const std::string ext = extension_of(path);
  if (ext == "glb" && draco) {
    auto bytes = formats::write_draco_glb(mesh);
    if (!bytes) return bytes.status();
    return formats::write_file_atomically(path, *bytes);
  }
  if (ext == "gltf") {
    auto text = formats::write_gltf_embedded(mesh);
    if (!text) return text.status();
    return formats::write_file_atomically(path, *text);
  }
  return formats::write_mesh(mesh, path);
}

nlohmann::json decode_json(const decoder::TopologyCheck& check, const OriginalStats& original,
                           double seconds) {
  const TopologyReport& r = check.report;
  nlohmann::json genus_per_component = nlohmann::json::array();
  for (const ComponentTopology& c : r.components)
    genus_per_component.push_back(c.genus.value_or(-1));
  return {{"vertices", r.vertices},
          {"faces", r.faces},
          {"closed", r.closed},
          {"manifold", r.manifold},
          {"consistently_oriented", r.consistently_oriented},
          {"euler", r.euler},
          {"genus", r.genus ? nlohmann::json(*r.genus) : nlohmann::json(nullptr)},
          {"components", r.components.size()},
          {"genus_per_component", genus_per_component},
          {"original_genus", original.genus()},
          {"original_components", original.components()},
          {"original_genus_per_component", original.genus_per_component},
          {"topology_ok", check.ok},
          {"seconds", seconds}};
}

int run_decode(const DecodeOptions& options) {
  const std::string ext = extension_of(options.output);
  if (ext != "glb" && ext != "gltf" && ext != "obj" && ext != "ply" && ext != "off" &&
      ext != "stl") {
    return report_error(usage_error(
        options.output + ": unknown output format (use .glb .gltf .obj .ply .off .stl)"));
  }
  if (options.draco && ext != "glb") {
    return report_error(usage_error(options.output + ": --draco needs a .glb output"));
  }
  const Status same = formats::refuse_to_overwrite_input(options.input, options.output);
  if (!same.is_ok()) return report_error(same);

  auto sketch = formats::read_sketch(options.input);
  if (!sketch) return report_error(sketch.status());
  const Stopwatch clock;
  decoder::DecodeStats stats;
  auto mesh = decoder::reconstruct_surface(*sketch, {}, &stats);
  if (!mesh) return report_error(mesh.status().with_context(options.input));
  const decoder::TopologyCheck check = decoder::check_topology(*mesh, sketch->original);
  const double seconds = clock.seconds();

  if (options.json) print_json(decode_json(check, sketch->original, seconds));
  if (!check.ok) {
    // Nothing is written: a surface of the wrong topology is never an output.
    return report_error(
        topology_error(options.input + ": topology not preserved: " + check.message));
  }
  const Status written = write_output(*mesh, options.output, options.draco);
  if (!written.is_ok()) return report_error(written);
  if (!options.json) {
    const TopologyReport& r = check.report;
    std::printf("surface     %zu vertices, %zu triangles, %zu component%s\n", r.vertices, r.faces,
                r.components.size(), r.components.size() == 1 ? "" : "s");
    std::printf(
        "patches     %zu tubes; nodes: %zu triangulated, %zu bridged saddles, %zu fan caps, %zu "
        "hubs\n",
        stats.tubes, stats.planar_patches, stats.split_patches, stats.fan_caps, stats.hub_patches);
    std::printf("topology    ok: closed, manifold, oriented; genus %ld, euler %ld = original\n",
                r.genus.value_or(-1), r.euler);
    std::printf("time        %.3f s\n", seconds);
    std::printf("written     %s\n", options.output.c_str());
  }
  return 0;
}

}  // namespace

void add_decode_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<DecodeOptions>();
  CLI::App* verb = app.add_subcommand("decode", "Rebuild a closed surface from a .erg sketch");
  verb->add_option("FILE", options->input, ".erg sketch")->required();
  verb->add_option("-o,--output", options->output, "output mesh: .glb .gltf .obj .ply .off .stl")
      ->required();
  verb->add_flag("--draco", options->draco, "compress the GLB with KHR_draco_mesh_compression");
  verb->add_flag("--json", options->json, "print one JSON object on stdout");
  verb->callback([options, &exit_code] { exit_code = run_decode(*options); });
}

}  // namespace ergc::cli
