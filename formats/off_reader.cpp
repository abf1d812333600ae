#include "formats/off_reader.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/huge_pages.h"
#include "core/parse_error.h"
#include "formats/polygon_triangulation.h"
#include "formats/text_cursor.h"

namespace ergc::formats {
namespace {

// Accepts [ST][C][N][4][n]OFF; returns false for anything else.
bool parse_keyword(std::string_view keyword, bool* four_d, bool* n_dimensional) {
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF") return false;
  std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  auto take = [&](std::string_view p) {
    if (prefix.substr(0, p.size()) == p) {
      prefix.remove_prefix(p.size());
      return true;
    }
    return false;
  };
  take("ST");
  take("C");
  take("N");
  *four_d = take("4");
  *n_dimensional = take("n");
  return prefix.empty();
}

std::string number_problem(NumberResult result, std::string_view token) {
  if (result == NumberResult::kOutOfRange) return "number out of range " + quoted(token);
  return "expected a number but found " + quoted(token);
}

}  // namespace

Expected<Mesh> read_off(std::string_view text, const std::string& name, MeshReadInfo& info) {
  info.format = "OFF";
  TextCursor cursor(text, '#');
  cursor.skip_whitespace();
  if (cursor.at_end()) return parse_error(name, "empty file");
  const std::size_t header_line = cursor.line();
  const std::string_view keyword = cursor.next_token();
  bool four_d = false, n_dimensional = false;
  if (!parse_keyword(keyword, &four_d, &n_dimensional)) {
    return parse_error_at_line(name, "expected an OFF header but found " + quoted(keyword),
                               header_line);
  }
  if (four_d || n_dimensional) {
    return parse_error_at_line(name, quoted(keyword) + " (not 3-dimensional) is not supported",
                               header_line);
  }
  if (!cursor.at_line_end() && cursor.peek_token() == "BINARY") {
    return parse_error_at_line(name, "binary OFF is not supported", header_line);
  }
  if (keyword != "OFF") info.format = std::string(keyword);

  // The counts may follow the keyword on its line or start the next one.
  std::int64_t counts[3] = {0, 0, 0};
  cursor.skip_whitespace();
  const std::size_t counts_line = cursor.line();
  for (int i = 0; i < 3; ++i) {
    const std::string_view token = cursor.peek_token();
    const NumberResult result = cursor.read_int(&counts[i]);
    if (result == NumberResult::kMissing && i == 2) break;  // the edge count is often left out
    if (result != NumberResult::kOk) {
      return parse_error_at_line(
          name, "expected the vertex, face and edge counts but found " + quoted(token),
          counts_line);
    }
    if (counts[i] < 0) {
      return parse_error_at_line(name, "negative count " + std::to_string(counts[i]), counts_line);
    }
  }
  cursor.skip_line();
  const auto vertex_count = static_cast<std::uint64_t>(counts[0]);
  const auto face_count = static_cast<std::uint64_t>(counts[1]);

  // Each number takes at least two bytes ("0 "), minus the final separator:
  // 3 per vertex, 4 per face (a count and three corners). Counts beyond twice
  // what the rest of the file could hold are refused before anything is
  // reserved; a file that is merely cut short is reported where it ends.
  const std::uint64_t left = cursor.remaining() + 1;
  if (vertex_count / 2 > left / 6 || face_count / 2 > left / 8 ||
      vertex_count / 2 * 6 + face_count / 2 * 8 > left ||
      vertex_count >= std::numeric_limits<VertexIndex>::max()) {
    return parse_error_at_line(name,
                               "header claims " + std::to_string(vertex_count) + " vertices and " +
                                   std::to_string(face_count) + " faces, more than the " +
                                   std::to_string(cursor.remaining()) +
                                   " bytes that follow can hold",
                               counts_line);
  }

  Mesh mesh;
  reserve_huge(mesh.positions, static_cast<std::size_t>(vertex_count));
  for (std::uint64_t v = 0; v < vertex_count; ++v) {
    Vec3 p;
    double* coordinates[3] = {&p.x, &p.y, &p.z};
    cursor.skip_whitespace();
    if (cursor.at_end()) {
      return parse_error_at_line(
          name,
          "file ends inside vertex " + std::to_string(v) + " of " + std::to_string(vertex_count),
          cursor.line());
    }
    for (double* coordinate : coordinates) {
      cursor.skip_whitespace();
      const std::string_view token = cursor.peek_token();
      const NumberResult result = cursor.read_double(coordinate);
      if (result == NumberResult::kMissing) {
        return parse_error_at_line(
            name,
            "file ends inside vertex " + std::to_string(v) + " of " + std::to_string(vertex_count),
            cursor.line());
      }
      if (result != NumberResult::kOk) {
        return parse_error_at_line(
            name, "vertex " + std::to_string(v) + ": " + number_problem(result, token),
            cursor.line());
      }
      if (!std::isfinite(*coordinate)) {
        return parse_error_at_line(
            name, "vertex " + std::to_string(v) + " has a non-finite coordinate", cursor.line());
      }
    }
    mesh.positions.push_back(p);
    cursor.skip_line();  // colours, normals, texture coordinates
  }

  reserve_huge(mesh.triangles, static_cast<std::size_t>(face_count));
  FaceTriangulator faces(&mesh.triangles);
  std::vector<VertexIndex> corners;
  for (std::uint64_t f = 0; f < face_count; ++f) {
    cursor.skip_whitespace();
    auto ends_early = [&] {
      return parse_error_at_line(
          name, "file ends inside face " + std::to_string(f) + " of " + std::to_string(face_count),
          cursor.line());
    };
    if (cursor.at_end()) return ends_early();
    std::int64_t size = 0;
    std::string_view token = cursor.peek_token();
    NumberResult result = cursor.read_int(&size);
    if (result != NumberResult::kOk) {
      return parse_error_at_line(
          name, "face " + std::to_string(f) + ": " + number_problem(result, token), cursor.line());
    }
    if (size < 3) {
      return parse_error_at_line(name,
                                 "face " + std::to_string(f) + " has " + std::to_string(size) +
                                     " corners (at least 3 needed)",
                                 cursor.line());
    }
    if (static_cast<std::uint64_t>(size) > cursor.remaining() / 2 + 1) return ends_early();
    corners.clear();
    for (std::int64_t k = 0; k < size; ++k) {
      cursor.skip_whitespace();
      std::int64_t index = 0;
      token = cursor.peek_token();
      result = cursor.read_int(&index);
      if (result == NumberResult::kMissing) return ends_early();
      if (result != NumberResult::kOk) {
        return parse_error_at_line(
            name, "face " + std::to_string(f) + " has a non-integer vertex index " + quoted(token),
            cursor.line());
      }
      if (index < 0 || static_cast<std::uint64_t>(index) >= vertex_count) {
        return parse_error_at_line(name,
                                   "face " + std::to_string(f) + " refers to vertex " +
                                       std::to_string(index) + " but there are " +
                                       std::to_string(vertex_count) + " vertices",
                                   cursor.line());
      }
      corners.push_back(static_cast<VertexIndex>(index));
    }
    faces.add(mesh.positions, corners);
    cursor.skip_line();  // a face colour
  }

  info.polygons = faces.faces();
  info.triangulated_polygons = faces.triangulated();
  return mesh;
}

}  // namespace ergc::formats
