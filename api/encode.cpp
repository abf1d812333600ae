// ergc::encode: mesh -> ERG -> Sketch -> container bytes.
#include "ergc/encode.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "api/graph_pipeline.h"
#include "compare/mesh_distance.h"
#include "container/chunks.h"
#include "container/container.h"
#include "container/format_bounds.h"
#include "decoder/reconstruction.h"
#include "encoder/direction_choice.h"
#include "encoder/error_bounded.h"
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
  if (!(std::isfinite(s.max_error) &&
        (s.max_error == 0 || (s.max_error >= 1e-5 && s.max_error < 1)))) {
    return usage_error("the error bound must be 0 (off) or a number in [1e-5, 1)");
  }
  if (s.max_error > 0 && !s.graph.levels.empty()) {
    return usage_error("an error bound chooses the levels itself: give no explicit levels");
  }
  return Status::ok();
}

// The loop's meter: a sample of the mesh, so that each candidate costs
// little; a candidate it finds within the target is measured again with
// ergc::compare's meter itself (mesh_distance: every vertex and 100,000 area
// samples of both) before the loop may take it, so that `ergc compare` of
// the original and the decoded sketch reports exactly what the sketch says.
constexpr std::size_t kLoopAreaSamples = 10000;
constexpr std::size_t kLoopVertexSamples = 10000;
constexpr std::size_t kReportSamples = 100000;
// Far points are collected from this fraction of the target, so that a
// candidate the full sampling rejects still says where it is far.
constexpr double kFarFraction = 0.9;
// Contours are simplified within this fraction of the target.
constexpr double kSimplifyFraction = 0.5;

// A refinement chunk costs about 10 bytes besides its contours: its section
// framing (length and CRC), two counts, a flush and its prefix's distances
// in the header. A round of the loop whose chunk is smaller than this joins
// the next round's (the last the one before), so that the framing stays
// within about a fifth of what it frames.
constexpr std::size_t kMinChunkBytes = 48;

//! `sketch` (chunk tags from the loop, one per round) with every chunk of
//! fewer than kMinChunkBytes merged into a neighbour, and its bytes.
Expected<std::string> merge_small_chunks(Sketch* sketch, bool draco) {
  for (;;) {
    ContainerInfo info;
    auto bytes = container::encode_sketch(*sketch, draco, &info);
    if (!bytes) return bytes.status();
    const std::vector<ChunkInfo>& chunks = info.chunks;
    std::size_t small = 0;  // the first small refinement chunk, 0 for none
    for (std::size_t k = 1; k < chunks.size() && small == 0; ++k) {
      if (chunks[k].bytes - chunks[k - 1].bytes < kMinChunkBytes) small = k;
    }
    if (small == 0) return bytes;
    // Chunk `small` and the next become one (the last: it and the one before).
    const std::size_t into = small + 1 < chunks.size() ? small : small - 1;
    for (SketchContour& c : sketch->contours) {
      if (c.chunk > into) --c.chunk;
    }
  }
}

//! The distances of every prefix of the chunks of `sketch` but the whole,
//! each decoded as a reader decodes it (the file read within a budget at the
//! prefix's end) and measured with ergc::compare's meter. A prefix that does
//! not decode to the original's topology is not offered: its last chunk
//! joins the next one (the whole sketch always decodes: the loop chose it).
//! `sketch` must have no error record yet; `max_error` is the target the
//! file will record, which the decode's ring spacing follows.
Expected<std::vector<PrefixError>> measure_prefixes(const mesh_compare::ReferenceDistance& original,
                                                    bool draco, double max_error, Sketch* sketch) {
  std::vector<PrefixError> errors;
  const double diagonal = sketch->original.bounding_box.diagonal();
  for (std::size_t k = 0; k + 1 < container::chunk_count(*sketch);) {
    ContainerInfo info;
    auto bytes = container::encode_sketch(*sketch, draco, &info);
    if (!bytes) return bytes.status();
    auto prefix = container::decode_sketch(*bytes, "sketch", nullptr, info.chunks[k].bytes);
    if (!prefix) return prefix.status();
    prefix->error.max_error = max_error;  // as in the file (the ring spacing follows it)
    auto mesh = decoder::decode_surface(*prefix);
    if (!mesh) {
      for (SketchContour& c : sketch->contours) {
        if (c.chunk > k) --c.chunk;
      }
      continue;
    }
    auto distance = original.measure(*mesh);
    if (!distance) return distance.status();
    errors.push_back({distance->hausdorff / diagonal, distance->mean / diagonal});
    ++k;
  }
  return errors;
}

