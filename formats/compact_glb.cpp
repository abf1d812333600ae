#include "formats/compact_glb.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/position_grid.h"
#include "core/vertex_normals.h"
#include "ergc/version.h"
#include "formats/glb_container.h"
#include "formats/mesh_writers.h"

namespace ergc::formats {
namespace {

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
// Octahedral normals at 8 bits a component are within 0.7 degrees; fewer bits
// saved under 7 % of the normal stream on fertility, not worth visible facets.
constexpr int kNormalBits = 8;
constexpr int kByte = 5120, kUnsignedShort = 5123, kUnsignedInt = 5125, kFloat = 5126;

void pad_to_4(std::string& bytes, char fill) {
  while (bytes.size() % 4 != 0) bytes.push_back(fill);
}

// One buffer view's decoded bytes and how the file describes them.
struct Stream {
  std::string bytes;
  std::size_t count = 0;   // elements (indices for the index stream)
  std::size_t stride = 0;  // bytes per element; 0 for indices
  int target = kArrayBuffer;
  std::size_t index_size = 0;    // 2 or 4 for the index stream
  const char* filter = nullptr;  // the EXT_meshopt_compression filter, if any
};

template <typename T>
void append_raw(std::string& out, const T& value) {
  const auto* p = reinterpret_cast<const char*>(&value);
  out.append(p, p + sizeof(T));
}

// The stream's bytes as EXT_meshopt_compression stores them.
std::string meshopt_encoded(const Stream& stream) {
  std::vector<unsigned char> out;
  std::size_t size = 0;
  if (stream.index_size == 0) {
    out.resize(meshopt_encodeVertexBufferBound(stream.count, stream.stride));
    size = meshopt_encodeVertexBuffer(out.data(), out.size(), stream.bytes.data(), stream.count,
                                      stream.stride);
  } else {
    std::vector<unsigned int> indices(stream.count);
    for (std::size_t i = 0; i < stream.count; ++i) {
      if (stream.index_size == 2) {
        std::uint16_t v;
        std::memcpy(&v, stream.bytes.data() + 2 * i, 2);
        indices[i] = v;
      } else {
        std::memcpy(&indices[i], stream.bytes.data() + 4 * i, 4);
      }
    }
    const std::size_t vertices =
        indices.empty() ? 0 : *std::max_element(indices.begin(), indices.end()) + 1;
    out.resize(meshopt_encodeIndexBufferBound(stream.count, vertices));
    size = meshopt_encodeIndexBuffer(out.data(), out.size(), indices.data(), stream.count);
  }
  return std::string(reinterpret_cast<const char*>(out.data()), size);
}

// The number with the fewest significant decimal digits within `slack` of
// `value`: what JSON then prints (nlohmann writes the shortest round trip).
double fewest_digits(double value, double slack) {
  for (int digits = 1; digits < 17; ++digits) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    const double near = std::strtod(text, nullptr);
    if (std::abs(near - value) <= slack) return near;
  }
  return value;
}

}  // namespace

