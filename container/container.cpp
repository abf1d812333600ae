#include "container/container.h"

#include <algorithm>
#include <cstring>

#include "container/chunks.h"
#include "container/contour_section.h"
#include "container/framing.h"
#include "container/graph_section.h"
#include "container/grid_snap.h"
#include "container/header_section.h"
#include "container/sketch_check.h"
#include "core/quantization_grid.h"

namespace ergc::container {
namespace {

//! The section readers of one format version.
struct VersionReaders {
  Expected<Header> (*header)(const Section&, const FailAt&, Sketch*);
  Expected<DecodedContours> (*contours)(const Section&, const Sketch&, const Header&,
                                        const FailAt&);
  Status (*graph)(const Section&, const std::vector<std::vector<std::int32_t>>&, const FailAt&,
                  Sketch*);
};

//! Indexed by version - 1.
constexpr VersionReaders kReaders[kErgVersion] = {
    {read_header_v1, read_contours_v1, read_graph_v1},
    {read_header_v2, read_contours_v2, read_graph_v2},
    {read_header_v3, read_contours_v2, read_graph_v2},
    {read_header_v4, read_contours_v2, read_graph_v2},
    {read_header_v4, read_contours_v2, read_graph_v2},  // v4's layout, v5's ring rule
};

//! The name ContainerInfo gives the point stream.
const char* point_stream_name(bool draco) { return draco ? "points (draco)" : "points"; }

//! The distances of the prefix of chunks 0..k of `s` (k < the chunk count).
PrefixError prefix_error(const Sketch& s, std::size_t k) {
  if (k < s.prefix_errors.size()) return s.prefix_errors[k];
  return {s.error.hausdorff_rel, s.error.mean_rel};
}

//! Every chunk's end in the file and measured error.
std::vector<ChunkInfo> chunk_infos(const std::vector<std::size_t>& ends, const Sketch& s) {
  std::vector<ChunkInfo> chunks;
  for (std::size_t k = 0; k < ends.size(); ++k) {
    const PrefixError e = prefix_error(s, k);
    chunks.push_back({ends[k], e.hausdorff_rel, e.mean_rel});
  }
  return chunks;
}

//! Reads refinement chunk `k` (1-based) onto `s`: its contours appended,
//! each inserted on its arc.
Status read_chunk(const Section& section, std::uint32_t k, const Header& header, const FailAt& fail,
                  ContourCoderState& state, DecodedContours* contours, Sketch* s) {
  std::vector<std::uint32_t> arcs;
  ERGC_RETURN_IF_ERROR(read_refinement_v4(section, *s, header, fail, state, contours, &arcs));
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    const auto index = static_cast<std::uint32_t>(s->contours.size());
    SketchContour& c = s->contours.emplace_back(std::move(contours->contours[i]));
    c.chunk = k;
    // Sorted by arc, then level: one order per chunk, so bytes round-trip.
    if (i > 0 && arcs[i] == arcs[i - 1] && !(c.level > s->contours[index - 1].level)) {
      return fail("sections of a chunk out of order", section.offset);
    }
    if (!insert_section(s, arcs[i], index)) return fail("a section off its arc", section.offset);
  }
  contours->contours.clear();
  return Status::ok();
}

}  // namespace

bool has_erg_magic(std::string_view bytes) {
  return bytes.size() >= 4 && std::memcmp(bytes.data(), kErgMagic, 4) == 0;
}

Expected<std::string> encode_sketch(const Sketch& input, bool draco, ContainerInfo* info,
                                    int version) {
  if (version != 3 && version != kErgVersion) {
    return usage_error("the container writer writes format version 3 or " +
                       std::to_string(kErgVersion) + ", not " + std::to_string(version));
  }
  ERGC_RETURN_IF_ERROR(check_sketch(input));
  ERGC_RETURN_IF_ERROR(check_chunks(input));
  if (version < 4 && chunk_count(input) > 1) {
    return usage_error("format version 3 holds a sketch of one chunk only");
  }
  // Version 5 differs from 4 only in the decoder's ring rule (Sketch::
  // split_rings_at_target), which a sketch read from version 4 must keep.
  if (version == kErgVersion && !input.split_rings_at_target) version = 4;
  const ChunkedSketch ordered = order_by_chunk(input);
  const QuantizationGrid grid(input.original.bounding_box, input.direction, input.bits);
  const std::vector<std::int64_t> levels_on_grid = quantized_levels(input.levels, grid);
  std::vector<point_prediction::QuantizedContour> quantized;
  const Sketch s = snap_to_grid(ordered.sketch, grid, levels_on_grid, &quantized);
  const std::size_t base_contours = ordered.chunk_starts[1];
  const Sketch base = base_chunk(s, base_contours);
  const std::vector<point_prediction::QuantizedContour> base_quantized(
      quantized.begin(), quantized.begin() + static_cast<std::ptrdiff_t>(base_contours));

  // The coder's state runs on from chunk to chunk.
  ContourCoderState state(grid);
  auto contours = write_contours(base_quantized, grid, s.bits, draco, &state);
  if (!contours) return contours.status();
  std::string out(kErgMagic, 4);
  out.push_back(static_cast<char>(version));
  std::vector<SectionSize> sizes;
  const auto add = [&](const std::string& name, std::string_view payload,
                       std::string_view covered = {}) {
    const std::size_t before = out.size();
    put_section(out, payload, covered);
    sizes.push_back({name, out.size() - before});
  };
  const std::string prefix = out;  // a copy: `out` grows while the CRC is taken
  add("header", write_header(s, levels_on_grid, draco, version),
      header_crc_prefix(prefix, version));
  add("contours", contours->bytes);
  // Report the point stream apart from the rest of the contour section.
  sizes.back().bytes -= contours->point_stream_bytes;
  sizes.push_back({point_stream_name(draco), contours->point_stream_bytes});
  add("graph", write_graph(base, grid, base_quantized));
  std::vector<std::size_t> chunk_ends{out.size()};
  for (std::size_t k = 1; k < ordered.chunks(); ++k) {
    const std::size_t first = ordered.chunk_starts[k], end = ordered.chunk_starts[k + 1];
    const std::size_t offset = first - base_contours;
    const std::vector<std::uint32_t> arcs(ordered.refined_arcs.begin() + offset,
                                          ordered.refined_arcs.begin() + (end - base_contours));
    auto chunk = write_refinement(quantized, first, end, arcs, s.bits, draco, state);
    if (!chunk) return chunk.status();
    add("chunk " + std::to_string(k), chunk->bytes);
    chunk_ends.push_back(out.size());
  }

  if (info != nullptr) {
    std::size_t points = 0;
    for (const auto& c : quantized) points += c.xy.size() / 2;
    info->version = version;
    info->bits = s.bits;
    info->draco = draco;
    info->total_bytes = out.size();
    info->contours = s.contours.size();
    info->points = points;
    info->sections = sizes;
    info->chunks = chunk_infos(chunk_ends, s);
    info->chunks_read = info->chunks.size();
    info->bytes_read = out.size();
  }
  return out;
}

