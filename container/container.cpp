#include "container/container.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "container/draco_points.h"
#include "container/entropy_coder.h"
#include "container/format_bounds.h"
#include "container/framing.h"
#include "container/grid_snap.h"
#include "container/implied_arcs.h"
#include "container/point_prediction.h"
#include "container/sketch_check.h"
#include "core/byte_order.h"
#include "core/plane_frame.h"
#include "core/quantization_grid.h"

namespace ergc::container {
namespace {

// The two halves of the codec that live in their own files; this is their one user.
using namespace arc_coding;
using namespace point_prediction;

constexpr std::uint8_t kFlagDraco = 1;
// Version 2: the box is stored as f64 (else f32) because one of its values is
// not a float; the encoder rounds boxes outward to floats, so only sketches
// read from version 1 files need it.
constexpr std::uint8_t kFlagBoxF64 = 2;
// Version 2: the box is stored as the top three bytes of f32 values (their
// low mantissa byte is zero: the encoder rounds the box outward to such
// values when that grows it by at most 1e-4 of its diagonal).
constexpr std::uint8_t kFlagBoxF24 = 4;
// Version 2 keeps the level mode and the direction code in the flags byte.
constexpr int kLevelModeShift = 3;  // bits 3-4
constexpr int kDirectionShift = 5;  // bits 5-7

using Grid = QuantizationGrid;

std::uint8_t direction_code(const Vec3& d) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = 0; sign < 2; ++sign) {
      Vec3 e;
      (axis == 0 ? e.x : axis == 1 ? e.y : e.z) = sign ? -1.0 : 1.0;
      if (d == e) return static_cast<std::uint8_t>(axis + 3 * sign);
    }
  }
  return 6;
}

Vec3 direction_of_code(std::uint8_t code) {
  Vec3 e;
  const double s = code >= 3 ? -1.0 : 1.0;
  const int axis = code % 3;
  (axis == 0 ? e.x : axis == 1 ? e.y : e.z) = s;
  return e;
}

//! The face count of a closed triangle mesh with the vertices and Euler
//! characteristic of `stats` (3F = 2E, so F = 2 (V - chi)): v2 stores the
//! face count as the difference from it, zero for every mesh ergc encodes.
//! Modulo 2^64, so that any value round-trips.
std::uint64_t closed_mesh_faces(const OriginalStats& stats) {
  return 2 * (stats.vertices - static_cast<std::uint64_t>(stats.euler));
}

//! The context of a point residual: the bit length of the mean magnitude of
//! the latest residual on each axis (for y, x's residual of the same point).
int residual_bucket(const std::array<std::int64_t, 2>& last) {
  return IntegerModel::bucket_after((std::abs(last[0]) + std::abs(last[1]) + 1) / 2);
}

//! Levels mode 2: the quantized levels as (multiple, remainder) of their most
//! common gap, range coded.
struct LevelModels {
  IntegerModel first, first_remainder, multiple, remainder;
};

std::int64_t common_gap(const std::vector<std::int64_t>& q) {
  std::vector<std::int64_t> gaps;
  for (std::size_t i = 1; i < q.size(); ++i) gaps.push_back(q[i] - q[i - 1]);
  if (gaps.empty()) return 1;
  std::sort(gaps.begin(), gaps.end());
  std::int64_t best = gaps[0], best_run = 0;
  for (std::size_t i = 0; i < gaps.size();) {
    std::size_t j = i;
    while (j < gaps.size() && gaps[j] == gaps[i]) ++j;
    if (static_cast<std::int64_t>(j - i) > best_run) {
      best_run = static_cast<std::int64_t>(j - i);
      best = gaps[i];
    }
    i = j;
  }
  return best;
}

//! v2's context of a representative's residuals: on which side of its
//! contours the node lies (a maximum's representative is above them).
int representative_bucket(const SketchNode& node) {
  if (node.type == NodeType::kMinimum || node.extremum == ExtremumKind::kMinimum) return 1;
  if (node.type == NodeType::kMaximum || node.extremum == ExtremumKind::kMaximum) return 2;
  return 0;
}

//! The 3D grid point a node's representative is predicted from: the centroid
//! of its contours' (dequantized) points, lifted to their levels.
std::array<std::int64_t, 3> representative_prediction(const Sketch& sketch, const SketchNode& node,
                                                      const Grid& grid) {
  Vec3 sum;
  double count = 0;
  for (std::uint32_t c : node.contours) {
    const SketchContour& contour = sketch.contours[c];
    const double h = sketch.levels[contour.level];
    for (const auto& p : contour.points) {
      sum = sum + grid.frame.lift(p[0], p[1], h);
      count += 1;
    }
  }
  std::array<std::int64_t, 3> q{};
  if (count == 0) return q;
  const Vec3 c = sum * (1.0 / count);
  q[0] = grid.quantize(c.x, grid.box_min.x);
  q[1] = grid.quantize(c.y, grid.box_min.y);
  q[2] = grid.quantize(c.z, grid.box_min.z);
  return q;
}

