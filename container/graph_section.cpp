#include "container/graph_section.h"

#include <algorithm>
#include <array>

#include "container/entropy_coder.h"
#include "container/format_bounds.h"
#include "container/implied_arcs.h"

namespace ergc::container {
namespace {

using namespace arc_coding;
using namespace point_prediction;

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
                                                      const QuantizationGrid& grid) {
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

// ---------------------------------------------------------------------------
// Writing (version 2).

void write_nodes(RangeEncoder& rc, GraphModels& m, const Sketch& s, const QuantizationGrid& grid) {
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
    // The representative's grid shift (the encoder moves it onto the
    // contours' coarse grid), then the residuals on that grid.
    const int shift =
        common_shift({static_cast<std::int32_t>(q[0]), static_cast<std::int32_t>(q[1]),
                      static_cast<std::int32_t>(q[2])},
                     s.bits - 1);
    m.rep_shift.encode_unsigned(rc, static_cast<std::uint64_t>(shift),
                                IntegerModel::bucket_after(previous_rep_shift));
    previous_rep_shift = shift;
    for (int a = 0; a < 3; ++a) {
      m.rep[a].encode(rc, (q[a] >> shift) - shifted_prediction(predicted[a], shift),
                      representative_bucket(n));
    }
  }
}

//! The choices that make the nodes imply the sketch's arcs; false (and
//! nothing written but the flag) when they do not give its arcs in order.
bool write_implied_arcs(RangeEncoder& rc, GraphModels& m, const Sketch& s,
                        const std::vector<QuantizedContour>& quantized) {
  std::vector<std::vector<std::int32_t>> grid_xy;
  for (const QuantizedContour& c : quantized) grid_xy.push_back(c.xy);
  RecordedArcChoices recorded(s.arcs);
  std::vector<SketchArc> implied;
  const bool use_implied =
      implied_arcs(s, contour_places(s, grid_xy), recorded, &implied) && same_arcs(implied, s.arcs);
  rc.encode_bit(m.implied_arcs, use_implied ? 1 : 0);
  if (!use_implied) return false;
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
  return true;
}

void write_explicit_arcs(RangeEncoder& rc, GraphModels& m, const Sketch& s) {
  std::int64_t previous_lower = 0;
  for (const SketchArc& a : s.arcs) {
    m.arc_lower.encode(rc, static_cast<std::int64_t>(a.lower_node) - previous_lower);
    m.arc_upper.encode(rc, static_cast<std::int64_t>(a.upper_node) - a.lower_node);
    previous_lower = a.lower_node;
    m.arc_degree.encode_unsigned(rc, a.contours.size());
    std::int64_t previous = a.lower_node < s.nodes.size() && !s.nodes[a.lower_node].contours.empty()
                                ? s.nodes[a.lower_node].contours.front()
                                : 0;
    for (std::uint32_t c : a.contours) {
      m.arc_index.encode(rc, static_cast<std::int64_t>(c) - previous);
      previous = c;
    }
  }
}

// ---------------------------------------------------------------------------
// Reading.

//! The graph stream as the reader walks it, with what each value is coded
//! against; the node and arc fields in stream order.
class GraphReader {
 public:
  GraphReader(std::string_view bytes, std::size_t offset, StreamEnd stream_end, const FailAt& fail,
              Sketch* sketch)
      : rc_(bytes, stream_end),
        offset_(offset),
        bytes_(bytes.size()),
        fail_(fail),
        s_(*sketch),
        grid_(sketch->original.bounding_box, sketch->direction, sketch->bits) {}

  std::size_t at() const { return offset_ + rc_.position(); }

  Status read_type(SketchNode* n) {
    const unsigned type = decode_bit_tree(rc_, m_.type);
    if (type > 5) return fail_("bad node type", at());
    n->type = static_cast<NodeType>(type);
    return Status::ok();
  }

  //! The extremum side, coded with extremum tree `tree`.
  Status read_extremum(std::size_t tree, SketchNode* n) {
    const unsigned extremum = decode_bit_tree(rc_, m_.extremum[tree]);
    if (extremum > 2) return fail_("bad node type", at());
    n->extremum = static_cast<ExtremumKind>(extremum);
    return Status::ok();
  }

  Status read_component(SketchNode* n) {
    std::int64_t delta = 0;
    if (!m_.component.decode(rc_, &delta)) return fail_("truncated graph", at());
    const std::int64_t component = previous_component_ + delta;
    const std::size_t components = s_.original.components();
    if (component < 0 || (components > 0 && static_cast<std::uint64_t>(component) >= components) ||
        (components == 0 && component != 0)) {
      return fail_("node component out of range", at());
    }
    previous_component_ = component;
    n->component = static_cast<std::uint32_t>(component);
    return Status::ok();
  }

