// ergc::encode: mesh -> ERG -> Sketch -> container bytes.
#include "ergc/encode.h"

#include <cmath>
#include <string>

#include "api/graph_pipeline.h"
#include "container/container.h"
#include "container/format_bounds.h"
#include "encoder/sketch_encoder.h"

namespace ergc {
namespace {

Status check_settings(const EncodeSettings& s) {
  if (s.bits < container::kMinBits || s.bits > container::kMaxBits) {
    return usage_error("quantization bits must be between " + std::to_string(container::kMinBits) +
                       " and " + std::to_string(container::kMaxBits) + ", not " +
                       std::to_string(s.bits));
  }
  if (s.sections.sections_per_arc < 0) {
    return usage_error("the number of sections per arc must not be negative");
  }
  if (!(std::isfinite(s.sections.tolerance) && s.sections.tolerance >= 0)) {
    return usage_error("the section tolerance must be a finite number >= 0");
  }
  if (!std::isfinite(s.simplify)) {
    return usage_error("the simplification tolerance must be finite");
  }
  if (!(std::isfinite(s.grid_fraction) && s.grid_fraction >= 0)) {
    return usage_error("the grid fraction must be a finite number >= 0");
  }
  return Status::ok();
}

}  // namespace

Expected<Encoded> encode(const Mesh& mesh, const EncodeSettings& settings) {
  ERGC_RETURN_IF_ERROR(check_settings(settings));
  auto run = api::run_graph(mesh, settings.graph, false);
  if (!run) return run.status();
  if (settings.graph.on_stage)
    settings.graph.on_stage("choosing, simplifying and coding the sections");
  encoder::SketchReport sketch_report;
  const Sketch sketch =
      encoder::encode_graph(run->graph, run->prepared.topology, settings, &sketch_report);
  Encoded encoded;
  auto bytes = container::encode_sketch(sketch, settings.draco, &encoded.report.container);
  if (!bytes) return bytes.status();
  encoded.bytes = std::move(*bytes);
  encoded.graph = std::move(run->graph);
  encoded.report.points_before_simplification = sketch_report.simplification.points_before;
  encoded.report.simplify_tolerance = sketch_report.tolerance;
  return encoded;
}

}  // namespace ergc