// Models of the graph stream and the contour stream, shared by both sides.
struct GraphModels {
  std::array<Probability, 8> type{};
  //! The extremum side's tree: v1 one for all nodes, v2 one per node type
  //! (a minimum is always on the minimum side, a saddle on none).
  std::array<std::array<Probability, 4>, 6> extremum{};
  Probability implied_arcs = kProbabilityHalf;  // v2: the arcs follow from the nodes
  IntegerModel component, degree, index, rep[3], rep_shift, arc_lower, arc_upper, arc_degree,
      arc_index;
  GraphModels() {
    type.fill(kProbabilityHalf);
    for (auto& tree : extremum) tree.fill(kProbabilityHalf);
  }
};

struct ContourModels {
  IntegerModel level, count, shift, first[2], residual[2];
  // Version 2's reference prediction.
  IntegerModel reference, start, advance;
  std::array<Probability, kReferenceModes> reference_mode{};
  //! Version 1 reads predictor[1] as one bit; version 2 a 2-bit tree.
  std::array<Probability, kPredictorsV2> predictor{};
  ContourModels() {
    predictor.fill(kProbabilityHalf);
    reference_mode.fill(kProbabilityHalf);
  }
};

}  // namespace

bool has_erg_magic(std::string_view bytes) {
  return bytes.size() >= 4 && std::memcmp(bytes.data(), kErgMagic, 4) == 0;
}