Expected<std::string> write_compact_glb(const Mesh& input, const CompactGlbOptions& options) {
  if (Status ok = check_mesh_invariant(input); !ok.is_ok()) return ok;
  if (input.triangles.empty() ||
      input.positions.size() > std::numeric_limits<std::uint32_t>::max()) {
    return internal_error("compact glb: the mesh is empty or too large");
  }
  if (options.position_bits < 0 || options.position_bits > 16) {
    return internal_error("compact glb: position bits must be 0 to 16");
  }

  // Cache order for the triangles, then fetch order for the vertices: both
  // also help the meshopt codecs, which predict from what came just before.
  std::vector<unsigned int> indices(3 * input.triangles.size());
  for (std::size_t t = 0; t < input.triangles.size(); ++t) {
    for (int c = 0; c < 3; ++c) indices[3 * t + c] = input.triangles[t][c];
  }
  meshopt_optimizeVertexCache(indices.data(), indices.data(), indices.size(),
                              input.positions.size());
  std::vector<unsigned int> remap(input.positions.size());
  const std::size_t vertex_count = meshopt_optimizeVertexFetchRemap(
      remap.data(), indices.data(), indices.size(), input.positions.size());
  meshopt_remapIndexBuffer(indices.data(), indices.data(), indices.size(), remap.data());
  std::vector<Vec3> positions(vertex_count);
  for (std::size_t v = 0; v < input.positions.size(); ++v) {
    if (remap[v] != ~0u) positions[remap[v]] = input.positions[v];
  }
  std::vector<Vec3> normals;
  if (options.normals) {
    const std::vector<Vec3> by_input = area_weighted_vertex_normals(input);
    normals.resize(vertex_count);
    for (std::size_t v = 0; v < input.positions.size(); ++v) {
      if (remap[v] != ~0u) normals[remap[v]] = by_input[v];
    }
  }

  BoundingBox box;
  for (const Vec3& p : positions) box.extend(p);
  nlohmann::json position_accessor = {{"count", vertex_count}, {"type", "VEC3"}};
  nlohmann::json node = {{"mesh", 0}};
  Stream position_stream;
  position_stream.count = vertex_count;
  if (options.position_bits > 0) {
    const PositionGrid grid(box, options.position_bits);
    const double step = grid.step;
    position_stream.stride = 8;  // three shorts and a pad: 4-byte aligned
    std::uint16_t lo[3] = {0xffff, 0xffff, 0xffff}, hi[3] = {0, 0, 0};
    for (const Vec3& p : positions) {
      const auto xyz = grid.point_of(p);
      const std::uint16_t q[4] = {xyz[0], xyz[1], xyz[2], 0};
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], q[c]);
        hi[c] = std::max(hi[c], q[c]);
      }
      append_raw(position_stream.bytes, q);
    }
    position_accessor["componentType"] = kUnsignedShort;
    position_accessor["min"] = {lo[0], lo[1], lo[2]};
    position_accessor["max"] = {hi[0], hi[1], hi[2]};
    // Written with the fewest digits that keep every vertex within a
    // thousandth of a step of its place (about 60 bytes less than 17 digits).
    const double slack = step * 1e-3;
    const double scale = fewest_digits(step, slack / (1 << options.position_bits));
    node["translation"] = {fewest_digits(box.min.x, slack), fewest_digits(box.min.y, slack),
                           fewest_digits(box.min.z, slack)};
    node["scale"] = {scale, scale, scale};
  } else {
    position_stream.stride = 12;
    float lo[3] = {HUGE_VALF, HUGE_VALF, HUGE_VALF}, hi[3] = {-HUGE_VALF, -HUGE_VALF, -HUGE_VALF};
    for (const Vec3& p : positions) {
      const float xyz[3] = {static_cast<float>(p.x), static_cast<float>(p.y),
                            static_cast<float>(p.z)};
      for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], xyz[c]), hi[c] = std::max(hi[c], xyz[c]);
      append_raw(position_stream.bytes, xyz);
    }
    position_accessor["componentType"] = kFloat;
    position_accessor["min"] = shortest_floats_for_json(lo);
    position_accessor["max"] = shortest_floats_for_json(hi);
  }

  std::vector<Stream> streams;
  streams.push_back(std::move(position_stream));
  // json::array, not braces: clang reads `json x = {y}` as a copy of y.
  nlohmann::json accessors = nlohmann::json::array({position_accessor});
  nlohmann::json attributes = {{"POSITION", 0}};
  if (options.normals) {
    Stream normal_stream;
    normal_stream.count = vertex_count;
    normal_stream.stride = 4;
    if (options.meshopt) {
      // meshopt's octahedral filter: two components of kNormalBits bits each
      // in the 4 bytes, which its codec compresses far better than
      // three free bytes; the decoder's filter restores x, y and z.
      std::vector<float> unit(4 * normals.size());
      for (std::size_t v = 0; v < normals.size(); ++v) {
        for (int c = 0; c < 3; ++c) unit[4 * v + c] = static_cast<float>(normals[v][c]);
      }
      normal_stream.bytes.resize(4 * normals.size());
      meshopt_encodeFilterOct(normal_stream.bytes.data(), normals.size(), 4, kNormalBits,
                              unit.data());
      normal_stream.filter = "OCTAHEDRAL";
    } else {
      for (const Vec3& n : normals) append_raw(normal_stream.bytes, normal_as_bytes(n));
    }
    streams.push_back(std::move(normal_stream));
    accessors.push_back({{"bufferView", 1},
                         {"componentType", kByte},
                         {"normalized", true},
                         {"count", vertex_count},
                         {"type", "VEC3"}});
    attributes["NORMAL"] = 1;
  }
  // 0xffff is the primitive restart value, which glTF indices must not hold.
  Stream index_stream;
  index_stream.count = indices.size();
  index_stream.target = kElementArrayBuffer;
  index_stream.index_size = vertex_count < 0xffff ? 2 : 4;
  for (unsigned int i : indices) {
    if (index_stream.index_size == 2) {
      append_raw(index_stream.bytes, static_cast<std::uint16_t>(i));
    } else {
      append_raw(index_stream.bytes, static_cast<std::uint32_t>(i));
    }
  }
  const std::size_t index_view = streams.size();
  streams.push_back(std::move(index_stream));
  accessors.push_back(
      {{"bufferView", index_view},
       {"componentType", streams.back().index_size == 2 ? kUnsignedShort : kUnsignedInt},
       {"count", indices.size()},
       {"type", "SCALAR"}});
  accessors[0]["bufferView"] = 0;

  // The binary chunk holds each view (compressed or not), 4-byte aligned;
  // with meshopt the views' own offsets are into the fallback buffer.
  std::string bin;
  nlohmann::json views = nlohmann::json::array();
  std::size_t decoded_offset = 0;
  for (const Stream& s : streams) {
    nlohmann::json view = {{"buffer", 0}, {"byteLength", s.bytes.size()}, {"target", s.target}};
    if (s.stride > 0) view["byteStride"] = s.stride;
    if (options.meshopt) {
      const std::string encoded = meshopt_encoded(s);
      view["buffer"] = 1;
      // An offset of 0 is left out (the default, in glTF and the
      // extension): 30 bytes of a file of about 3,300.
      if (decoded_offset > 0) view["byteOffset"] = decoded_offset;
      decoded_offset += s.bytes.size();
      while (decoded_offset % 4 != 0) ++decoded_offset;
      nlohmann::json extension = {{"buffer", 0},
                                  {"byteLength", encoded.size()},
                                  {"byteStride", s.stride > 0 ? s.stride : s.index_size},
                                  {"count", s.count},
                                  {"mode", s.stride > 0 ? "ATTRIBUTES" : "TRIANGLES"}};
      if (!bin.empty()) extension["byteOffset"] = bin.size();
      if (s.filter != nullptr) extension["filter"] = s.filter;
      view["extensions"] = {{"EXT_meshopt_compression", extension}};
      bin += encoded;
    } else {
      if (!bin.empty()) view["byteOffset"] = bin.size();
      bin += s.bytes;
    }
    pad_to_4(bin, '\0');
    views.push_back(view);
  }

  nlohmann::json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "ergc " ERGC_VERSION_STRING}};
  nlohmann::json used = nlohmann::json::array();
  if (options.meshopt) used.push_back("EXT_meshopt_compression");
  if (options.position_bits > 0 || options.normals) used.push_back("KHR_mesh_quantization");
  if (!used.empty()) {
    gltf["extensionsUsed"] = used;
    gltf["extensionsRequired"] = used;
  }
  gltf["scene"] = 0;
  gltf["scenes"] = {{{"nodes", {0}}}};
  gltf["nodes"] = nlohmann::json::array({node});
  gltf["meshes"] = {{{"primitives", {{{"attributes", attributes}, {"indices", index_view}}}}}};
  gltf["accessors"] = accessors;
  gltf["bufferViews"] = views;
  gltf["buffers"] = {{{"byteLength", bin.size()}}};
  if (options.meshopt) {
    gltf["buffers"].push_back(
        {{"byteLength", decoded_offset},
         {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
  }
  if (options.sketch != nullptr) embed_sketch(gltf, bin, *options.sketch);

  return glb_container(gltf.dump(), std::move(bin));
}

}  // namespace ergc::formats
