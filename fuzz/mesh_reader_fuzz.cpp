// libFuzzer target for one mesh reader, chosen at build time by ERGC_FUZZ_EXT
// (".obj", ".off", ".ply", ".stl", ".glb", ".gltf"): any bytes must give a
// mesh that keeps the Mesh invariant (indices in range, finite coordinates)
// or a kBadInput status; never a crash, a hang or an outsized allocation.
// It calls the readers behind the public ergc::read_mesh_from_memory (which
// only forwards to them) so that the fuzz build compiles formats alone; the
// invariant is checked here by hand, not by check_mesh, which the readers
// themselves call. The glTF targets also read the ERGC_sketch extension
// (formats/gltf_io.h read_gltf_sketch): a sketch no longer than the input,
// or kBadInput.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "formats/gltf_io.h"
#include "formats/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
#ifdef ERGC_FUZZ_GLTF
  const auto sketch = ergc::formats::read_gltf_sketch(bytes, "fuzz" ERGC_FUZZ_EXT);
  if (!sketch) {
    if (sketch.status().code() != ergc::StatusCode::kBadInput) std::abort();
  } else if (sketch->has_value() && (*sketch)->bytes.size() > size) {
    std::abort();
  }
#endif
  const auto mesh = ergc::formats::read_mesh_from_memory(bytes, "fuzz" ERGC_FUZZ_EXT);
  if (!mesh) {
    if (mesh.status().code() != ergc::StatusCode::kBadInput) std::abort();
    return 0;
  }
  const std::size_t vertices = mesh->positions.size();
  for (const ergc::Triangle& t : mesh->triangles) {
    for (ergc::VertexIndex v : t) {
      if (v >= vertices) std::abort();
    }
  }
  for (const ergc::Vec3& p : mesh->positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) std::abort();
  }
  return 0;
}
