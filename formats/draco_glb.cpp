#include "formats/draco_glb.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/vertex_normals.h"
#include "ergc/version.h"
#include "formats/glb_container.h"

namespace ergc::formats {

Expected<std::string> write_draco_glb(const Mesh& mesh, int position_bits, bool normals,
                                      const GlbSketch* sketch) {
  const std::size_t n = mesh.positions.size();
  if (n == 0 || mesh.triangles.empty() || n > std::numeric_limits<std::uint32_t>::max()) {
    return internal_error("draco glb: the mesh is empty or too large");
  }
  draco::Mesh dm;
  dm.set_num_points(static_cast<std::uint32_t>(n));
  draco::GeometryAttribute position;
  position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false,
                sizeof(float) * 3, 0);
  const int attribute = dm.AddAttribute(position, true, static_cast<std::uint32_t>(n));
  if (attribute < 0) return internal_error("draco glb: cannot add the position attribute");
  float lo[3] = {HUGE_VALF, HUGE_VALF, HUGE_VALF}, hi[3] = {-HUGE_VALF, -HUGE_VALF, -HUGE_VALF};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = mesh.positions[i];
    const float xyz[3] = {static_cast<float>(p.x), static_cast<float>(p.y),
                          static_cast<float>(p.z)};
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(xyz[c])) return internal_error("draco glb: a coordinate is not finite");
      lo[c] = std::min(lo[c], xyz[c]);
      hi[c] = std::max(hi[c], xyz[c]);
    }
    dm.attribute(attribute)->SetAttributeValue(
        draco::AttributeValueIndex(static_cast<std::uint32_t>(i)), xyz);
  }
  int normal_attribute = -1;
  if (normals) {
    draco::GeometryAttribute normal;
    normal.Init(draco::GeometryAttribute::NORMAL, nullptr, 3, draco::DT_FLOAT32, false,
                sizeof(float) * 3, 0);
    normal_attribute = dm.AddAttribute(normal, true, static_cast<std::uint32_t>(n));
    if (normal_attribute < 0) return internal_error("draco glb: cannot add the normal attribute");
    const std::vector<Vec3> vertex_normals = area_weighted_vertex_normals(mesh);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& v = vertex_normals[i];
      const float xyz[3] = {static_cast<float>(v.x), static_cast<float>(v.y),
                            static_cast<float>(v.z)};
      dm.attribute(normal_attribute)
          ->SetAttributeValue(draco::AttributeValueIndex(static_cast<std::uint32_t>(i)), xyz);
    }
  }
  for (const Triangle& t : mesh.triangles) {
    draco::Mesh::Face face;
    for (int c = 0; c < 3; ++c) {
      if (t[c] >= n) return internal_error("draco glb: a triangle index is out of range");
      face[c] = draco::PointIndex(t[c]);
    }
    dm.AddFace(face);
  }
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, position_bits);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, kDracoNormalBits);
  // With normals the slowest settings compress best (Draco then predicts
  // the normals from the positions): fertility's GLB 2,180 -> 1,884 B, the
  // five meshes of docs/glb.md's variant table 12-15 % smaller. Without
  // normals they were 1-4 % larger than at speed 5. A decoded sketch is a
  // few hundred triangles, coded in well under a millisecond either way.
  const int speed = normals ? 0 : 5;
  encoder.SetSpeedOptions(speed, speed);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(dm, &buffer);
  if (!status.ok()) return internal_error(std::string("draco glb: ") + status.error_msg());

  nlohmann::json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "ergc " ERGC_VERSION_STRING}};
  gltf["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  gltf["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  gltf["scene"] = 0;
  gltf["scenes"] = {{{"nodes", {0}}}};
  gltf["nodes"] = {{{"mesh", 0}}};
  nlohmann::json attributes = {{"POSITION", 0}};
  nlohmann::json draco_attributes = {{"POSITION", dm.attribute(attribute)->unique_id()}};
  if (normals) {
    attributes["NORMAL"] = 2;
    draco_attributes["NORMAL"] = dm.attribute(normal_attribute)->unique_id();
  }
  nlohmann::json primitive = {
      {"attributes", attributes},
      {"indices", 1},
      {"extensions",
       {{"KHR_draco_mesh_compression", {{"bufferView", 0}, {"attributes", draco_attributes}}}}}};
  // json::array, not braces: clang reads `{primitive}` as a copy of it.
  gltf["meshes"] = {{{"primitives", nlohmann::json::array({primitive})}}};
  gltf["accessors"] = {
      {{"componentType", 5126},
       {"count", n},
       {"type", "VEC3"},
       {"min", shortest_floats_for_json(lo)},
       {"max", shortest_floats_for_json(hi)}},
      {{"componentType", 5125}, {"count", 3 * mesh.triangles.size()}, {"type", "SCALAR"}}};
  if (normals)
    gltf["accessors"].push_back({{"componentType", 5126}, {"count", n}, {"type", "VEC3"}});
  gltf["bufferViews"] = {{{"buffer", 0}, {"byteLength", buffer.size()}}};
  gltf["buffers"] = {{{"byteLength", buffer.size()}}};
  std::string bin(buffer.data(), buffer.size());
  if (sketch != nullptr) embed_sketch(gltf, bin, *sketch);

  return glb_container(gltf.dump(), std::move(bin));
}