Expected<Sketch> decode_sketch(std::string_view bytes, const std::string& name) {
  return decode_sketch(bytes, name, nullptr, 0);
}

Expected<Sketch> decode_sketch(std::string_view bytes, const std::string& name,
                               ContainerInfo* info) {
  return decode_sketch(bytes, name, info, 0);
}

Expected<Sketch> decode_sketch(std::string_view bytes, const std::string& name, ContainerInfo* info,
                               std::size_t max_bytes) {
  const FailAt fail(name);
  const auto version = read_prefix(bytes, fail);
  if (!version) return version.status();
  // All framing and checksums are checked before any payload is parsed.
  auto sections = read_sections(bytes, *version, fail);
  if (!sections) return sections.status();
  const VersionReaders& read = kReaders[*version - 1];

  Sketch s;
  s.split_rings_at_target = *version >= 5;
  const auto header = read.header(sections->header, fail, &s);
  if (!header) return header.status();
  const std::vector<Section>& chunks = sections->chunks;
  if (chunks.size() + 1 != header->chunks) {
    // Fewer: the file was cut at a chunk's end (all framing is whole).
    if (chunks.size() + 1 < header->chunks) {
      return fail("truncated: " + std::to_string(chunks.size() + 1) + " of " +
                      std::to_string(header->chunks) + " chunks",
                  bytes.size());
    }
    return fail("more chunks than the header's " + std::to_string(header->chunks),
                chunks[header->chunks - 1].offset);
  }
  // Where each chunk ends: its section's payload and CRC.
  std::vector<std::size_t> ends{sections->graph.offset + sections->graph.payload.size() + 4};
  for (const Section& c : chunks) ends.push_back(c.offset + c.payload.size() + 4);
  std::size_t used = ends.size();
  if (max_bytes > 0) {
    used = static_cast<std::size_t>(std::upper_bound(ends.begin(), ends.end(), max_bytes) -
                                    ends.begin());
    if (used == 0) {
      return usage_error(name + ": a budget of " + std::to_string(max_bytes) +
                         " bytes is below the " + std::to_string(ends[0]) +
                         " bytes of the first chunk");
    }
  }
  const std::vector<ChunkInfo> chunk_list = chunk_infos(ends, s);

  // Version 4: the coder's state runs on from chunk to chunk.
  ContourCoderState state(QuantizationGrid(s.original.bounding_box, s.direction, s.bits));
  auto contours = *version >= 4 ? read_contours_v2(sections->contours, s, *header, fail, state)
                                : read.contours(sections->contours, s, *header, fail);
  if (!contours) return contours.status();
  s.contours = std::move(contours->contours);
  contours->contours.clear();
  ERGC_RETURN_IF_ERROR(read.graph(sections->graph, contours->grid_values, fail, &s));
  const std::size_t point_stream_bytes = contours->point_stream_bytes;
  for (std::size_t k = 1; k < used; ++k) {
    ERGC_RETURN_IF_ERROR(read_chunk(chunks[k - 1], static_cast<std::uint32_t>(k), *header, fail,
                                    state, &*contours, &s));
  }
  if (used < ends.size() && s.error.max_error > 0) {
    // The prefix read is a sketch of its own, with its own distances.
    const PrefixError e = prefix_error(s, used - 1);
    s.error.hausdorff_rel = e.hausdorff_rel;
    s.error.mean_rel = e.mean_rel;
    s.prefix_errors.resize(used - 1);
  }

  if (info != nullptr) {
    info->version = *version;
    info->bits = s.bits;
    info->draco = header->draco_points;
    info->total_bytes = bytes.size();
    info->contours = s.contours.size();
    info->points = contours->points;
    // Report the point stream apart from the rest of the contour section.
    std::vector<SectionSize>& sizes = sections->sizes;
    sizes[1].bytes -= point_stream_bytes;
    sizes.insert(sizes.begin() + 2, {point_stream_name(header->draco_points), point_stream_bytes});
    info->sections = sizes;
    info->chunks = chunk_list;
    info->chunks_read = used;
    info->bytes_read = ends[used - 1];
  }
  return s;
}

}  // namespace ergc::container