Expected<std::string> encode_sketch(const Sketch& input, bool draco, ContainerInfo* info) {
  ERGC_RETURN_IF_ERROR(check_sketch(input));
  const int bits = input.bits;
  const Grid grid(input.original.bounding_box, input.direction, bits);
  const std::vector<std::int64_t> qlevels = quantized_levels(input.levels, grid);
  std::vector<QuantizedContour> quantized;
  const Sketch s = snap_to_grid(input, grid, qlevels, &quantized);

  std::string out(kErgMagic, 4);
  out.push_back(static_cast<char>(kErgVersion));
  std::vector<SectionSize> sizes;
  const auto add = [&](const char* name, const std::string& payload) {
    const std::size_t before = out.size();
    put_section(out, payload);
    sizes.push_back({name, out.size() - before});
  };

  // Header.
  std::string header;
  const BoundingBox& box = s.original.bounding_box;
  const double box_values[6] = {box.min.x, box.min.y, box.min.z, box.max.x, box.max.y, box.max.z};
  const bool box_is_float = std::all_of(std::begin(box_values), std::end(box_values), [](double v) {
    return static_cast<double>(static_cast<float>(v)) == v;
  });
  const bool box_is_short =
      box_is_float && std::all_of(std::begin(box_values), std::end(box_values), [](double v) {
        return (std::bit_cast<std::uint32_t>(static_cast<float>(v)) & 0xffu) == 0;
      });
  const std::uint8_t dcode = direction_code(s.direction);
  const std::uint8_t level_mode = s.levels.empty() ? 0 : !qlevels.empty() ? 2 : 1;
  header.push_back(static_cast<char>((draco ? kFlagDraco : 0) | (box_is_float ? 0 : kFlagBoxF64) |
                                     (box_is_short ? kFlagBoxF24 : 0) |
                                     (level_mode << kLevelModeShift) | (dcode << kDirectionShift)));
  header.push_back(static_cast<char>(bits));
  put_varint(header, s.original.vertices);
  put_varint(header, zigzag(s.original.euler));
  put_varint(header,
             zigzag(static_cast<std::int64_t>(s.original.faces - closed_mesh_faces(s.original))));
  put_varint(header, s.original.genus_per_component.size());
  for (std::int32_t g : s.original.genus_per_component) put_varint(header, zigzag(g));
  for (double v : box_values) {
    if (box_is_short) {
      const std::uint32_t top = std::bit_cast<std::uint32_t>(static_cast<float>(v)) >> 8;
      for (int k = 0; k < 3; ++k) header.push_back(static_cast<char>((top >> (8 * k)) & 0xffu));
    } else if (box_is_float) {
      append_le(header, static_cast<float>(v));
    } else {
      put_f64(header, v);
    }
  }
  if (dcode == 6) {
    for (double v : {s.direction.x, s.direction.y, s.direction.z}) put_f64(header, v);
  }
  put_varint(header, s.levels.size());
  if (level_mode == 2) {
    const std::int64_t gap = common_gap(qlevels);
    put_varint(header, static_cast<std::uint64_t>(gap));
    LevelModels m;
    RangeEncoder rc;
    // v2: the first level as a multiple of the gap past half a gap (slice
    // levels sit half a spacing inside the range), so it costs a few bits.
    const std::int64_t first_multiple = qlevels[0] / gap;  // the nearest to (q0 - gap/2) / gap
    m.first.encode_unsigned(rc, static_cast<std::uint64_t>(first_multiple));
    m.first_remainder.encode(rc, qlevels[0] - gap / 2 - first_multiple * gap);
    std::int64_t previous_multiple = 1;
    for (std::size_t i = 1; i < qlevels.size(); ++i) {
      const std::int64_t d = qlevels[i] - qlevels[i - 1];
      const std::int64_t multiple = (d + gap / 2) / gap;
      m.multiple.encode_unsigned(rc, static_cast<std::uint64_t>(multiple),
                                 IntegerModel::bucket_after(previous_multiple));
      m.remainder.encode(rc, d - multiple * gap);
      previous_multiple = multiple;
    }
    header += rc.finish();
  } else if (level_mode == 1) {
    for (double h : s.levels) put_f64(header, h);
  }
  add("header", header);

  // Contours: levels and point counts, then the point stream.
  std::size_t total_points = 0;
  for (const QuantizedContour& c : quantized) total_points += c.xy.size() / 2;
  std::string contours;
  put_varint(contours, quantized.size());
  put_varint(contours, total_points);
  std::string meta_bytes, point_bytes;
  {
    ContourModels m;
    // The meta values go into the point stream (one coder, one flush) unless
    // Draco holds the points.
    RangeEncoder meta_rc, points;
    RangeEncoder& meta = draco ? meta_rc : points;
    std::int64_t previous_level = 0, previous_count = 0, previous_shift = 0;
    std::array<std::int64_t, 2> previous_first{grid.max_q / 2, grid.max_q / 2};
    std::vector<std::int32_t> all;
    std::int64_t previous_back = 0;
    for (std::size_t k = 0; k < quantized.size(); ++k) {
      const QuantizedContour& c = quantized[k];
      const std::int64_t count = static_cast<std::int64_t>(c.xy.size() / 2);
      m.level.encode(meta, static_cast<std::int64_t>(c.level) - previous_level);
      m.count.encode_unsigned(meta, static_cast<std::uint64_t>(count - 3),
                              IntegerModel::bucket_after(previous_count));
      previous_level = c.level;
      previous_count = count - 3;
      const int shift = common_shift(c.xy, bits - 1);
      m.shift.encode_unsigned(meta, static_cast<std::uint64_t>(shift),
                              IntegerModel::bucket_after(previous_shift));
      previous_shift = shift;
      std::vector<std::int32_t> w(c.xy.size());
      for (std::size_t i = 0; i < w.size(); ++i) w[i] = c.xy[i] >> shift;
      if (draco) {
        all.insert(all.end(), w.begin(), w.end());
        continue;
      }
      int predictor = kPreviousPoint;
      int best_cost = predictor_cost(w, predictor);
      for (int candidate = 1; candidate < kPredictorsV2; ++candidate) {
        const int cost = predictor_cost(w, candidate);
        if (cost < best_cost) {
          predictor = candidate;
          best_cost = cost;
        }
      }
      for (int a = 0; a < 2; ++a) best_cost += residual_cost(w[a] - (previous_first[a] >> shift));
      const ReferencePlan plan = plan_reference(quantized, k, w, shift);
      const bool referenced = plan.back > 0 && plan.cost < best_cost;
      m.reference.encode_unsigned(points, referenced ? plan.back : 0,
                                  IntegerModel::bucket_after(previous_back));
      previous_back = referenced ? static_cast<std::int64_t>(plan.back) : 0;
      std::array<std::int64_t, 2> last_residual{0, 0};
      if (referenced) {
        const ReferenceWalk walk{quantized[k - plan.back].xy, shift, plan.mode};
        encode_bit_tree(points, m.reference_mode, static_cast<unsigned>(plan.mode));
        m.start.encode_unsigned(points, plan.start);
        std::size_t j = plan.start;
        std::array<std::int64_t, 2> offset{0, 0};
        std::int64_t previous_advance = 1;
        for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) {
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
        for (int a = 0; a < 2; ++a) previous_first[a] = c.xy[a];
        continue;
      }
      encode_bit_tree(points, m.predictor, static_cast<unsigned>(predictor));
      const PolygonTurn turn(static_cast<std::size_t>(count));
      for (int a = 0; a < 2; ++a) {
        m.first[a].encode(points, w[a] - (previous_first[a] >> shift));
        previous_first[a] = c.xy[a];
      }
      for (std::size_t i = 1; i < static_cast<std::size_t>(count); ++i) {
        const PointPrediction predicted = predict_point(w.data(), i, predictor, turn);
        const auto r = predicted.frame.to_frame(
            {w[2 * i] - predicted.point[0], w[2 * i + 1] - predicted.point[1]});
        for (int a = 0; a < 2; ++a) {
          m.residual[a].encode(points, r[a], residual_bucket(last_residual));
          last_residual[a] = r[a];
        }
      }
    }
    if (draco) {
      meta_bytes = meta_rc.finish();
      auto encoded = draco_encode_points(all);
      if (!encoded) return encoded.status();
      point_bytes = std::move(*encoded);
    } else {
      point_bytes = points.finish();
    }
  }
  if (draco) {
    put_varint(contours, meta_bytes.size());
    contours += meta_bytes;
  }
  contours += point_bytes;
  add("contours", contours);
  // Report the point stream apart from the rest of the contour section.
  sizes.back().bytes -= point_bytes.size();
  sizes.push_back({draco ? "points (draco)" : "points", point_bytes.size()});

  // Graph.
  std::string graph;
  put_varint(graph, s.nodes.size());
  put_varint(graph, s.arcs.size());
  {
    GraphModels m;
    RangeEncoder rc;
    std::int64_t next_new = 0, previous_component = 0, previous_rep_shift = 0;
    for (const SketchNode& n : s.nodes) {
      encode_bit_tree(rc, m.type, static_cast<unsigned>(n.type));
      encode_bit_tree(rc, m.extremum[static_cast<unsigned>(n.type)],
                      static_cast<unsigned>(n.extremum));
      m.component.encode(rc, static_cast<std::int64_t>(n.component) - previous_component);
      previous_component = n.component;
      m.degree.encode_unsigned(rc, n.contours.size());
      for (std::uint32_t c : n.contours) {
        m.index.encode(rc, static_cast<std::int64_t>(c) - next_new);
        next_new = std::max<std::int64_t>(next_new, static_cast<std::int64_t>(c) + 1);
      }
      const auto predicted = representative_prediction(s, n, grid);
      const std::int64_t q[3] = {grid.quantize(n.representative.x, grid.box_min.x),
                                 grid.quantize(n.representative.y, grid.box_min.y),
                                 grid.quantize(n.representative.z, grid.box_min.z)};
      // Version 2: the representative's grid shift (the encoder moves it onto
      // the contours' coarse grid), then the residuals on that grid.
      const int shift =
          common_shift({static_cast<std::int32_t>(q[0]), static_cast<std::int32_t>(q[1]),
                        static_cast<std::int32_t>(q[2])},
                       bits - 1);
      m.rep_shift.encode_unsigned(rc, static_cast<std::uint64_t>(shift),
                                  IntegerModel::bucket_after(previous_rep_shift));
      previous_rep_shift = shift;
      for (int a = 0; a < 3; ++a) {
        m.rep[a].encode(rc, (q[a] >> shift) - shifted_prediction(predicted[a], shift),
                        representative_bucket(n));
      }
    }
    std::vector<std::vector<std::int32_t>> grid_xy;
    for (const QuantizedContour& c : quantized) grid_xy.push_back(c.xy);
    RecordedArcChoices recorded(s.arcs);
    std::vector<SketchArc> implied;
    const bool use_implied = implied_arcs(s, contour_places(s, grid_xy), recorded, &implied) &&
                             same_arcs(implied, s.arcs);
    rc.encode_bit(m.implied_arcs, use_implied ? 1 : 0);
    if (use_implied) {
      ImpliedArcModels am;
      const std::vector<std::uint64_t>& symbols = recorded.symbols();
      for (std::size_t p = 0; p < symbols.size();) {
        const std::uint64_t count = symbols[p++];
        am.count.encode_unsigned(rc, count);
        for (std::uint64_t i = 0; i < count; ++i) {
          const auto index = static_cast<std::int64_t>(symbols[p++]);
          am.index.encode(rc, index - (am.previous_index + 1));
          am.previous_index = index;
        }
        am.rank.encode_unsigned(rc, symbols[p++]);
      }
    }
    std::int64_t previous_lower = 0;
    const std::vector<SketchArc> none;
    for (const SketchArc& a : use_implied ? none : s.arcs) {
      m.arc_lower.encode(rc, static_cast<std::int64_t>(a.lower_node) - previous_lower);
      m.arc_upper.encode(rc, static_cast<std::int64_t>(a.upper_node) - a.lower_node);
      previous_lower = a.lower_node;
      m.arc_degree.encode_unsigned(rc, a.contours.size());
      std::int64_t previous =
          a.lower_node < s.nodes.size() && !s.nodes[a.lower_node].contours.empty()
              ? s.nodes[a.lower_node].contours.front()
              : 0;
      for (std::uint32_t c : a.contours) {
        m.arc_index.encode(rc, static_cast<std::int64_t>(c) - previous);
        previous = c;
      }
    }
    graph += rc.finish();
  }
  add("graph", graph);

  if (info != nullptr) {
    info->version = kErgVersion;
    info->bits = bits;
    info->draco = draco;
    info->total_bytes = out.size();
    info->contours = s.contours.size();
    info->points = total_points;
    info->sections = sizes;
  }
  return out;
}