  Status read_contours(SketchNode* n) {
    std::uint64_t degree = 0;
    if (!m_.degree.decode_unsigned(rc_, &degree) || degree > s_.contours.size()) {
      return fail_("bad node degree", at());
    }
    for (std::uint64_t i = 0; i < degree; ++i) {
      std::int64_t delta = 0;
      if (!m_.index.decode(rc_, &delta)) return fail_("truncated graph", at());
      const std::int64_t index = next_new_ + delta;
      if (index < 0 || static_cast<std::uint64_t>(index) >= s_.contours.size()) {
        return fail_("node contour out of range", at());
      }
      n->contours.push_back(static_cast<std::uint32_t>(index));
      next_new_ = std::max(next_new_, index + 1);
    }
    return Status::ok();
  }

  //! v2: the representative's grid shift.
  Status read_representative_shift(int* shift) {
    std::uint64_t value = 0;
    if (!m_.rep_shift.decode_unsigned(rc_, &value,
                                      IntegerModel::bucket_after(previous_rep_shift_)) ||
        value >= static_cast<std::uint64_t>(s_.bits)) {
      return fail_("bad representative grid shift", at());
    }
    *shift = static_cast<int>(value);
    previous_rep_shift_ = *shift;
    return Status::ok();
  }

  //! The representative on the grid of 2^shift steps, residuals in `bucket`.
  Status read_representative(int shift, int bucket, SketchNode* n) {
    const auto predicted = representative_prediction(s_, *n, grid_);
    std::int64_t q[3];
    for (int a = 0; a < 3; ++a) {
      std::int64_t delta = 0;
      if (!m_.rep[a].decode(rc_, &delta, bucket)) return fail_("truncated graph", at());
      const std::int64_t w = shifted_prediction(predicted[a], shift) + delta;
      if (w < 0 || w > (grid_.max_q >> shift)) return fail_("representative off the grid", at());
      q[a] = w << shift;
    }
    n->representative = {grid_.dequantize(q[0], grid_.box_min.x),
                         grid_.dequantize(q[1], grid_.box_min.y),
                         grid_.dequantize(q[2], grid_.box_min.z)};
    return Status::ok();
  }

  //! v2: whether the arcs are implied; if so, reads their choices.
  Status read_implied_arcs(const std::vector<std::vector<std::int32_t>>& grid_values,
                           std::uint64_t arc_count) {
    if (rc_.decode_bit(m_.implied_arcs) != 1) return Status::ok();
    ImpliedArcModels am;
    DecodedArcChoices choices(rc_, am, s_.contours.size());
    if (!implied_arcs(s_, contour_places(s_, grid_values), choices, &s_.arcs) ||
        s_.arcs.size() != arc_count) {
      return fail_("bad implied arcs", at());
    }
    return Status::ok();
  }

  //! The arcs not implied, up to `arc_count` in all.
  Status read_explicit_arcs(std::uint64_t arc_count) {
    std::int64_t previous_lower = 0;
    s_.arcs.reserve(static_cast<std::size_t>(arc_count));
    for (std::uint64_t k = s_.arcs.size(); k < arc_count; ++k) {
      SketchArc a;
      std::int64_t delta = 0, delta_upper = 0;
      if (!m_.arc_lower.decode(rc_, &delta) || !m_.arc_upper.decode(rc_, &delta_upper)) {
        return fail_("truncated graph", at());
      }
      const std::int64_t lower = previous_lower + delta, upper = lower + delta_upper;
      if (lower < 0 || upper < 0 || static_cast<std::uint64_t>(lower) >= s_.nodes.size() ||
          static_cast<std::uint64_t>(upper) >= s_.nodes.size()) {
        return fail_("arc node out of range", at());
      }
      previous_lower = lower;
      a.lower_node = static_cast<std::uint32_t>(lower);
      a.upper_node = static_cast<std::uint32_t>(upper);
      std::uint64_t degree = 0;
      if (!m_.arc_degree.decode_unsigned(rc_, &degree) || degree > s_.contours.size()) {
        return fail_("bad arc length", at());
      }
      std::int64_t previous =
          s_.nodes[a.lower_node].contours.empty() ? 0 : s_.nodes[a.lower_node].contours.front();
      for (std::uint64_t i = 0; i < degree; ++i) {
        if (!m_.arc_index.decode(rc_, &delta)) return fail_("truncated graph", at());
        const std::int64_t index = previous + delta;
        if (index < 0 || static_cast<std::uint64_t>(index) >= s_.contours.size()) {
          return fail_("arc contour out of range", at());
        }
        a.contours.push_back(static_cast<std::uint32_t>(index));
        previous = index;
      }
      s_.arcs.push_back(std::move(a));
    }
    return Status::ok();
  }

