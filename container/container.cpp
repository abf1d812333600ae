#include "container/container.h"

#include <cstring>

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
};

//! The name ContainerInfo gives the point stream.
const char* point_stream_name(bool draco) { return draco ? "points (draco)" : "points"; }

}  // namespace

bool has_erg_magic(std::string_view bytes) {
  return bytes.size() >= 4 && std::memcmp(bytes.data(), kErgMagic, 4) == 0;
}

Expected<std::string> encode_sketch(const Sketch& input, bool draco, ContainerInfo* info) {
  ERGC_RETURN_IF_ERROR(check_sketch(input));
  const QuantizationGrid grid(input.original.bounding_box, input.direction, input.bits);
  const std::vector<std::int64_t> levels_on_grid = quantized_levels(input.levels, grid);
  std::vector<point_prediction::QuantizedContour> quantized;
  const Sketch s = snap_to_grid(input, grid, levels_on_grid, &quantized);

  auto contours = write_contours(quantized, grid, s.bits, draco);
  if (!contours) return contours.status();
  std::string out(kErgMagic, 4);
  out.push_back(static_cast<char>(kErgVersion));
  std::vector<SectionSize> sizes;
  const auto add = [&](const char* name, std::string_view payload) {
    const std::size_t before = out.size();
    put_section(out, payload);
    sizes.push_back({name, out.size() - before});
  };
  add("header", write_header(s, levels_on_grid, draco));
  add("contours", contours->bytes);
  // Report the point stream apart from the rest of the contour section.
  sizes.back().bytes -= contours->point_stream_bytes;
  sizes.push_back({point_stream_name(draco), contours->point_stream_bytes});
  add("graph", write_graph(s, grid, quantized));

  if (info != nullptr) {
    std::size_t points = 0;
    for (const auto& c : quantized) points += c.xy.size() / 2;
    info->version = kErgVersion;
    info->bits = s.bits;
    info->draco = draco;
    info->total_bytes = out.size();
    info->contours = s.contours.size();
    info->points = points;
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
  const auto version = read_prefix(bytes, fail);
  if (!version) return version.status();
  // All framing and checksums are checked before any payload is parsed.
  auto sections = read_sections(bytes, *version, fail);
  if (!sections) return sections.status();
  const VersionReaders& read = kReaders[*version - 1];

  Sketch s;
  const auto header = read.header(sections->header, fail, &s);
  if (!header) return header.status();
  auto contours = read.contours(sections->contours, s, *header, fail);
  if (!contours) return contours.status();
  s.contours = std::move(contours->contours);
  ERGC_RETURN_IF_ERROR(read.graph(sections->graph, contours->grid_values, fail, &s));

  if (info != nullptr) {
    info->version = *version;
    info->bits = s.bits;
    info->draco = header->draco_points;
    info->total_bytes = bytes.size();
    info->contours = s.contours.size();
    info->points = contours->points;
    // Report the point stream apart from the rest of the contour section.
    std::vector<SectionSize>& sizes = sections->sizes;
    sizes[1].bytes -= contours->point_stream_bytes;
    sizes.insert(sizes.begin() + 2,
                 {point_stream_name(header->draco_points), contours->point_stream_bytes});
    info->sections = sizes;
  }
  return s;
}

}  // namespace ergc::container
