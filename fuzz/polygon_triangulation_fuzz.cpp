// libFuzzer target for polygon triangulation: the bytes are a polygon's
// corners (three int8 coordinates each, so that repeated, collinear and
// crossing corners are common), and the corner list may repeat vertices
// (every fourth byte picks one). Any polygon must give exactly n - 2
// triangles of its own corners; never a crash, a hang or a bad index.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "formats/polygon_triangulation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<ergc::Vec3> positions;
  std::vector<ergc::VertexIndex> corners;
  for (std::size_t i = 0; i + 3 < size; i += 4) {
    const auto coordinate = [&](std::size_t k) {
      return static_cast<double>(static_cast<std::int8_t>(data[i + k]));
    };
    positions.push_back({coordinate(0), coordinate(1), coordinate(2) / 8});
    const std::uint8_t pick = data[i + 3];
    // Mostly the new vertex; now and then an earlier one again.
    corners.push_back(pick < 224 || positions.size() == 1
                          ? static_cast<ergc::VertexIndex>(positions.size() - 1)
                          : static_cast<ergc::VertexIndex>(pick % positions.size()));
  }
  if (corners.size() < 3) return 0;
  std::vector<ergc::Triangle> triangles;
  ergc::formats::triangulate_polygon(positions, corners, &triangles);
  if (triangles.size() != corners.size() - 2) std::abort();
  for (const ergc::Triangle& t : triangles) {
    for (const ergc::VertexIndex v : t) {
      bool is_corner = false;
      for (const ergc::VertexIndex c : corners) is_corner = is_corner || c == v;
      if (!is_corner) std::abort();
    }
  }
  return 0;
}
