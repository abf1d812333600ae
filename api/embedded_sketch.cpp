// ergc::read_embedded_sketch, sketch_within_budget and read_surface: the
// formats module's GLB reader and the container joined.
#include "ergc/embedded_sketch.h"

#include "container/container.h"
#include "core/parse_error.h"
#include "ergc/decode.h"
#include "ergc/files.h"
#include "formats/gltf_io.h"
#include "formats/mesh_io.h"

namespace ergc {

Expected<std::optional<EmbeddedSketch>> read_embedded_sketch(std::string_view bytes,
                                                             const std::string& name) {
  auto carried = formats::read_gltf_sketch(bytes, name);
  if (!carried) return carried.status();
  if (!carried->has_value()) return std::optional<EmbeddedSketch>();
  formats::GltfSketch& found = **carried;
  auto sketch = container::decode_sketch(found.bytes, name + ": embedded sketch");
  if (!sketch) return sketch.status();
  const auto genus = static_cast<long>(sketch->original.genus());
  const std::size_t components = sketch->original.components();
  if (found.original_genus != genus || found.original_components != components) {
    return parse_error(name, "ERGC_sketch states genus " + std::to_string(found.original_genus) +
                                 " in " + std::to_string(found.original_components) +
                                 " component(s), its sketch " + std::to_string(genus) + " in " +
                                 std::to_string(components));
  }
  EmbeddedSketch embedded;
  embedded.bytes = std::move(found.bytes);
  embedded.original_genus = genus;
  embedded.original_components = components;
  embedded.sketch_only = found.required;
  return std::optional<EmbeddedSketch>(std::move(embedded));
}

bool is_glb(std::string_view bytes) { return formats::is_glb(bytes); }

Expected<std::string> sketch_within_budget(std::string_view bytes, const std::string& name,
                                           std::size_t max_bytes) {
  ContainerInfo info;
  auto sketch = container::decode_sketch(bytes, name, &info, max_bytes);
  if (!sketch) return sketch.status();
  if (info.chunks_read == info.chunks.size()) return std::string(bytes);
  // Re-encoding puts the points back on the grid they were read from
  // (encode(decode(b)) is b for any file the encoder wrote), so the prefix's
  // file decodes to what the budget decodes.
  return container::encode_sketch(*sketch, info.draco);
}

Expected<Mesh> read_surface(const std::string& path, MeshReadInfo* info) {
  auto bytes = read_file(path);
  if (!bytes) return bytes.status();
  if (formats::is_glb(*bytes)) {
    auto embedded = read_embedded_sketch(*bytes, path);
    if (!embedded) return embedded.status();
    if (embedded->has_value() && (*embedded)->sketch_only) {
      auto decoded = decode((*embedded)->bytes, path + ": embedded sketch");
      if (!decoded) return decoded.status();
      if (info != nullptr) {
        *info = MeshReadInfo();
        info->format = "GLB (ERGC_sketch only, decoded)";
        info->polygons = decoded->mesh.triangles.size();
      }
      return std::move(decoded->mesh);
    }
  }
  return formats::read_mesh_from_memory(*bytes, path, info);
}

}  // namespace ergc
