#include "formats/obj_reader.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/huge_pages.h"
#include "core/parse_error.h"
#include "formats/polygon_triangulation.h"
#include "formats/text_cursor.h"

namespace ergc::formats {
namespace {

constexpr std::uint64_t kMaxVertices = std::numeric_limits<VertexIndex>::max() - 1;

// The largest positive index seen, kept to be checked once all vertices are known:
// OBJ lets a face refer to a vertex defined further down.
struct ForwardReference {
  std::int64_t index = 0;
  std::size_t face = 0;
  std::size_t line = 0;
};

}  // namespace

Expected<Mesh> read_obj(std::string_view text, const std::string& name, MeshReadInfo& info) {
  info.format = "OBJ";
  Mesh mesh;
  // Typical files spend ~30 bytes per vertex and as many per face; growth
  // takes care of the rest.
  reserve_huge(mesh.positions, text.size() / 64);
  reserve_huge(mesh.triangles, text.size() / 32);
  FaceTriangulator faces(&mesh.triangles);
  std::vector<VertexIndex> corners;

  TextCursor cursor(text);
  ForwardReference largest;
  while (!cursor.at_end()) {
    cursor.skip_blanks();
    const char c = cursor.peek();
    const std::string_view rest = cursor.rest();
    const bool is_vertex = c == 'v' && rest.size() > 1 && TextCursor::is_blank(rest[1]);
    const bool is_face = c == 'f' && rest.size() > 1 && TextCursor::is_blank(rest[1]);
    if (is_vertex) {
      cursor.advance();
      Vec3 p;
      double* coordinates[3] = {&p.x, &p.y, &p.z};
      for (double* coordinate : coordinates) {
        const std::string_view token = cursor.peek_token();
        const NumberResult result = cursor.read_double(coordinate);
        if (result == NumberResult::kMissing) {
          return parse_error_at_line(name,
                                     "vertex " + std::to_string(mesh.positions.size() + 1) +
                                         " has fewer than 3 coordinates",
                                     cursor.line());
        }
        if (result != NumberResult::kOk) {
          return parse_error_at_line(name, "expected a coordinate but found " + quoted(token),
                                     cursor.line());
        }
        if (!std::isfinite(*coordinate)) {
          return parse_error_at_line(name,
                                     "vertex " + std::to_string(mesh.positions.size() + 1) +
                                         " has a non-finite coordinate",
                                     cursor.line());
        }
      }
      if (mesh.positions.size() >= kMaxVertices) {
        return parse_error_at_line(name, "too many vertices", cursor.line());
      }
      mesh.positions.push_back(p);
    } else if (is_face) {
      cursor.advance();
      const std::size_t face = faces.faces() + 1;
      corners.clear();
      bool forward = false;  // the face refers to a vertex defined further down
      for (;;) {
        const std::string_view token = cursor.peek_token();
        std::int64_t index = 0;
        const NumberResult result = cursor.read_int_before_slash(&index);
        if (result == NumberResult::kMissing) break;
        if (result != NumberResult::kOk || index == 0) {
          return parse_error_at_line(
              name,
              "face " + std::to_string(face) + " has an invalid vertex index " + quoted(token),
              cursor.line());
        }
        // The texture and normal indices after '/' are not needed, only well formed.
        while (cursor.peek() == '/' || (cursor.peek() >= '0' && cursor.peek() <= '9') ||
               cursor.peek() == '-') {
          cursor.advance();
        }
        const char after = cursor.peek();
        if (after != '\0' && after != '\n' && !TextCursor::is_blank(after)) {
          return parse_error_at_line(
              name, "face " + std::to_string(face) + " has an invalid corner " + quoted(token),
              cursor.line());
        }
        const std::size_t defined = mesh.positions.size();
        std::int64_t resolved = 0;
        if (index < 0) {
          resolved = static_cast<std::int64_t>(defined) + index;
          if (resolved < 0) {
            return parse_error_at_line(name,
                                       "face " + std::to_string(face) + " refers to vertex " +
                                           std::to_string(index) + " but only " +
                                           std::to_string(defined) + " vertices precede it",
                                       cursor.line());
          }
        } else {
          resolved = index - 1;
          if (resolved >= static_cast<std::int64_t>(defined)) {
            forward = true;
            if (index > largest.index) largest = {index, face, cursor.line()};
          }
          if (resolved >= static_cast<std::int64_t>(kMaxVertices)) {
            return parse_error_at_line(name,
                                       "face " + std::to_string(face) + " refers to vertex " +
                                           std::to_string(index) + ", beyond any possible count",
                                       cursor.line());
          }
        }
        corners.push_back(static_cast<VertexIndex>(resolved));
      }
      if (corners.size() < 3) {
        return parse_error_at_line(name,
                                   "face " + std::to_string(face) + " has " +
                                       std::to_string(corners.size()) +
                                       " corners (at least 3 needed)",
                                   cursor.line());
      }
      if (forward) {
        faces.add_deferred(corners);
      } else {
        faces.add(mesh.positions, corners);
      }
    }
    cursor.skip_line();
  }

  if (largest.index > static_cast<std::int64_t>(mesh.positions.size())) {
    return parse_error_at_line(name,
                               "face " + std::to_string(largest.face) + " refers to vertex " +
                                   std::to_string(largest.index) + " but there are " +
                                   std::to_string(mesh.positions.size()) + " vertices",
                               largest.line);
  }
  faces.finish(mesh.positions);
  info.polygons = faces.faces();
  info.triangulated_polygons = faces.triangulated();
  return mesh;
}

}  // namespace ergc::formats