  //! Fails when the stream needed more bytes than it has.
  Status finish() const {
    if (rc_.overrun()) return fail_("truncated graph", offset_ + bytes_);
    return Status::ok();
  }

 private:
  RangeDecoder rc_;
  std::size_t offset_, bytes_;
  const FailAt& fail_;
  Sketch& s_;
  QuantizationGrid grid_;
  GraphModels m_;
  std::int64_t next_new_ = 0, previous_component_ = 0, previous_rep_shift_ = 0;
};

//! The node and arc counts, bounded by the stream's bytes (`arcs_per_byte`
//! per byte for the arcs), and the stream after them.
struct GraphCounts {
  std::uint64_t nodes = 0, arcs = 0;
  std::string_view stream;
  std::size_t stream_offset = 0;
};

Expected<GraphCounts> read_graph_counts(const Section& section, std::uint64_t arcs_per_byte,
                                        const FailAt& fail) {
  ByteCursor g = section.cursor();
  GraphCounts counts;
  if (!g.varint(&counts.nodes) || !g.varint(&counts.arcs)) {
    return fail("truncated graph", g.offset());
  }
  counts.stream_offset = g.offset();
  counts.stream = g.take(g.remaining());
  if (counts.nodes > kMaxItemsPerByte * (counts.stream.size() + 1) ||
      counts.arcs > arcs_per_byte * (counts.stream.size() + 1)) {
    return fail("absurd node or arc count", section.offset);
  }
  return counts;
}

}  // namespace

std::string write_graph(const Sketch& s, const QuantizationGrid& grid,
                        const std::vector<QuantizedContour>& quantized) {
  std::string graph;
  put_varint(graph, s.nodes.size());
  put_varint(graph, s.arcs.size());
  GraphModels m;
  RangeEncoder rc;
  write_nodes(rc, m, s, grid);
  if (!write_implied_arcs(rc, m, s, quantized)) write_explicit_arcs(rc, m, s);
  return graph + rc.finish();
}

// v1 has no implied arcs, so it needs no grid values.
Status read_graph_v1(const Section& section, const std::vector<std::vector<std::int32_t>>&,
                     const FailAt& fail, Sketch* sketch) {
  auto counts = read_graph_counts(section, kMaxItemsPerByte, fail);
  if (!counts) return counts.status();
  GraphReader r(counts->stream, counts->stream_offset, StreamEnd::kComplete, fail, sketch);
  sketch->nodes.reserve(static_cast<std::size_t>(counts->nodes));
  for (std::uint64_t k = 0; k < counts->nodes; ++k) {
    SketchNode n;
    ERGC_RETURN_IF_ERROR(r.read_type(&n));
    ERGC_RETURN_IF_ERROR(r.read_extremum(0, &n));  // one tree for every type
    ERGC_RETURN_IF_ERROR(r.read_component(&n));
    ERGC_RETURN_IF_ERROR(r.read_contours(&n));
    ERGC_RETURN_IF_ERROR(r.read_representative(/*shift=*/0, /*bucket=*/0, &n));
    sketch->nodes.push_back(std::move(n));
  }
  ERGC_RETURN_IF_ERROR(r.read_explicit_arcs(counts->arcs));
  return r.finish();
}

Status read_graph_v2(const Section& section,
                     const std::vector<std::vector<std::int32_t>>& grid_values, const FailAt& fail,
                     Sketch* sketch) {
  auto counts = read_graph_counts(section, kMaxImpliedArcsPerByte, fail);
  if (!counts) return counts.status();
  GraphReader r(counts->stream, counts->stream_offset, StreamEnd::kTrimmed, fail, sketch);
  sketch->nodes.reserve(static_cast<std::size_t>(counts->nodes));
  for (std::uint64_t k = 0; k < counts->nodes; ++k) {
    SketchNode n;
    ERGC_RETURN_IF_ERROR(r.read_type(&n));
    ERGC_RETURN_IF_ERROR(r.read_extremum(static_cast<std::size_t>(n.type), &n));
    ERGC_RETURN_IF_ERROR(r.read_component(&n));
    ERGC_RETURN_IF_ERROR(r.read_contours(&n));
    int shift = 0;
    ERGC_RETURN_IF_ERROR(r.read_representative_shift(&shift));
    ERGC_RETURN_IF_ERROR(r.read_representative(shift, representative_bucket(n), &n));
    sketch->nodes.push_back(std::move(n));
  }
  ERGC_RETURN_IF_ERROR(r.read_implied_arcs(grid_values, counts->arcs));
  ERGC_RETURN_IF_ERROR(r.read_explicit_arcs(counts->arcs));
  return r.finish();
}

}  // namespace ergc::container
