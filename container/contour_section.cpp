#include "container/contour_section.h"

#include <algorithm>
#include <array>

#include "container/draco_points.h"
#include "container/entropy_coder.h"
#include "container/format_bounds.h"

namespace ergc::container {
namespace {

using namespace point_prediction;

//! The context of a point residual: the bit length of the mean magnitude of
//! the latest residual on each axis (for y, x's residual of the same point).
int residual_bucket(const std::array<std::int64_t, 2>& last) {
  return IntegerModel::bucket_after((std::abs(last[0]) + std::abs(last[1]) + 1) / 2);
}

// ---------------------------------------------------------------------------
// Writing (version 2).

//! The own predictor that codes the shifted points `w` in the fewest bits,
//! and about that many bits.
std::pair<int, int> cheapest_predictor(const std::vector<std::int32_t>& w) {
  int predictor = kPreviousPoint;
  int best_cost = predictor_cost(w, predictor);
  for (int candidate = 1; candidate < kPredictorsV2; ++candidate) {
    const int cost = predictor_cost(w, candidate);
    if (cost < best_cost) {
      predictor = candidate;
      best_cost = cost;
    }
  }
  return {predictor, best_cost};
}

void write_referenced_points(RangeEncoder& points, ContourModels& m, const ReferencePlan& plan,
                             const ReferenceWalk& walk, const std::vector<std::int32_t>& w) {
  encode_bit_tree(points, m.reference_mode, static_cast<unsigned>(plan.mode));
  m.start.encode_unsigned(points, plan.start);
  std::size_t j = plan.start;
  std::array<std::int64_t, 2> offset{0, 0}, last_residual{0, 0};
  std::int64_t previous_advance = 1;
  for (std::size_t i = 0; i < w.size() / 2; ++i) {
    if (i > 0) {
      m.advance.encode_unsigned(points, plan.advances[i - 1],
                                IntegerModel::bucket_after(previous_advance));
      previous_advance = static_cast<std::int64_t>(plan.advances[i - 1]);
      j = walk.advance(j, plan.advances[i - 1]);
    }
    const auto r = walk.residual(w[2 * i], w[2 * i + 1], j, offset);
    for (int a = 0; a < 2; ++a) {
      m.residual[a].encode(points, r[a], residual_bucket(last_residual));
      last_residual[a] = r[a];
    }
    if (plan.mode & kReferenceDisplaced) {
      offset = {w[2 * i] - walk.vertex(j, 0), w[2 * i + 1] - walk.vertex(j, 1)};
    }
  }
}

//! The first point against `first` (the previous contour's first point on
//! this contour's grid), then each residual against `predictor` in the
//! predicted edge's frame.
void write_loop_predicted_points(RangeEncoder& points, ContourModels& m, int predictor,
                                 const std::array<std::int64_t, 2>& first,
                                 const std::vector<std::int32_t>& w) {
  encode_bit_tree(points, m.predictor, static_cast<unsigned>(predictor));
  const std::size_t count = w.size() / 2;
  const PolygonTurn turn(count);
  for (int a = 0; a < 2; ++a) m.first[a].encode(points, w[a] - first[a]);
  std::array<std::int64_t, 2> last_residual{0, 0};
  for (std::size_t i = 1; i < count; ++i) {
    const PointPrediction predicted = predict_point(w.data(), i, predictor, turn);
    const auto r = predicted.frame.to_frame(
        {w[2 * i] - predicted.point[0], w[2 * i + 1] - predicted.point[1]});
    for (int a = 0; a < 2; ++a) {
      m.residual[a].encode(points, r[a], residual_bucket(last_residual));
      last_residual[a] = r[a];
    }
  }
}

//! Contour k's points: from an earlier contour when that costs fewer bits
//! than its own cheapest predictor, else along its own loop.
void write_points(RangeEncoder& points, ContourModels& m, const std::vector<QuantizedContour>& all,
                  std::size_t k, int shift, const std::vector<std::int32_t>& w,
                  PreviousContour* previous) {
  auto [predictor, best_cost] = cheapest_predictor(w);
  const std::array<std::int64_t, 2> first{previous->first[0] >> shift, previous->first[1] >> shift};
  for (int a = 0; a < 2; ++a) best_cost += residual_cost(w[a] - first[a]);
  const ReferencePlan plan = plan_reference(all, k, w, shift);
  const bool referenced = plan.back > 0 && plan.cost < best_cost;
  m.reference.encode_unsigned(points, referenced ? plan.back : 0,
                              IntegerModel::bucket_after(previous->back));
  previous->back = referenced ? static_cast<std::int64_t>(plan.back) : 0;
  if (referenced) {
    write_referenced_points(points, m, plan, {all[k - plan.back].xy, shift, plan.mode}, w);
  } else {
    write_loop_predicted_points(points, m, predictor, first, w);
  }
  previous->first = {all[k].xy[0], all[k].xy[1]};
}

// ---------------------------------------------------------------------------
// Reading.

//! The range-coded point stream as the reader walks it, contour by contour.
struct PointStream {
  RangeDecoder& rc;
  std::size_t offset;  //!< the file offset of its first byte
  ContourModels& models;
  PreviousContour& previous;
  //! The full-grid values of the contours read so far.
  const std::vector<std::vector<std::int32_t>>& earlier;
  std::size_t at() const { return offset + rc.position(); }
};

//! One contour's points as they are read: contour `index`, `count` points
//! whose shifted values must lie in 0..max_w, read into `xy`.
struct ContourPoints {
  std::size_t index;
  std::size_t count;
  int shift;
  std::int64_t max_w;
  std::vector<std::int32_t>& xy;
};

//! A version's reader of one contour's range-coded points.
using PointReader = Status (*)(PointStream& stream, ContourPoints& c, const FailAt& fail);

enum class ResidualFrame {
  kAxes,  //!< v1: residuals on the x and y axes
  kEdge,  //!< v2: residuals along and across the predicted edge
};

Status read_residuals(PointStream& stream, std::array<std::int64_t, 2>& last_residual,
                      const FailAt& fail, std::array<std::int64_t, 2>* r) {
  for (int a = 0; a < 2; ++a) {
    if (!stream.models.residual[a].decode(stream.rc, &(*r)[a], residual_bucket(last_residual))) {
      return fail("truncated point stream", stream.at());
    }
    last_residual[a] = (*r)[a];
  }
  return Status::ok();
}

Status read_loop_predicted_points(PointStream& stream, int predictor, ResidualFrame frame,
                                  ContourPoints& c, const FailAt& fail) {
  const PolygonTurn turn(c.count);
  for (int a = 0; a < 2; ++a) {
    std::int64_t r = 0;
    if (!stream.models.first[a].decode(stream.rc, &r)) {
      return fail("truncated point stream", stream.at());
    }
    const std::int64_t v = (stream.previous.first[a] >> c.shift) + r;
    if (v < 0 || v > c.max_w) return fail("point off the grid", stream.at());
    stream.previous.first[a] = v << c.shift;
    c.xy[a] = static_cast<std::int32_t>(v);
  }
  std::array<std::int64_t, 2> last_residual{0, 0};
  for (std::size_t i = 1; i < c.count; ++i) {
    std::array<std::int64_t, 2> r{0, 0};
    ERGC_RETURN_IF_ERROR(read_residuals(stream, last_residual, fail, &r));
    const PointPrediction predicted = predict_point(c.xy.data(), i, predictor, turn);
    const auto d = frame == ResidualFrame::kAxes ? r : predicted.frame.from_frame(r);
    for (int a = 0; a < 2; ++a) {
      const std::int64_t v = predicted.point[a] + d[a];
      if (v < 0 || v > c.max_w) return fail("point off the grid", stream.at());
      c.xy[2 * i + a] = static_cast<std::int32_t>(v);
    }
  }
  return Status::ok();
}

//! v2: the points predicted by a walk along the full-grid values `reference`.
Status read_referenced_points(PointStream& stream, const std::vector<std::int32_t>& reference,
                              ContourPoints& c, const FailAt& fail) {
  ContourModels& m = stream.models;
  const int mode = static_cast<int>(decode_bit_tree(stream.rc, m.reference_mode));
  const ReferenceWalk walk{reference, c.shift, mode};
  std::uint64_t start = 0;
  if (!m.start.decode_unsigned(stream.rc, &start) || start >= walk.size()) {
    return fail("bad reference vertex", stream.at());
  }
  std::size_t j = static_cast<std::size_t>(start);
  std::array<std::int64_t, 2> offset{0, 0}, last_residual{0, 0};
  std::int64_t previous_advance = 1;
  for (std::size_t i = 0; i < c.count; ++i) {
    if (i > 0) {
      std::uint64_t by = 0;
      if (!m.advance.decode_unsigned(stream.rc, &by,
                                     IntegerModel::bucket_after(previous_advance)) ||
          by >= walk.size()) {
        return fail("bad reference advance", stream.at());
      }
      previous_advance = static_cast<std::int64_t>(by);
      j = walk.advance(j, static_cast<std::size_t>(by));
    }
    std::array<std::int64_t, 2> r{0, 0};
    ERGC_RETURN_IF_ERROR(read_residuals(stream, last_residual, fail, &r));
    const auto d = walk.tangent_frame(j).from_frame(r);
    for (int a = 0; a < 2; ++a) {
      const std::int64_t v = walk.vertex(j, a) + offset[a] + d[a];
      if (v < 0 || v > c.max_w) return fail("point off the grid", stream.at());
      c.xy[2 * i + a] = static_cast<std::int32_t>(v);
    }
    if (mode & kReferenceDisplaced) {
      offset = {c.xy[2 * i] - walk.vertex(j, 0), c.xy[2 * i + 1] - walk.vertex(j, 1)};
    }
  }
  for (int a = 0; a < 2; ++a) stream.previous.first[a] = std::int64_t{c.xy[a]} << c.shift;
  return Status::ok();
}

//! v1: one bit picks the previous point or the linear predictor.
Status read_points_v1(PointStream& stream, ContourPoints& c, const FailAt& fail) {
  const int predictor = stream.rc.decode_bit(stream.models.predictor[1]);
  return read_loop_predicted_points(stream, predictor, ResidualFrame::kAxes, c, fail);
}

//! v2: a reference to an earlier contour, else one of four predictors.
Status read_points_v2(PointStream& stream, ContourPoints& c, const FailAt& fail) {
  std::uint64_t back = 0;
  if (!stream.models.reference.decode_unsigned(stream.rc, &back,
                                               IntegerModel::bucket_after(stream.previous.back)) ||
      back > c.index) {
    return fail("bad reference contour", stream.at());
  }
  stream.previous.back = static_cast<std::int64_t>(back);
  if (back > 0) {
    return read_referenced_points(stream, stream.earlier[c.index - back], c, fail);
  }
  const int predictor = static_cast<int>(decode_bit_tree(stream.rc, stream.models.predictor));
  return read_loop_predicted_points(stream, predictor, ResidualFrame::kEdge, c, fail);
}

//! How a version lays out the contour section.
struct ContourLayout {
  StreamEnd stream_end;
  bool separate_meta;  //!< the meta values have their own stream, its length first
  PointReader read_points;
  bool refinement = false;  //!< v4 refinement chunk: each contour's meta starts with its arc
};

//! The section's counts and streams, the counts bounded by the streams' sizes.
struct ContourStreams {
  std::uint64_t contour_count = 0, total_points = 0;
  std::size_t meta_offset = 0, points_offset = 0;
  std::string_view meta_bytes, point_bytes;
};

Expected<ContourStreams> read_contour_streams(const Section& section, const ContourLayout& layout,
                                              bool draco_points, const FailAt& fail) {
  ByteCursor c = section.cursor();
  // A range-coded v2 stream may end in up to kTrimmedZeroBytes bytes it omits.
  const std::size_t implicit_zero_bytes =
      layout.stream_end == StreamEnd::kTrimmed && !draco_points ? kTrimmedZeroBytes : 0;
  ContourStreams s;
  std::uint64_t meta_length = 0;
  if (!c.varint(&s.contour_count) || !c.varint(&s.total_points) ||
      (layout.separate_meta && !c.varint(&meta_length))) {
    return fail("truncated contour counts", c.offset());
  }
  if (meta_length > c.remaining()) return fail("bad contour stream length", c.offset());
  s.meta_offset = c.offset();
  s.meta_bytes = c.take(static_cast<std::size_t>(meta_length));
  s.points_offset = c.offset();
  s.point_bytes = c.take(c.remaining());
  const std::string_view meta_stream = layout.separate_meta ? s.meta_bytes : s.point_bytes;
  if (s.contour_count > kMaxItemsPerByte * (meta_stream.size() + 1) ||
      s.contour_count * 3 > s.total_points ||
      s.total_points > kMaxPointsPerByte * (s.point_bytes.size() + 1 + implicit_zero_bytes) ||
      s.total_points > kMaxCount) {
    return fail("absurd contour or point count", section.offset);
  }
  return s;
}

//! A contour's meta values: its level, point count and grid shift.
struct ContourMeta {
  std::uint32_t level = 0;
  std::size_t count = 0;
  int shift = 0;
};

Status read_contour_meta(RangeDecoder& meta, std::size_t meta_at, ContourModels& m,
                         const Sketch& sketch, std::uint64_t points_left, const FailAt& fail,
                         PreviousContour* previous, ContourMeta* out) {
  std::int64_t level_delta = 0;
  std::uint64_t extra = 0;
  if (!m.level.decode(meta, &level_delta) ||
      !m.count.decode_unsigned(meta, &extra, IntegerModel::bucket_after(previous->extra_points))) {
    return fail("truncated contour stream", meta_at + meta.position());
  }
  const std::int64_t level = previous->level + level_delta;
  if (level < 0 || static_cast<std::uint64_t>(level) >= sketch.levels.size()) {
    return fail("contour level out of range", meta_at + meta.position());
  }
  if (extra > points_left || extra + 3 > points_left) {
    return fail("contour point count exceeds the total", meta_at + meta.position());
  }
  previous->level = level;
  previous->extra_points = static_cast<std::int64_t>(extra);
  std::uint64_t shift = 0;
  if (!m.shift.decode_unsigned(meta, &shift, IntegerModel::bucket_after(previous->shift)) ||
      shift >= static_cast<std::uint64_t>(sketch.bits)) {
    return fail("bad contour grid shift", meta_at + meta.position());
  }
  previous->shift = static_cast<std::int64_t>(shift);
  *out = {static_cast<std::uint32_t>(level), static_cast<std::size_t>(extra + 3),
          static_cast<int>(shift)};
  return Status::ok();
}

//! The contour of shifted grid values `xy`, which become full-grid values.
Expected<SketchContour> dequantized_contour(const ContourMeta& meta, std::int64_t max_w,
                                            const QuantizationGrid& grid, std::size_t at,
                                            const FailAt& fail, std::vector<std::int32_t>& xy) {
  SketchContour contour;
  contour.level = meta.level;
  contour.points.resize(meta.count);
  for (std::size_t i = 0; i < meta.count; ++i) {
    if (xy[2 * i] < 0 || xy[2 * i] > max_w || xy[2 * i + 1] < 0 || xy[2 * i + 1] > max_w) {
      return fail("point off the grid", at);
    }
    xy[2 * i] <<= meta.shift;
    xy[2 * i + 1] <<= meta.shift;
    contour.points[i] = {grid.dequantize(xy[2 * i], grid.u_min),
                         grid.dequantize(xy[2 * i + 1], grid.v_min)};
  }
  return contour;
}

//! Reads the contours of one section onto the end of `out` (the contours of
//! the sections before, which later ones may be predicted from); for a
//! refinement chunk each contour's arc onto `arcs`. Returns the bytes of the
//! section's point stream.
Expected<std::size_t> read_contour_section(const Section& section, const Sketch& sketch,
                                           const Header& header, const ContourLayout& layout,
                                           const FailAt& fail, ContourCoderState& state,
                                           DecodedContours& out, std::vector<std::uint32_t>* arcs) {
  const bool draco = header.draco_points;
  auto streams = read_contour_streams(section, layout, draco, fail);
  if (!streams) return streams.status();
  const ContourStreams& s = *streams;
  if (layout.refinement && s.contour_count == 0) return fail("empty chunk", section.offset);
  std::vector<std::int32_t> draco_xy;
  if (draco) {
    const std::string problem =
        draco_decode_points(s.point_bytes, static_cast<std::size_t>(s.total_points), &draco_xy);
    if (!problem.empty()) return fail(problem, s.points_offset);
  }
  const QuantizationGrid grid(sketch.original.bounding_box, sketch.direction, sketch.bits);
  out.points += static_cast<std::size_t>(s.total_points);
  ContourModels& m = state.models;
  PreviousContour& previous = state.previous;
  RangeDecoder meta_rc(s.meta_bytes, layout.stream_end), points(s.point_bytes, layout.stream_end);
  RangeDecoder& meta = layout.separate_meta ? meta_rc : points;
  const std::size_t meta_at = layout.separate_meta ? s.meta_offset : s.points_offset;
  PointStream stream{points, s.points_offset, m, previous, out.grid_values};
  std::uint64_t points_left = s.total_points;
  std::size_t draco_index = 0;
  std::uint64_t previous_arc = 0;
  out.contours.reserve(out.contours.size() + static_cast<std::size_t>(s.contour_count));
  std::vector<std::int32_t> xy;
  for (std::uint64_t k = 0; k < s.contour_count; ++k) {
    if (layout.refinement) {
      std::uint64_t advance = 0;
      if (!m.arc.decode_unsigned(meta, &advance) || advance >= sketch.arcs.size() - previous_arc) {
        return fail("bad arc of a section", meta_at + meta.position());
      }
      previous_arc += advance;
      arcs->push_back(static_cast<std::uint32_t>(previous_arc));
    }
    ContourMeta c;
    ERGC_RETURN_IF_ERROR(
        read_contour_meta(meta, meta_at, m, sketch, points_left, fail, &previous, &c));
    const std::int64_t max_w = grid.max_q >> c.shift;
    points_left -= c.count;
    xy.assign(2 * c.count, 0);
    if (draco) {
      std::copy_n(draco_xy.begin() + static_cast<std::ptrdiff_t>(2 * draco_index), 2 * c.count,
                  xy.begin());
      draco_index += c.count;
    } else {
      ContourPoints target{out.grid_values.size(), c.count, c.shift, max_w, xy};
      ERGC_RETURN_IF_ERROR(layout.read_points(stream, target, fail));
    }
    auto contour = dequantized_contour(c, max_w, grid, s.points_offset, fail, xy);
    if (!contour) return contour.status();
    out.contours.push_back(std::move(*contour));
    out.grid_values.push_back(xy);
  }
  if (meta.overrun()) return fail("truncated contour stream", meta_at + meta.position());
  if (!draco && points.overrun()) {
    return fail("truncated point stream", s.points_offset + s.point_bytes.size());
  }
  if (points_left != 0) return fail("point counts do not add up", s.meta_offset);
  return s.point_bytes.size();
}

//! Contours first..end-1 of `contours` (those before may be referenced), for
//! a refinement chunk each led by its arc `arcs[k - first]`.
Expected<ContourPayload> write_contour_range(const std::vector<QuantizedContour>& contours,
                                             std::size_t first, std::size_t end,
                                             const std::uint32_t* arcs, int bits, bool draco_points,
                                             ContourCoderState& state) {
  std::size_t total_points = 0;
  for (std::size_t k = first; k < end; ++k) total_points += contours[k].xy.size() / 2;
  ContourPayload payload;
  put_varint(payload.bytes, end - first);
  put_varint(payload.bytes, total_points);
  ContourModels& m = state.models;
  // The meta values go into the point stream (one coder, one flush) unless
  // Draco holds the points.
  RangeEncoder meta_rc, points;
  RangeEncoder& meta = draco_points ? meta_rc : points;
  PreviousContour& previous = state.previous;
  std::vector<std::int32_t> draco_xy;
  std::uint32_t previous_arc = 0;
  for (std::size_t k = first; k < end; ++k) {
    const QuantizedContour& c = contours[k];
    if (arcs != nullptr) {
      m.arc.encode_unsigned(meta, arcs[k - first] - previous_arc);
      previous_arc = arcs[k - first];
    }
    const std::int64_t count = static_cast<std::int64_t>(c.xy.size() / 2);
    m.level.encode(meta, static_cast<std::int64_t>(c.level) - previous.level);
    m.count.encode_unsigned(meta, static_cast<std::uint64_t>(count - 3),
                            IntegerModel::bucket_after(previous.extra_points));
    previous.level = c.level;
    previous.extra_points = count - 3;
    const int shift = common_shift(c.xy, bits - 1);
    m.shift.encode_unsigned(meta, static_cast<std::uint64_t>(shift),
                            IntegerModel::bucket_after(previous.shift));
    previous.shift = shift;
    std::vector<std::int32_t> w(c.xy.size());
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = c.xy[i] >> shift;
    if (draco_points) {
      draco_xy.insert(draco_xy.end(), w.begin(), w.end());
    } else {
      write_points(points, m, contours, k, shift, w, &previous);
    }
  }
  std::string point_bytes;
  if (draco_points) {
    const std::string meta_bytes = meta_rc.finish();
    auto encoded = draco_encode_points(draco_xy);
    if (!encoded) return encoded.status();
    point_bytes = std::move(*encoded);
    put_varint(payload.bytes, meta_bytes.size());
    payload.bytes += meta_bytes;
  } else {
    point_bytes = points.finish();
  }
  payload.bytes += point_bytes;
  payload.point_stream_bytes = point_bytes.size();
  return payload;
}

}  // namespace

Expected<ContourPayload> write_contours(const std::vector<QuantizedContour>& contours,
                                        const QuantizationGrid& grid, int bits, bool draco_points,
                                        ContourCoderState* state) {
  ContourCoderState fresh(grid);
  return write_contour_range(contours, 0, contours.size(), nullptr, bits, draco_points,
                             state != nullptr ? *state : fresh);
}

Expected<ContourPayload> write_refinement(const std::vector<QuantizedContour>& contours,
                                          std::size_t first, std::size_t end,
                                          const std::vector<std::uint32_t>& arcs, int bits,
                                          bool draco_points, ContourCoderState& state) {
  return write_contour_range(contours, first, end, arcs.data(), bits, draco_points, state);
}

namespace {

//! A fresh coder state for a sketch whose header has been read.
ContourCoderState fresh_state(const Sketch& sketch) {
  return ContourCoderState(
      QuantizationGrid(sketch.original.bounding_box, sketch.direction, sketch.bits));
}

}  // namespace

Expected<DecodedContours> read_contours_v1(const Section& section, const Sketch& sketch,
                                           const Header& header, const FailAt& fail) {
  DecodedContours out;
  ContourCoderState state = fresh_state(sketch);
  auto point_bytes = read_contour_section(
      section, sketch, header, {StreamEnd::kComplete, /*separate_meta=*/true, read_points_v1}, fail,
      state, out, nullptr);
  if (!point_bytes) return point_bytes.status();
  out.point_stream_bytes = *point_bytes;
  return out;
}

Expected<DecodedContours> read_contours_v2(const Section& section, const Sketch& sketch,
                                           const Header& header, const FailAt& fail,
                                           ContourCoderState& state) {
  DecodedContours out;
  auto point_bytes = read_contour_section(
      section, sketch, header,
      {StreamEnd::kTrimmed, /*separate_meta=*/header.draco_points, read_points_v2}, fail, state,
      out, nullptr);
  if (!point_bytes) return point_bytes.status();
  out.point_stream_bytes = *point_bytes;
  return out;
}

Expected<DecodedContours> read_contours_v2(const Section& section, const Sketch& sketch,
                                           const Header& header, const FailAt& fail) {
  ContourCoderState state = fresh_state(sketch);
  return read_contours_v2(section, sketch, header, fail, state);
}

Status read_refinement_v4(const Section& section, const Sketch& sketch, const Header& header,
                          const FailAt& fail, ContourCoderState& state, DecodedContours* contours,
                          std::vector<std::uint32_t>* arcs) {
  const ContourLayout layout{StreamEnd::kTrimmed, /*separate_meta=*/header.draco_points,
                             read_points_v2, /*refinement=*/true};
  auto point_bytes =
      read_contour_section(section, sketch, header, layout, fail, state, *contours, arcs);
  return point_bytes ? Status::ok() : point_bytes.status();
}

}  // namespace ergc::container
