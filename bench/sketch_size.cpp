// Sketch sizes: for one mesh, the .erg bytes at default settings and with
// --draco beside the raw binary PLY. Writes the PLY (for draco_encoder) and
// prints one JSON line. Used by bench/sketch_sizes.sh.
//   ergc_sketch_size MESH OUT.ply OUT_FLOAT32.ply
// (draco_encoder reads float32 or int32 coordinates only, so the second PLY
// holds the same mesh with float32 coordinates.)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ergc/encode.h"
#include "ergc/mesh_io.h"

int main(int argc, char** argv) {
  using namespace ergc;
  if (argc != 4) {
    std::fprintf(stderr, "usage: ergc_sketch_size MESH OUT.ply OUT_FLOAT32.ply\n");
    return 2;
  }
  auto mesh = ergc::read_mesh(argv[1]);
  if (!mesh) {
    std::fprintf(stderr, "%s\n", mesh.status().message().c_str());
    return 3;
  }
  nlohmann::json json;
  json["mesh"] = argv[1];
  json["triangles"] = mesh->triangle_count();
  const Status ply = ergc::write_mesh(*mesh, argv[2]);
  json["ply_bytes"] = ply.is_ok() ? std::filesystem::file_size(argv[2]) : 0;
  {
    std::ofstream f32(argv[3], std::ios::binary);
    f32 << "ply\nformat binary_little_endian 1.0\nelement vertex " << mesh->vertex_count()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
        << mesh->triangle_count() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Vec3& p : mesh->positions) {
      const float xyz[3] = {static_cast<float>(p.x), static_cast<float>(p.y),
                            static_cast<float>(p.z)};
      f32.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
    }
    for (const Triangle& t : mesh->triangles) {
      const unsigned char three = 3;
      f32.write(reinterpret_cast<const char*>(&three), 1);
      f32.write(reinterpret_cast<const char*>(t.data()), sizeof(Triangle));
    }
  }
  for (bool draco : {false, true}) {
    EncodeSettings settings;
    settings.draco = draco;
    auto encoded = encode(*mesh, settings);
    if (!encoded) {
      // An open or non-manifold mesh has no sketch: reported, not a failure.
      if (encoded.status().code() != StatusCode::kTopology) {
        std::fprintf(stderr, "%s\n", encoded.status().message().c_str());
        return 1;
      }
      json["closed"] = false;
      break;
    }
    json["closed"] = true;
    json["genus"] = encoded->graph.genus();
    json["nodes"] = encoded->graph.nodes.size();
    const ContainerInfo& info = encoded->report.container;
    nlohmann::json& out = json[draco ? "erg_draco" : "erg"];
    out["bytes"] = encoded->bytes.size();
    for (const auto& s : info.sections) out["sections"][s.name] = s.bytes;
    out["points"] = info.points;
    out["contours"] = info.contours;
  }
  std::printf("%s\n", json.dump().c_str());
  return 0;
}