//! `original` is the mesh as the caller gave it, so that the distances are
//! those ergc::compare measures on it (prepare_mesh may flip triangles).
Expected<Encoded> encode_within_error(const Mesh& original, api::GraphRun run,
                                      const EncodeSettings& settings) {
  const TopologyReport& topology = run.prepared.topology;
  const double diagonal = topology.bounding_box.diagonal();
  const double target = settings.max_error * diagonal;
  // The full checks give what mesh_distance(original, ...) gives, without
  // rebuilding the original's tree and samples for each (a 100k-triangle
  // original: a third of each check); the loop's meter shares that tree.
  auto full_meter = mesh_compare::ReferenceDistance::build(original, kReportSamples);
  if (!full_meter) return full_meter.status();
  auto meter =
      mesh_compare::ReferenceMeter::build(*full_meter, kLoopAreaSamples, kLoopVertexSamples);
  if (!meter) return meter.status();
  auto direction = api::unit_direction(settings.graph.direction);
  if (!direction) return direction.status();
  GraphSettings graph_settings = settings.graph;
  graph_settings.direction = *direction;
  graph_settings.on_stage = {};

  const int first = encoder::slice_ladder().front();
  bool first_taken = false;  // run.graph, built at the first slice count, is handed over once
  const encoder::GraphAtSlices graph_at =
      [&](int slices, const std::vector<double>& levels) -> Expected<ReebGraph> {
    if (slices == first && levels.empty() && !first_taken) {
      first_taken = true;
      return std::move(run.graph);
    }
    graph_settings.slices = slices;
    graph_settings.levels = levels;
    return erg::build_erg(run.prepared, graph_settings);
  };
  // Candidates are decoded by format 5's ring rule (rings split where
  // longer than the target) unless a run of the loop on it missed the
  // target: then the loop runs again on format 4's finer rule.
  bool split_rings_at_target = true;
  const encoder::SketchMeter measure = [&](const Sketch& sketch, bool decode,
                                           double far_from) -> Expected<encoder::SketchTrial> {
    encoder::SketchTrial trial;
    // Measured in the chunks the file will have.
    Sketch chunked = sketch;
    auto bytes = merge_small_chunks(&chunked, settings.draco);
    if (!bytes) return bytes.status();
    trial.bytes = bytes->size();
    if (!decode) return trial;
    auto stored = container::decode_sketch(*bytes, "sketch");
    if (!stored) return stored.status();
    // Decoded as the file will be, which records the target and the ring rule.
    stored->error.max_error = settings.max_error;
    stored->split_rings_at_target = split_rings_at_target;
    auto mesh = decoder::decode_surface(*stored);
    if (!mesh) return trial;  // decoded stays false
    trial.decoded = true;
    auto m = meter->measure(*mesh, kFarFraction * far_from);
    if (!m) return m.status();
    trial.hausdorff = m->hausdorff();  // exact when above kFarFraction of the target
    if (trial.hausdorff <= far_from) {
      auto full = full_meter->measure(*mesh);
      if (!full) return full.status();
      trial.hausdorff = full->hausdorff;
      trial.mean = full->mean;
    }
    for (const mesh_compare::FarSample& f : m->far) trial.far.push_back({f.point, f.distance});
    return trial;
  };
  if (settings.graph.on_stage) settings.graph.on_stage("choosing the slicing and the sections");
  auto bounded =
      encoder::encode_within(target, kSimplifyFraction, topology, settings, graph_at, measure);
  if (!bounded) return bounded.status();
  if (!bounded->met) {
    // Splitting the rings more finely gives the tiling more to work with:
    // on turbine, 1.38 % where the coarse rule could not get under 2.49 %.
    // The closer of the two runs is kept, and its rule written (format 4).
    split_rings_at_target = false;
    auto fine =
        encoder::encode_within(target, kSimplifyFraction, topology, settings, graph_at, measure);
    if (!fine) return fine.status();
    if (fine->met || fine->trial.hausdorff < bounded->trial.hausdorff) {
      fine->trials += bounded->trials;
      bounded = std::move(fine);
    } else {
      bounded->trials += fine->trials;
      split_rings_at_target = true;
    }
  }
  bounded->sketch.split_rings_at_target = split_rings_at_target;

  if (!bounded->met) {
    // The loop measured the closest sketch with its own sample only: the
    // reported distance is the full one, as ergc::compare gives it.
    auto trial = measure(bounded->sketch, true, std::numeric_limits<double>::infinity());
    if (!trial) return trial.status();
    bounded->trial = std::move(*trial);
  }
  Sketch& sketch = bounded->sketch;
  if (settings.graph.on_stage) settings.graph.on_stage("measuring each prefix of the chunks");
  auto merged = merge_small_chunks(&sketch, settings.draco);
  if (!merged) return merged.status();
  auto prefix_errors = measure_prefixes(*full_meter, settings.draco, settings.max_error, &sketch);
  if (!prefix_errors) return prefix_errors.status();
  sketch.error.max_error = settings.max_error;
  sketch.error.hausdorff_rel = bounded->trial.hausdorff / diagonal;
  sketch.error.mean_rel = bounded->trial.mean / diagonal;
  sketch.prefix_errors = std::move(*prefix_errors);
  Encoded encoded;
  auto bytes = container::encode_sketch(sketch, settings.draco, &encoded.report.container);
  if (!bytes) return bytes.status();
  encoded.bytes = std::move(*bytes);
  EncodeReport& report = encoded.report;
  report.points_before_simplification = bounded->report.simplification.points_before;
  report.simplify_tolerance = bounded->report.tolerance;
  report.max_error = settings.max_error;
  report.hausdorff_rel = sketch.error.hausdorff_rel;
  report.mean_rel = sketch.error.mean_rel;
  report.error_met = bounded->met;
  report.slices = bounded->slices;
  report.sections = bounded->sections;
  report.added_levels = bounded->added_levels;
  report.trials = bounded->trials;
  encoded.graph = std::move(bounded->graph);
  encoded.graph.reoriented_faces = run.prepared.orientation.flipped_faces;
  report.direction = encoded.graph.direction;
  return encoded;
}