Expected<DracoPrimitive> decode_draco_primitive(std::string_view bytes, int position_id,
                                                std::size_t points, std::size_t corners) {
  if (points > (std::size_t{1} << 26) || corners > (std::size_t{3} << 27)) {
    return bad_input("the Draco primitive declares too many vertices or indices");
  }
  try {
    draco::DecoderBuffer buffer;
    buffer.Init(bytes.data(), bytes.size());
    const auto geometry = draco::Decoder::GetEncodedGeometryType(&buffer);
    if (!geometry.ok() || geometry.value() != draco::TRIANGULAR_MESH) {
      return bad_input("the KHR_draco_mesh_compression buffer is not a Draco triangle mesh");
    }
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) {
      return bad_input(std::string("Draco cannot decode the primitive: ") +
                       decoded.status().error_msg());
    }
    const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
    if (mesh->num_points() != points || std::size_t{mesh->num_faces()} * 3 != corners) {
      return bad_input("the Draco primitive has " + std::to_string(mesh->num_points()) +
                       " points and " + std::to_string(mesh->num_faces()) +
                       " triangles where its accessors declare " + std::to_string(points) +
                       " vertices and " + std::to_string(corners) + " indices");
    }
    const draco::PointAttribute* position = mesh->GetAttributeByUniqueId(position_id);
    if (position == nullptr || position->num_components() != 3) {
      return bad_input("the Draco primitive has no three-component attribute " +
                       std::to_string(position_id) + " for POSITION");
    }
    DracoPrimitive out;
    out.positions.reserve(points);
    for (std::uint32_t i = 0; i < mesh->num_points(); ++i) {
      const draco::AttributeValueIndex index = position->mapped_index(draco::PointIndex(i));
      float xyz[3] = {0, 0, 0};
      if (index.value() >= position->size() || !position->ConvertValue<float>(index, 3, xyz)) {
        return bad_input("the Draco primitive's POSITION value " + std::to_string(i) +
                         " cannot be read");
      }
      out.positions.push_back({xyz[0], xyz[1], xyz[2]});
    }
    out.triangles.reserve(mesh->num_faces());
    for (std::uint32_t f = 0; f < mesh->num_faces(); ++f) {
      const draco::Mesh::Face& face = mesh->face(draco::FaceIndex(f));
      Triangle t{};
      for (int c = 0; c < 3; ++c) {
        if (face[c].value() >= points) {
          return bad_input("the Draco primitive's triangle " + std::to_string(f) +
                           " refers to a point out of range");
        }
        t[c] = face[c].value();
      }
      out.triangles.push_back(t);
    }
    return out;
  } catch (const std::bad_alloc&) {
    return bad_input("out of memory while decoding a Draco primitive");
  }
}

}  // namespace ergc::formats
