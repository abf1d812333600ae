// ergc::read_mesh, read_mesh_from_memory, write_mesh and repair_mesh: the
// public names of the formats and repair modules' work.
#include "ergc/mesh_io.h"

#include <sstream>
#include <string>

#include "container/container.h"
#include "ergc/repair.h"
#include "formats/mesh_io.h"
#include "repair/mesh_repair.h"

namespace ergc {

Expected<Mesh> read_mesh(const std::string& path, MeshReadInfo* info) {
  return formats::read_mesh(path, info);
}

Expected<Mesh> read_mesh_from_memory(std::string_view bytes, const std::string& name,
                                     MeshReadInfo* info) {
  return formats::read_mesh_from_memory(bytes, name, info);
}

Status write_mesh(const Mesh& mesh, const std::string& path, const WriteSettings& settings) {
  if (settings.sketch_embedding == SketchEmbedding::kNone) {
    return formats::write_mesh(mesh, path, settings);
  }
  // The extension states the original's genus: read it from the sketch,
  // which is checked on the way, so a GLB never carries a corrupt one.
  auto sketch = container::decode_sketch(settings.sketch, path + ": sketch to embed");
  if (!sketch) return sketch.status();
  const formats::GlbSketch carried{settings.sketch, static_cast<long>(sketch->original.genus()),
                                   sketch->original.components()};
  return formats::write_mesh(mesh, path, settings, &carried);
}

Expected<Mesh> repair_mesh(const Mesh& mesh, RepairReport* report) {
  return repair::repair_mesh(mesh, report);
}

std::string RepairReport::summary() const {
  std::ostringstream out;
  const char* sep = "";
  const auto add = [&](std::size_t n, const std::string& what) {
    if (n == 0) return;
    out << sep << what << ' ' << n;
    sep = ", ";
  };
  add(welded_vertices, "welded vertices");
  add(degenerate_faces_removed, "removed degenerate faces");
  add(duplicate_faces_removed, "removed duplicate faces");
  add(isolated_vertices_removed, "removed isolated vertices");
  add(flipped_faces, "flipped faces");
  add(nonmanifold_vertices_split, "split non-manifold vertices");
  add(holes_filled, "filled holes");
  add(hole_faces_added, "added hole faces");
  add(holes_unfaired, "holes left unfaired");
  const std::string text = out.str();
  return text.empty() ? "nothing to repair" : text;
}

}  // namespace ergc
