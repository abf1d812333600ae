#include "formats/stl_reader.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/byte_order.h"
#include "core/huge_pages.h"
#include "core/parse_error.h"
#include "formats/text_cursor.h"
#include "formats/vertex_welding.h"

namespace ergc::formats {
namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kTriangleBytes = 50;

bool starts_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && (TextCursor::is_blank(bytes[i]) || bytes[i] == '\n')) ++i;
  return bytes.substr(i, 5) == "solid";
}

bool is_text(std::string_view bytes) {
  for (const char c : bytes) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && c != '\n' && !TextCursor::is_blank(c)) return false;
  }
  return true;
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char c = a[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != b[i]) return false;
  }
  return true;
}

Expected<Mesh> read_binary(std::string_view bytes, const std::string& name, MeshReadInfo& info) {
  info.format = "binary STL";
  if (bytes.size() < kHeaderBytes + 4) {
    return parse_error(name, "binary STL shorter than its 84-byte header (" +
                                 std::to_string(bytes.size()) + " bytes)");
  }
  const std::uint64_t count = load_le<std::uint32_t>(bytes.data() + kHeaderBytes);
  const std::uint64_t needed = kHeaderBytes + 4 + count * kTriangleBytes;
  if (bytes.size() < needed) {
    const std::uint64_t complete = (bytes.size() - kHeaderBytes - 4) / kTriangleBytes;
    return parse_error_at_byte(name,
                               "file ends inside triangle " + std::to_string(complete) + " of " +
                                   std::to_string(count) + " (binary STL needs " +
                                   std::to_string(needed) + " bytes, has " +
                                   std::to_string(bytes.size()) + ")",
                               bytes.size());
  }
  if (count * 3 >= std::numeric_limits<VertexIndex>::max()) {
    return parse_error(name, "too many triangles (" + std::to_string(count) + ")");
  }
  Mesh mesh;
  resize_huge(mesh.triangles, static_cast<std::size_t>(count));
  VertexWelder welder(static_cast<std::size_t>(count) / 2 + 16);
  const char* facet = bytes.data() + kHeaderBytes + 4;
  for (std::size_t t = 0; t < count; ++t, facet += kTriangleBytes) {
    for (int corner = 0; corner < 3; ++corner) {
      const char* xyz = facet + 12 + 12 * corner;  // after the facet normal
      const Vec3 p{load_le<float>(xyz), load_le<float>(xyz + 4), load_le<float>(xyz + 8)};
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        return parse_error_at_byte(name,
                                   "triangle " + std::to_string(t) + " has a non-finite coordinate",
                                   static_cast<std::size_t>(xyz - bytes.data()));
      }
      mesh.triangles[t][static_cast<std::size_t>(corner)] = welder.add(p);
    }
  }
  mesh.positions = std::move(welder.positions());
  info.welded_vertices = welder.welded();
  info.polygons = static_cast<std::size_t>(count);
  return mesh;
}