//! Whether `a` is a better outcome than `b` for the same settings.
bool better(const EncodeReport& a, std::size_t a_bytes, const EncodeReport& b,
            std::size_t b_bytes) {
  if (a.max_error == 0 || a.error_met != b.error_met) {
    return a.max_error == 0 ? a_bytes < b_bytes : a.error_met;
  }
  return a.error_met ? a_bytes < b_bytes : a.hausdorff_rel < b.hausdorff_rel;
}

Expected<Encoded> encode_along_candidates(const Mesh& mesh, const EncodeSettings& settings) {
  std::optional<Encoded> best;
  std::optional<Status> first_error;
  const std::vector<Vec3> candidates = encoder::candidate_directions(mesh);
  for (const Vec3& direction : candidates) {
    EncodeSettings one = settings;
    one.auto_direction = false;
    one.graph.direction = direction;
    auto encoded = encode(mesh, one);
    if (!encoded) {
      // A direction may not work (a component flat in its level planes);
      // the others still may.
      if (encoded.status().code() == StatusCode::kInternal) return encoded.status();
      if (!first_error) first_error = encoded.status();
      continue;
    }
    if (!best || better(encoded->report, encoded->bytes.size(), best->report, best->bytes.size())) {
      best = std::move(*encoded);
    }
  }
  if (!best) return *first_error;
  best->report.directions_tried = candidates.size();
  return std::move(*best);
}

}  // namespace

Expected<Encoded> encode(const Mesh& mesh, const EncodeSettings& settings) {
  ERGC_RETURN_IF_ERROR(check_settings(settings));
  if (settings.auto_direction) return encode_along_candidates(mesh, settings);
  if (settings.max_error > 0) {
    GraphSettings first = settings.graph;
    first.slices = encoder::slice_ladder().front();
    auto run = api::run_graph(mesh, first, false);
    if (!run) return run.status();
    return encode_within_error(mesh, std::move(*run), settings);
  }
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
  encoded.report.slices = encoded.graph.requested_levels;
  encoded.report.direction = encoded.graph.direction;
  return encoded;
}

}  // namespace ergc
