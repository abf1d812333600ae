// ergc::decode and ergc::inspect: container bytes -> Sketch -> surface or counts.
#include "ergc/decode.h"

#include <utility>

#include "api/decode_decimation.h"
#include "container/container.h"
#include "core/sketch_validation.h"
#include "decoder/reconstruction.h"
#include "ergc/sketch_info.h"

namespace ergc {

Expected<Decoded> decode(std::string_view bytes, const std::string& name,
                         const DecodeSettings& settings) {
  const auto stage = [&settings](const char* step) {
    if (settings.on_stage) settings.on_stage(step);
  };
  stage("reading the sketch");
  ContainerInfo info;
  auto sketch = container::decode_sketch(bytes, name, &info, settings.max_bytes);
  if (!sketch) return sketch.status();
  stage("rebuilding the surface");
  Decoded decoded;
  auto mesh = decoder::reconstruct_surface(*sketch, settings, &decoded.stats);
  if (!mesh) return mesh.status().with_context(name);
  auto decimated = api::decimate_decoded(std::move(*mesh), *sketch, name, settings);
  if (!decimated) return decimated.status();
  mesh = std::move(decimated->mesh);
  decoded.triangles_before_decimation = decimated->triangles_before;
  decoded.decimation_error = decimated->error_rel;
  stage("checking its topology");
  decoder::TopologyCheck check = decoder::check_topology(*mesh, sketch->original);
  if (!check.ok && !settings.allow_topology_change) {
    return topology_error(name + ": topology not preserved: " + check.message);
  }
  decoded.mesh = std::move(*mesh);
  decoded.topology = std::move(check.report);
  decoded.original = std::move(sketch->original);
  decoded.topology_ok = check.ok;
  decoded.topology_message = std::move(check.message);
  decoded.chunks = info.chunks.size();
  decoded.chunks_read = info.chunks_read;
  decoded.bytes_read = info.bytes_read;
  decoded.hausdorff_rel = sketch->error.hausdorff_rel;
  decoded.mean_rel = sketch->error.mean_rel;
  return decoded;
}

long SketchInfo::loops() const {
  return static_cast<long>(arcs) - static_cast<long>(nodes) +
         static_cast<long>(original.components());
}

bool is_sketch(std::string_view bytes) { return container::has_erg_magic(bytes); }

Expected<SketchInfo> inspect(std::string_view bytes, const std::string& name) {
  SketchInfo info;
  auto sketch = container::decode_sketch(bytes, name, &info.container);
  if (!sketch) return sketch.status();
  // The checks decode makes before it builds anything: a file one refuses,
  // the other refuses too.
  if (Status valid = validate_sketch(*sketch); !valid.is_ok()) return valid.with_context(name);
  info.original = sketch->original;
  info.direction = sketch->direction;
  info.levels = sketch->levels.size();
  for (const SketchNode& n : sketch->nodes) ++info.node_counts[static_cast<int>(n.type)];
  info.nodes = sketch->nodes.size();
  info.arcs = sketch->arcs.size();
  info.max_error = sketch->error.max_error;
  info.hausdorff_rel = sketch->error.hausdorff_rel;
  info.mean_rel = sketch->error.mean_rel;
  return info;
}

}  // namespace ergc