Expected<Sketch> decode_sketch(std::string_view bytes, const std::string& name) {
  return decode_sketch(bytes, name, nullptr);
}

Expected<Sketch> decode_sketch(std::string_view bytes, const std::string& name,
                               ContainerInfo* info) {
  const FailAt fail(name);
  const auto read_version = read_prefix(bytes, fail);
  if (!read_version) return read_version.status();
  const int version = *read_version;
  // All framing and checksums are checked before any payload is parsed.
  auto sections = read_sections(bytes, version, fail);
  if (!sections) return sections.status();
  const std::string_view payloads[3] = {sections->header.payload, sections->contours.payload,
                                        sections->graph.payload};
  const std::size_t payload_offsets[3] = {sections->header.offset, sections->contours.offset,
                                          sections->graph.offset};
  std::vector<SectionSize>& sizes = sections->sizes;

  Sketch s;
  // Header.
  ByteCursor h(payloads[0], payload_offsets[0]);
  std::uint8_t flags = 0, bits = 0;
  if (!h.u8(&flags) || !h.u8(&bits)) return fail("truncated header", h.offset());
  if (version == 1 ? (flags & ~kFlagDraco) != 0
                   : (flags & kFlagBoxF64) != 0 && (flags & kFlagBoxF24) != 0) {
    return fail("unknown flags", payload_offsets[0]);
  }
  if (bits < kMinBits || bits > kMaxBits) {
    return fail("quantization bits out of range", payload_offsets[0] + 1);
  }
  std::uint64_t value = 0, faces = 0;
  if (!h.varint(&s.original.vertices) || !h.varint(version == 1 ? &faces : &value) ||
      !h.varint(version == 1 ? &value : &faces)) {
    return fail("bad mesh statistics", h.offset());
  }
  s.original.euler = unzigzag(value);
  s.original.faces =
      version == 1 ? faces
                   : closed_mesh_faces(s.original) + static_cast<std::uint64_t>(unzigzag(faces));
  std::uint64_t components = 0;
  if (!h.varint(&components) || components > h.remaining()) {
    return fail("bad component count", h.offset());
  }
  for (std::uint64_t i = 0; i < components; ++i) {
    if (!h.varint(&value) || unzigzag(value) < 0 || unzigzag(value) > (std::int64_t{1} << 31) - 1) {
      return fail("bad genus", h.offset());
    }
    s.original.genus_per_component.push_back(static_cast<std::int32_t>(unzigzag(value)));
  }
  BoundingBox& box = s.original.bounding_box;
  double* box_values[6] = {&box.min.x, &box.min.y, &box.min.z, &box.max.x, &box.max.y, &box.max.z};
  const bool box_is_f64 = version == 1 || (flags & kFlagBoxF64) != 0;
  const bool box_is_short = version >= 2 && (flags & kFlagBoxF24) != 0;
  for (double* v : box_values) {
    const bool read = box_is_short ? h.f24(v) : box_is_f64 ? h.f64(v) : h.f32(v);
    if (!read) return fail("bad bounding box", h.offset());
  }
  if (box.empty() || !(box.min.y <= box.max.y) || !(box.min.z <= box.max.z) ||
      !(box.diagonal() > 0) || !std::isfinite(box.diagonal())) {
    return fail("degenerate bounding box", h.offset());
  }
  std::uint8_t dcode = static_cast<std::uint8_t>(flags >> kDirectionShift);
  if ((version == 1 && !h.u8(&dcode)) || dcode > 6) return fail("bad direction", h.offset());
  if (dcode == 6) {
    if (!h.f64(&s.direction.x) || !h.f64(&s.direction.y) || !h.f64(&s.direction.z) ||
        std::abs(norm(s.direction) - 1) > 1e-9) {
      return fail("bad direction", h.offset());
    }
  } else {
    s.direction = direction_of_code(dcode);
  }
  const Grid grid(box, s.direction, bits);
  s.bits = bits;
  std::uint64_t level_count = 0;
  std::uint8_t level_mode = (flags >> kLevelModeShift) & 3u;
  if (!h.varint(&level_count) || level_count > kMaxPointsPerByte * (h.remaining() + 1) ||
      (version == 1 && !h.u8(&level_mode)) || level_mode > 2 ||
      (level_mode != 2 && level_count > h.remaining())) {
    return fail("bad level count", h.offset());
  }
  std::uint64_t level_gap = 0;
  if (level_mode == 2 && (!h.varint(&level_gap) || level_gap < 1 ||
                          level_gap > static_cast<std::uint64_t>(kTopLevel))) {
    return fail("bad level gap", h.offset());
  }
  const std::size_t level_stream_offset = h.offset();
  const std::string_view level_bytes = level_mode == 2 ? h.take(h.remaining()) : std::string_view();
  LevelModels level_models;
  const StreamEnd stream_end = version == 1 ? StreamEnd::kComplete : StreamEnd::kTrimmed;
  RangeDecoder level_rc(level_bytes, stream_end);
  std::int64_t previous_q = -1, previous_multiple = 1;
  for (std::uint64_t i = 0; i < level_count; ++i) {
    double level = 0;
    if (level_mode == 2) {
      const std::size_t at = level_stream_offset + level_rc.position();
      if (i == 0) {
        std::uint64_t q0 = 0;
        if (!level_models.first.decode_unsigned(level_rc, &q0) ||
            q0 > static_cast<std::uint64_t>(kTopLevel)) {
          return fail("bad level", at);
        }
        previous_q = static_cast<std::int64_t>(q0);
        if (version >= 2) {
          std::int64_t remainder = 0;
          if (!level_models.first_remainder.decode(level_rc, &remainder)) {
            return fail("bad level", at);
          }
          const auto half = static_cast<std::int64_t>(level_gap / 2);
          previous_q = previous_q * static_cast<std::int64_t>(level_gap) + half + remainder;
          if (previous_q < 0 || previous_q > kTopLevel) return fail("bad level", at);
        }
      } else {
        std::uint64_t multiple = 0;
        std::int64_t remainder = 0;
        if (!level_models.multiple.decode_unsigned(level_rc, &multiple,
                                                   IntegerModel::bucket_after(previous_multiple)) ||
            multiple > static_cast<std::uint64_t>(kTopLevel) ||
            !level_models.remainder.decode(level_rc, &remainder)) {
          return fail("bad level", at);
        }
        previous_multiple = static_cast<std::int64_t>(multiple);
        const std::int64_t d =
            static_cast<std::int64_t>(multiple) * static_cast<std::int64_t>(level_gap) + remainder;
        if (d < 1 || d > kTopLevel) return fail("levels not ascending", at);
        previous_q += d;
        if (previous_q > kTopLevel) return fail("bad level", at);
      }
      level = grid.h_min + static_cast<double>(previous_q) * level_step(grid);
    } else if (level_mode == 0) {
      if (!h.varint(&value) || value > (std::uint64_t{1} << kLevelBits)) {
        return fail("bad level", h.offset());
      }
      previous_q += static_cast<std::int64_t>(value) + 1;
      if (previous_q > (std::int64_t{1} << kLevelBits)) return fail("bad level", h.offset());
      level = grid.h_min + static_cast<double>(previous_q) * level_step(grid);
    } else if (!h.f64(&level)) {
      return fail("bad level", h.offset());
    }
    if (!s.levels.empty() && !(level > s.levels.back())) {
      return fail("levels not ascending", h.offset());
    }
    s.levels.push_back(level);
  }
  if (level_mode == 2 && level_rc.overrun())
    return fail("truncated levels", level_stream_offset + level_bytes.size());
  if (h.remaining() != 0) return fail("unexpected bytes in the header", h.offset());

  // Contours.
  ByteCursor c(payloads[1], payload_offsets[1]);
  const bool draco = (flags & kFlagDraco) != 0;
  // A v2 range-coded stream may end in up to kTrimmedZeroBytes bytes it omits.
  const std::size_t implicit_zero_bytes = version >= 2 && !draco ? kTrimmedZeroBytes : 0;
  // v2 interleaves the meta values with range-coded points (one coder).
  const bool merged_meta = version >= 2 && !draco;
  std::uint64_t contour_count = 0, total_points = 0, meta_length = 0;
  if (!c.varint(&contour_count) || !c.varint(&total_points) ||
      (!merged_meta && !c.varint(&meta_length))) {
    return fail("truncated contour counts", c.offset());
  }
  if (meta_length > c.remaining()) return fail("bad contour stream length", c.offset());
  const std::size_t meta_offset = c.offset();
  const std::string_view meta_bytes = c.take(static_cast<std::size_t>(meta_length));
  const std::size_t points_offset = c.offset();
  const std::string_view point_bytes = c.take(c.remaining());
  if (contour_count > kMaxItemsPerByte * ((merged_meta ? point_bytes : meta_bytes).size() + 1) ||
      contour_count * 3 > total_points ||
      total_points > kMaxPointsPerByte * (point_bytes.size() + 1 + implicit_zero_bytes) ||
      total_points > kMaxCount) {
    return fail("absurd contour or point count", payload_offsets[1]);
  }
  std::vector<std::int32_t> draco_xy;
  // Every contour's full-grid values, for reference prediction and implied arcs.
  std::vector<std::vector<std::int32_t>> decoded_xy;
  if (draco) {
    const std::string problem =
        draco_decode_points(point_bytes, static_cast<std::size_t>(total_points), &draco_xy);
    if (!problem.empty()) return fail(problem, points_offset);
  }
  {
    ContourModels m;
    RangeDecoder meta_rc(meta_bytes, stream_end), points(point_bytes, stream_end);
    RangeDecoder& meta = merged_meta ? points : meta_rc;
    const std::size_t meta_at = merged_meta ? points_offset : meta_offset;
    std::int64_t previous_level = 0, previous_count = 0, previous_shift = 0;
    std::array<std::int64_t, 2> previous_first{grid.max_q / 2, grid.max_q / 2};
    std::uint64_t points_left = total_points;
    std::size_t draco_index = 0;
    s.contours.reserve(static_cast<std::size_t>(contour_count));
    std::vector<std::int32_t> xy;
    std::int64_t previous_back = 0;
    for (std::uint64_t k = 0; k < contour_count; ++k) {
      std::int64_t level_delta = 0;
      std::uint64_t extra = 0;
      if (!m.level.decode(meta, &level_delta) ||
          !m.count.decode_unsigned(meta, &extra, IntegerModel::bucket_after(previous_count))) {
        return fail("truncated contour stream", meta_at + meta.position());
      }
      const std::int64_t level = previous_level + level_delta;
      if (level < 0 || static_cast<std::uint64_t>(level) >= s.levels.size()) {
        return fail("contour level out of range", meta_at + meta.position());
      }
      if (extra > points_left || extra + 3 > points_left) {
        return fail("contour point count exceeds the total", meta_at + meta.position());
      }
      previous_level = level;
      previous_count = static_cast<std::int64_t>(extra);
      std::uint64_t shift_value = 0;
      if (!m.shift.decode_unsigned(meta, &shift_value,
                                   IntegerModel::bucket_after(previous_shift)) ||
          shift_value >= bits) {
        return fail("bad contour grid shift", meta_at + meta.position());
      }
      const int shift = static_cast<int>(shift_value);
      previous_shift = shift;
      const std::int64_t max_w = grid.max_q >> shift;
      const std::size_t count = static_cast<std::size_t>(extra + 3);
      points_left -= count;
      xy.assign(2 * count, 0);
      if (draco) {
        std::copy_n(draco_xy.begin() + static_cast<std::ptrdiff_t>(2 * draco_index), 2 * count,
                    xy.begin());
        draco_index += count;
      } else {
        std::uint64_t back = 0;
        if (version >= 2 && (!m.reference.decode_unsigned(
                                 points, &back, IntegerModel::bucket_after(previous_back)) ||
                             back > k)) {
          return fail("bad reference contour", points_offset + points.position());
        }
        previous_back = static_cast<std::int64_t>(back);
        if (back > 0) {
          const int mode = static_cast<int>(decode_bit_tree(points, m.reference_mode));
          const ReferenceWalk walk{decoded_xy[static_cast<std::size_t>(k - back)], shift, mode};
          std::uint64_t start = 0;
          if (!m.start.decode_unsigned(points, &start) || start >= walk.size()) {
            return fail("bad reference vertex", points_offset + points.position());
          }
          std::size_t j = static_cast<std::size_t>(start);
          std::array<std::int64_t, 2> offset{0, 0}, last_residual{0, 0};
          std::int64_t previous_advance = 1;
          for (std::size_t i = 0; i < count; ++i) {
            if (i > 0) {
              std::uint64_t by = 0;
              if (!m.advance.decode_unsigned(points, &by,
                                             IntegerModel::bucket_after(previous_advance)) ||
                  by >= walk.size()) {
                return fail("bad reference advance", points_offset + points.position());
              }
              previous_advance = static_cast<std::int64_t>(by);
              j = walk.advance(j, static_cast<std::size_t>(by));
            }
            std::array<std::int64_t, 2> r{0, 0};
            for (int a = 0; a < 2; ++a) {
              if (!m.residual[a].decode(points, &r[a], residual_bucket(last_residual))) {
                return fail("truncated point stream", points_offset + points.position());
              }
              last_residual[a] = r[a];
            }
            const auto d = walk.tangent_frame(j).from_frame(r);
            for (int a = 0; a < 2; ++a) {
              const std::int64_t v = walk.vertex(j, a) + offset[a] + d[a];
              if (v < 0 || v > max_w) {
                return fail("point off the grid", points_offset + points.position());
              }
              xy[2 * i + a] = static_cast<std::int32_t>(v);
            }
            if (mode & kReferenceDisplaced) {
              offset = {xy[2 * i] - walk.vertex(j, 0), xy[2 * i + 1] - walk.vertex(j, 1)};
            }
          }
          for (int a = 0; a < 2; ++a) previous_first[a] = std::int64_t{xy[a]} << shift;
        } else {
          const int predictor = version == 1
                                    ? points.decode_bit(m.predictor[1])
                                    : static_cast<int>(decode_bit_tree(points, m.predictor));
          const PolygonTurn turn(count);
          for (int a = 0; a < 2; ++a) {
            std::int64_t r = 0;
            if (!m.first[a].decode(points, &r)) {
              return fail("truncated point stream", points_offset + points.position());
            }
            const std::int64_t v = (previous_first[a] >> shift) + r;
            if (v < 0 || v > max_w) {
              return fail("point off the grid", points_offset + points.position());
            }
            previous_first[a] = v << shift;
            xy[a] = static_cast<std::int32_t>(v);
          }
          std::array<std::int64_t, 2> last_residual{0, 0};
          for (std::size_t i = 1; i < count; ++i) {
            std::array<std::int64_t, 2> r{0, 0};
            for (int a = 0; a < 2; ++a) {
              if (!m.residual[a].decode(points, &r[a], residual_bucket(last_residual))) {
                return fail("truncated point stream", points_offset + points.position());
              }
              last_residual[a] = r[a];
            }
            // v1 codes residuals on the x and y axes; v2 in the edge's frame.
            const PointPrediction predicted = predict_point(xy.data(), i, predictor, turn);
            const auto d = version == 1 ? r : predicted.frame.from_frame(r);
            for (int a = 0; a < 2; ++a) {
              const std::int64_t v = predicted.point[a] + d[a];
              if (v < 0 || v > max_w) {
                return fail("point off the grid", points_offset + points.position());
              }
              xy[2 * i + a] = static_cast<std::int32_t>(v);
            }
          }
        }
      }
      SketchContour contour;
      contour.level = static_cast<std::uint32_t>(level);
      contour.points.resize(count);
      for (std::size_t i = 0; i < count; ++i) {
        if (xy[2 * i] < 0 || xy[2 * i] > max_w || xy[2 * i + 1] < 0 || xy[2 * i + 1] > max_w) {
          return fail("point off the grid", points_offset);
        }
        xy[2 * i] <<= shift;
        xy[2 * i + 1] <<= shift;
        contour.points[i] = {grid.dequantize(xy[2 * i], grid.u_min),
                             grid.dequantize(xy[2 * i + 1], grid.v_min)};
      }
      s.contours.push_back(std::move(contour));
      decoded_xy.push_back(xy);
    }
    if (meta.overrun()) return fail("truncated contour stream", meta_at + meta.position());
    if (!draco && points.overrun())
      return fail("truncated point stream", points_offset + point_bytes.size());
    if (points_left != 0) return fail("point counts do not add up", meta_offset);
  }

  // Graph.
  ByteCursor g(payloads[2], payload_offsets[2]);
  std::uint64_t node_count = 0, arc_count = 0;
  if (!g.varint(&node_count) || !g.varint(&arc_count)) return fail("truncated graph", g.offset());
  const std::size_t graph_offset = g.offset();
  const std::string_view graph_bytes = g.take(g.remaining());
  if (node_count > kMaxItemsPerByte * (graph_bytes.size() + 1) ||
      arc_count >
          (version == 1 ? kMaxItemsPerByte : kMaxImpliedArcsPerByte) * (graph_bytes.size() + 1)) {
    return fail("absurd node or arc count", payload_offsets[2]);
  }
  {
    GraphModels m;
    RangeDecoder rc(graph_bytes, stream_end);
    const auto at = [&] { return graph_offset + rc.position(); };
    std::int64_t next_new = 0, previous_component = 0, previous_rep_shift = 0;
    s.nodes.reserve(static_cast<std::size_t>(node_count));
    for (std::uint64_t k = 0; k < node_count; ++k) {
      SketchNode n;
      const unsigned type = decode_bit_tree(rc, m.type);
      if (type > 5) return fail("bad node type", at());
      const unsigned extremum = decode_bit_tree(rc, m.extremum[version == 1 ? 0 : type]);
      if (extremum > 2) return fail("bad node type", at());
      n.type = static_cast<NodeType>(type);
      n.extremum = static_cast<ExtremumKind>(extremum);
      std::int64_t delta = 0;
      if (!m.component.decode(rc, &delta)) return fail("truncated graph", at());
      const std::int64_t component = previous_component + delta;
      if (component < 0 ||
          (components > 0 && static_cast<std::uint64_t>(component) >= components) ||
          (components == 0 && component != 0)) {
        return fail("node component out of range", at());
      }
      previous_component = component;
      n.component = static_cast<std::uint32_t>(component);
      std::uint64_t degree = 0;
      if (!m.degree.decode_unsigned(rc, &degree) || degree > s.contours.size()) {
        return fail("bad node degree", at());
      }
      for (std::uint64_t i = 0; i < degree; ++i) {
        if (!m.index.decode(rc, &delta)) return fail("truncated graph", at());
        const std::int64_t index = next_new + delta;
        if (index < 0 || static_cast<std::uint64_t>(index) >= s.contours.size()) {
          return fail("node contour out of range", at());
        }
        n.contours.push_back(static_cast<std::uint32_t>(index));
        next_new = std::max(next_new, index + 1);
      }
      const auto predicted = representative_prediction(s, n, grid);
      int shift = 0;
      if (version >= 2) {
        std::uint64_t shift_value = 0;
        if (!m.rep_shift.decode_unsigned(rc, &shift_value,
                                         IntegerModel::bucket_after(previous_rep_shift)) ||
            shift_value >= bits) {
          return fail("bad representative grid shift", at());
        }
        shift = static_cast<int>(shift_value);
        previous_rep_shift = shift;
      }
      std::int64_t q[3];
      for (int a = 0; a < 3; ++a) {
        if (!m.rep[a].decode(rc, &delta, version == 1 ? 0 : representative_bucket(n))) {
          return fail("truncated graph", at());
        }
        const std::int64_t w = shifted_prediction(predicted[a], shift) + delta;
        if (w < 0 || w > (grid.max_q >> shift)) return fail("representative off the grid", at());
        q[a] = w << shift;
      }
      n.representative = {grid.dequantize(q[0], grid.box_min.x),
                          grid.dequantize(q[1], grid.box_min.y),
                          grid.dequantize(q[2], grid.box_min.z)};
      s.nodes.push_back(std::move(n));
    }
    if (version >= 2 && rc.decode_bit(m.implied_arcs) == 1) {
      ImpliedArcModels am;
      DecodedArcChoices choices(rc, am, s.contours.size());
      if (!implied_arcs(s, contour_places(s, decoded_xy), choices, &s.arcs) ||
          s.arcs.size() != arc_count) {
        return fail("bad implied arcs", at());
      }
    }
    std::int64_t previous_lower = 0;
    s.arcs.reserve(static_cast<std::size_t>(arc_count));
    for (std::uint64_t k = s.arcs.size(); k < arc_count; ++k) {
      SketchArc a;
      std::int64_t delta = 0, delta_upper = 0;
      if (!m.arc_lower.decode(rc, &delta) || !m.arc_upper.decode(rc, &delta_upper)) {
        return fail("truncated graph", at());
      }
      const std::int64_t lower = previous_lower + delta, upper = lower + delta_upper;
      if (lower < 0 || upper < 0 || static_cast<std::uint64_t>(lower) >= s.nodes.size() ||
          static_cast<std::uint64_t>(upper) >= s.nodes.size()) {
        return fail("arc node out of range", at());
      }
      previous_lower = lower;
      a.lower_node = static_cast<std::uint32_t>(lower);
      a.upper_node = static_cast<std::uint32_t>(upper);
      std::uint64_t degree = 0;
      if (!m.arc_degree.decode_unsigned(rc, &degree) || degree > s.contours.size()) {
        return fail("bad arc length", at());
      }
      std::int64_t previous =
          s.nodes[a.lower_node].contours.empty() ? 0 : s.nodes[a.lower_node].contours.front();
      for (std::uint64_t i = 0; i < degree; ++i) {
        if (!m.arc_index.decode(rc, &delta)) return fail("truncated graph", at());
        const std::int64_t index = previous + delta;
        if (index < 0 || static_cast<std::uint64_t>(index) >= s.contours.size()) {
          return fail("arc contour out of range", at());
        }
        a.contours.push_back(static_cast<std::uint32_t>(index));
        previous = index;
      }
      s.arcs.push_back(std::move(a));
    }
    if (rc.overrun()) return fail("truncated graph", graph_offset + graph_bytes.size());
  }

  if (info != nullptr) {
    info->version = version;
    info->bits = bits;
    info->draco = draco;
    info->total_bytes = bytes.size();
    info->contours = s.contours.size();
    info->points = static_cast<std::size_t>(total_points);
    // Report the point stream apart from the rest of the contour section.
    sizes[1].bytes -= point_bytes.size();
    sizes.insert(sizes.begin() + 2, {draco ? "points (draco)" : "points", point_bytes.size()});
    info->sections = sizes;
  }
  return s;
}

}  // namespace ergc::container