Expected<Mesh> read_ascii(std::string_view bytes, const std::string& name, MeshReadInfo& info) {
  info.format = "ascii STL";
  TextCursor cursor(bytes);
  Mesh mesh;
  // A facet takes at least ~60 bytes of text.
  VertexWelder welder(bytes.size() / 128 + 16);
  reserve_huge(mesh.triangles, bytes.size() / 256);
  std::size_t facets = 0;

  auto expect = [&](std::string_view keyword) -> Status {
    cursor.skip_whitespace();
    const std::size_t line = cursor.line();
    if (cursor.at_end()) {
      return parse_error_at_line(name,
                                 "file ends inside facet " + std::to_string(facets) +
                                     " (expected '" + std::string(keyword) + "')",
                                 line);
    }
    const std::string_view token = cursor.next_token();
    if (!equals_ignoring_case(token, keyword)) {
      return parse_error_at_line(
          name, "expected '" + std::string(keyword) + "' but found " + quoted(token), line);
    }
    return Status::ok();
  };

  bool in_solid = false;
  for (;;) {
    cursor.skip_whitespace();
    if (cursor.at_end()) {
      if (in_solid) {
        return parse_error_at_line(name, "file ends before 'endsolid' (truncated?)", cursor.line());
      }
      break;
    }
    const std::size_t line = cursor.line();
    const std::string_view token = cursor.next_token();
    if (!in_solid) {
      if (!equals_ignoring_case(token, "solid")) {
        return parse_error_at_line(name, "expected 'solid' but found " + quoted(token), line);
      }
      in_solid = true;
      cursor.skip_line();  // the solid's name
      continue;
    }
    if (equals_ignoring_case(token, "endsolid")) {
      in_solid = false;
      cursor.skip_line();
      continue;
    }
    if (!equals_ignoring_case(token, "facet")) {
      return parse_error_at_line(name, "expected 'facet' or 'endsolid' but found " + quoted(token),
                                 line);
    }
    // "normal nx ny nz" (possibly "nan"s) is not needed: skip to "outer".
    for (int skipped = 0;; ++skipped) {
      cursor.skip_whitespace();
      const std::size_t word_line = cursor.line();
      if (cursor.at_end()) {
        return parse_error_at_line(
            name, "file ends inside facet " + std::to_string(facets) + " (expected 'outer')",
            word_line);
      }
      const std::string_view word = cursor.peek_token();
      if (equals_ignoring_case(word, "outer")) break;
      if (skipped == 4) {
        return parse_error_at_line(name, "expected 'outer' but found " + quoted(word), word_line);
      }
      cursor.next_token();
    }
    ERGC_RETURN_IF_ERROR(expect("outer"));
    ERGC_RETURN_IF_ERROR(expect("loop"));
    VertexIndex corners[3] = {0, 0, 0};
    std::size_t vertices = 0;
    for (;;) {
      cursor.skip_whitespace();
      const std::size_t vertex_line = cursor.line();
      if (cursor.at_end()) {
        return parse_error_at_line(name, "file ends inside facet " + std::to_string(facets),
                                   vertex_line);
      }
      const std::string_view word = cursor.next_token();
      if (equals_ignoring_case(word, "endloop")) break;
      if (!equals_ignoring_case(word, "vertex")) {
        return parse_error_at_line(name, "expected 'vertex' or 'endloop' but found " + quoted(word),
                                   vertex_line);
      }
      Vec3 p;
      double* coordinates[3] = {&p.x, &p.y, &p.z};
      for (double* coordinate : coordinates) {
        const std::string_view number = cursor.peek_token();
        const NumberResult result = cursor.read_double(coordinate);
        if (result != NumberResult::kOk) {
          return parse_error_at_line(name,
                                     "facet " + std::to_string(facets) +
                                         ": expected a coordinate but found " + quoted(number),
                                     vertex_line);
        }
        if (!std::isfinite(*coordinate)) {
          return parse_error_at_line(
              name, "facet " + std::to_string(facets) + " has a non-finite coordinate",
              vertex_line);
        }
      }
      if (vertices < 3) corners[vertices] = welder.add(p);
      ++vertices;
    }
    if (vertices != 3) {
      return parse_error_at_line(name,
                                 "facet " + std::to_string(facets) + " has " +
                                     std::to_string(vertices) + " vertices (STL facets have 3)",
                                 cursor.line());
    }
    ERGC_RETURN_IF_ERROR(expect("endfacet"));
    mesh.triangles.push_back({corners[0], corners[1], corners[2]});
    ++facets;
    if (welder.positions().size() >= std::numeric_limits<VertexIndex>::max() - 3) {
      return parse_error_at_line(name, "too many vertices", cursor.line());
    }
  }
  mesh.positions = std::move(welder.positions());
  info.welded_vertices = welder.welded();
  info.polygons = facets;
  return mesh;
}

}  // namespace

bool is_binary_stl(std::string_view bytes) {
  if (bytes.size() < kHeaderBytes + 4) return false;
  const std::uint64_t count = load_le<std::uint32_t>(bytes.data() + kHeaderBytes);
  const bool size_matches = kHeaderBytes + 4 + count * kTriangleBytes == bytes.size();
  if (!starts_with_solid(bytes)) return true;  // size is checked by the binary reader
  // An ascii file has no control bytes; a binary count below 2^24 has a zero byte.
  return size_matches && !is_text(bytes.substr(0, kHeaderBytes + 4));
}

Expected<Mesh> read_stl(std::string_view bytes, const std::string& name, MeshReadInfo& info) {
  if (bytes.empty()) return parse_error(name, "empty file");
  if (starts_with_solid(bytes)) {
    if (is_binary_stl(bytes)) return read_binary(bytes, name, info);
    // A binary file with a "solid" header but the wrong size: report it as
    // binary rather than as unparseable text.
    if (bytes.size() >= kHeaderBytes + 4 && !is_text(bytes.substr(0, kHeaderBytes + 4))) {
      return read_binary(bytes, name, info);
    }
    return read_ascii(bytes, name, info);
  }
  return read_binary(bytes, name, info);
}

}  // namespace ergc::formats
