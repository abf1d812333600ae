#include "tests/decoder_helpers.h"

#include "decoder/patch_crossing.h"

namespace ergc::test {

std::vector<bool> everywhere(const Mesh& mesh) {
  return std::vector<bool>(mesh.triangles.size(), true);
}

std::size_t crossing_count(const Mesh& mesh) {
  return decoder::crossing_triangles(mesh.positions, mesh.triangles, everywhere(mesh)).size();
}

}  // namespace ergc::test
