#include "cli/decode_command.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/command_support.h"
#include "cli/progress.h"
#include "core/atomic_file.h"
#include "ergc/decode.h"
#include "ergc/embedded_sketch.h"
#include "ergc/files.h"
#include "ergc/mesh_io.h"

namespace ergc::cli {
namespace {

struct DecodeCliOptions {
  std::string input;
  std::string output;
  bool draco = false;
  bool json = false;
  std::optional<double> max_error;
  bool decimate = false;
  std::size_t triangles = 0;
  std::string compress;  // empty: Draco for a .glb
  bool no_normals = false;
  int position_bits = 0;  //!< applies when bits_option is given; else the decode's own
  CLI::Option* compress_option = nullptr;
  CLI::Option* no_normals_option = nullptr;
  CLI::Option* bits_option = nullptr;
  std::size_t max_bytes = 0;  //!< 0: the whole sketch
  bool embed_sketch = false;
  bool sketch_only = false;
  std::vector<CLI::Option*> mesh_options;  //!< those that shape a mesh --sketch-only omits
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

nlohmann::json decode_json(const Decoded& decoded, double seconds) {
  const TopologyReport& r = decoded.topology;
  const OriginalStats& original = decoded.original;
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
          {"topology_ok", decoded.topology_ok},
          {"triangles_before_decimation", decoded.triangles_before_decimation},
          {"decimation_error", decoded.decimation_error},
          {"chunks", decoded.chunks},
          {"chunks_used", decoded.chunks_read},
          {"bytes_used", decoded.bytes_read},
          {"hausdorff_rel", decoded.hausdorff_rel},
          {"mean_rel", decoded.mean_rel},
          {"seconds", seconds}};
}

int run_decode(const DecodeCliOptions& options) {
  const std::string ext = extension_of(options.output);
  if (ext != "glb" && ext != "gltf" && ext != "obj" && ext != "ply" && ext != "off" &&
      ext != "stl") {
    return report_error(usage_error(
        options.output + ": unknown output format (use .glb .gltf .obj .ply .off .stl)"));
  }
  if (options.draco && ext != "glb") {
    return report_error(usage_error(options.output + ": --draco needs a .glb output"));
  }
  if (ext != "glb" &&
      (options.compress_option->count() > 0 || options.no_normals_option->count() > 0 ||
       options.bits_option->count() > 0)) {
    return report_error(usage_error(
        options.output + ": --compress, --no-normals and --position-bits need a .glb output"));
  }
  if (options.embed_sketch && options.sketch_only) {
    return report_error(usage_error("--embed-sketch and --sketch-only exclude each other"));
  }
  if ((options.embed_sketch || options.sketch_only) && ext != "glb") {
    return report_error(usage_error(options.output + ": --" +
                                    (options.sketch_only ? "sketch-only" : "embed-sketch") +
                                    " needs a .glb output"));
  }
  if (options.sketch_only) {
    for (const CLI::Option* option : options.mesh_options) {
      if (option->count() > 0) {
        return report_error(
            usage_error("--sketch-only writes no mesh: " + option->get_name() + " does not apply"));
      }
    }
  }
  const Status same = ergc::refuse_to_overwrite_input(options.input, options.output);
  if (!same.is_ok()) return report_error(same);

  StageProgress progress("decode", !options.json && ProgressBar::stderr_is_terminal());
  progress.stage(std::string("reading ").append(options.input));
  auto bytes = read_file(options.input);
  if (!bytes) return report_error(bytes.status());
  const Stopwatch clock;
  DecodeSettings settings;
  settings.allow_topology_change = true;  // reported below, then refused
  settings.max_error = options.max_error;
  // A glTF is for shipping, so it gets no more triangles than the error the
  // sketch was made for needs; the mesh formats are for analysis and round
  // trips, so they keep the decoded surface unless asked.
  const bool shipped = ext == "glb" || ext == "gltf";
  settings.decimate = options.decimate || (shipped && options.triangles == 0);
  settings.max_triangles = options.triangles;
  settings.max_bytes = options.max_bytes;
  settings.on_stage = [](const std::string& stage) { show_stage(stage); };
  auto decoded = decode(*bytes, options.input, settings);
  if (!decoded) return report_error(decoded.status());
  const double seconds = clock.seconds();
  // What the GLB carries: the sketch that was decoded, so that the file is
  // self-consistent (under --max-bytes, the prefix as a file of its own).
  std::string sketch;
  if (options.embed_sketch || options.sketch_only) {
    std::string sketch_name = options.input;
    if (is_glb(*bytes)) {
      auto embedded = read_embedded_sketch(*bytes, options.input);
      if (!embedded) return report_error(embedded.status());
      *bytes = std::move((*embedded)->bytes);  // decode found it: there is one
      sketch_name += ": embedded sketch";
    }
    auto within = sketch_within_budget(*bytes, sketch_name, options.max_bytes);
    if (!within) return report_error(within.status());
    sketch = std::move(*within);
  }

  if (options.json) {
    nlohmann::json json = decode_json(*decoded, seconds);
    if (!sketch.empty()) json["embedded_sketch_bytes"] = sketch.size();
    print_json(json);
  }
  if (!decoded->topology_ok) {
    // Nothing is written: a surface of the wrong topology is never an output.
    return report_error(
        topology_error(options.input + ": topology not preserved: " + decoded->topology_message));
  }
  WriteSettings write;
  if (ext == "glb") {
    // Draco by default: 45 % fewer bytes than meshopt on decoded sketches,
    // and the compression most importers read (docs/glb.md, "Which
    // compression by default").
    write.compression = options.compress == "meshopt" ? GlbCompression::kMeshopt
                        : options.compress == "none"  ? GlbCompression::kNone
                                                      : GlbCompression::kDraco;
    write.normals = !options.no_normals;
    write.position_bits =
        options.bits_option->count() > 0 ? options.position_bits : decoded->position_bits;
    write.sketch_embedding = options.sketch_only    ? SketchEmbedding::kSketchOnly
                             : options.embed_sketch ? SketchEmbedding::kWithMesh
                                                    : SketchEmbedding::kNone;
    write.sketch = sketch;
  }
  progress.stage(std::string("writing ").append(options.output));
  const Status written = write_mesh(decoded->mesh, options.output, write);
  if (!written.is_ok()) return report_error(written);
  progress.clear();
  if (!options.json) {
    const TopologyReport& r = decoded->topology;
    const DecodeStats& stats = decoded->stats;
    std::printf("surface     %zu vertices, %zu triangles, %zu component%s\n", r.vertices, r.faces,
                r.components.size(), r.components.size() == 1 ? "" : "s");
    if (decoded->triangles_before_decimation != r.faces) {
      std::printf("decimated   from %zu triangles, %.3g %% of the diagonal from them\n",
                  decoded->triangles_before_decimation, 100 * decoded->decimation_error);
    }
    std::printf(
        "patches     %zu tubes; nodes: %zu triangulated, %zu bridged saddles, %zu fan caps, %zu "
        "hubs\n",
        stats.tubes, stats.planar_patches, stats.split_patches, stats.fan_caps, stats.hub_patches);
    std::printf("topology    ok: closed, manifold, oriented; genus %ld, euler %ld = original\n",
                r.genus.value_or(-1), r.euler);
    if (decoded->chunks > 1 || options.max_bytes > 0) {
      std::printf("read        %zu of %zu chunks, the first %zu bytes (stored distance %.3f %%)\n",
                  decoded->chunks_read, decoded->chunks, decoded->bytes_read,
                  100 * decoded->hausdorff_rel);
    }
    std::printf("time        %.3f s\n", seconds);
    if (!sketch.empty()) {
      std::printf("sketch      %zu bytes in the GLB (ERGC_sketch%s)\n", sketch.size(),
                  options.sketch_only ? ", no mesh" : "");
    }
    std::printf("written     %s\n", options.output.c_str());
  }
  return 0;
}

}  // namespace

void add_decode_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<DecodeCliOptions>();
  CLI::App* verb = app.add_subcommand("decode", "Rebuild a closed surface from a .erg sketch");
  verb->add_option("FILE", options->input, ".erg sketch, or a GLB carrying one")->required();
  verb->add_option("-o,--output", options->output, "output mesh: .glb .gltf .obj .ply .off .stl")
      ->required();
  CLI::Option* draco = verb->add_flag("--draco", options->draco, "the same as --compress draco");
  options->compress_option =
      verb->add_option("--compress", options->compress,
                       "GLB buffers: draco (KHR_draco_mesh_compression, the default), meshopt "
                       "(EXT_meshopt_compression) or none")
          ->check(CLI::IsMember({"meshopt", "draco", "none"}));
  draco->excludes(options->compress_option);
  options->no_normals_option =
      verb->add_flag("--no-normals", options->no_normals, "write no vertex normals in the GLB");
  options->bits_option =
      verb->add_option("--position-bits", options->position_bits,
                       "bits per GLB position coordinate, 1-16 (default: what keeps the rounding "
                       "within a tenth of the error the decode allows, 10-16); 0: float")
          ->check(CLI::Range(0, 16));
  CLI::Option* max_error =
      verb->add_option("--max-error", options->max_error,
                       "decimation: extra distance allowed over the decoded surface, relative to "
                       "the diagonal (0: keep every triangle; default: --decimate's for .glb and "
                       ".gltf, 0 for the mesh formats)")
          ->check(finite_number())
          ->check(CLI::Range(0.0, 1.0));
  CLI::Option* decimate = verb->add_flag(
      "--decimate", options->decimate,
      "decimation within half the sketch's error (0.01 for a sketch without one); the default "
      "for .glb and .gltf");
  decimate->excludes(max_error);
  CLI::Option* triangles =
      verb->add_option("--triangles", options->triangles,
                       "decimation: at most N triangles, whatever the distance")
          ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 31));
  max_error->excludes(triangles);
  decimate->excludes(triangles);
  verb->add_option("--max-bytes", options->max_bytes,
                   "decode the longest prefix of whole chunks within the first N bytes")
      ->check(CLI::PositiveNumber);
  verb->add_flag("--embed-sketch", options->embed_sketch,
                 "also store the sketch in the GLB (ERGC_sketch extension)");
  verb->add_flag("--sketch-only", options->sketch_only,
                 "write a GLB holding the sketch alone (ERGC_sketch required, no mesh)");
  options->mesh_options = {draco,
                           options->compress_option,
                           options->no_normals_option,
                           options->bits_option,
                           max_error,
                           decimate,
                           triangles};
  verb->add_flag("--json", options->json, "print one JSON object on stdout");
  verb->callback([options, &exit_code] { exit_code = run_decode(*options); });
}

}  // namespace ergc::cli
