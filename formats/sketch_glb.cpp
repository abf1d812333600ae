#include "formats/sketch_glb.h"

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>

#include "formats/glb_container.h"

namespace ergc::formats {
namespace {

nlohmann::json extension_object(std::size_t view, const GlbSketch& sketch) {
  // Key order is nlohmann's (sorted), which the JSON schema does not mind.
  return {{"bufferView", view},
          {"byteLength", sketch.bytes.size()},
          {"originalGenus", sketch.original_genus},
          {"originalComponents", sketch.original_components}};
}

}  // namespace

void embed_sketch(nlohmann::json& gltf, std::string& bin, const GlbSketch& sketch) {
  while (bin.size() % 4 != 0) bin.push_back('\0');
  nlohmann::json& views = gltf["bufferViews"];
  const std::size_t view = views.size();
  views.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", sketch.bytes.size()}});
  bin.append(sketch.bytes);
  gltf["buffers"][0]["byteLength"] = bin.size();
  gltf["meshes"][0]["extensions"][kSketchExtension] = extension_object(view, sketch);
  nlohmann::json& used = gltf["extensionsUsed"];
  if (!used.is_array()) used = nlohmann::json::array();
  used.push_back(kSketchExtension);
}

Expected<std::string> write_sketch_only_glb(const GlbSketch& sketch) {
  if (sketch.bytes.empty() || sketch.bytes.size() >= std::numeric_limits<std::uint32_t>::max()) {
    return internal_error("sketch glb: the sketch is empty or too large");
  }
  constexpr int kFloat = 5126, kTriangles = 4;
  nlohmann::json gltf;
  gltf["asset"] = {{"version", "2.0"}};
  gltf["extensionsUsed"] = nlohmann::json::array({kSketchExtension});
  gltf["extensionsRequired"] = nlohmann::json::array({kSketchExtension});
  gltf["scene"] = 0;
  gltf["scenes"] = nlohmann::json::array({{{"nodes", nlohmann::json::array({0})}}});
  gltf["nodes"] = nlohmann::json::array({{{"mesh", 0}}});
  // A primitive without geometry: glTF needs one, and an accessor without a
  // buffer view reads as zeros, so min and max are those.
  nlohmann::json primitive = {{"attributes", {{"POSITION", 0}}}, {"mode", kTriangles}};
  gltf["meshes"] =
      nlohmann::json::array({{{"primitives", nlohmann::json::array({primitive})},
                              {"extensions", {{kSketchExtension, extension_object(0, sketch)}}}}});
  gltf["accessors"] = nlohmann::json::array({{{"componentType", kFloat},
                                              {"count", 3},
                                              {"type", "VEC3"},
                                              {"min", nlohmann::json::array({0, 0, 0})},
                                              {"max", nlohmann::json::array({0, 0, 0})}}});
  gltf["bufferViews"] =
      nlohmann::json::array({{{"buffer", 0}, {"byteLength", sketch.bytes.size()}}});
  gltf["buffers"] = nlohmann::json::array({{{"byteLength", sketch.bytes.size()}}});
  return glb_container(gltf.dump(), std::string(sketch.bytes));
}

}  // namespace ergc::formats
