// ergc::decode's GLB input (ergc/embedded_sketch.h) in the WebAssembly build:
// the web build links no glTF reader (tinygltf, formats/), so a GLB is
// recognised and refused. A page never needs it: web/ERGCLoaderPlugin.js
// takes the ERGC_sketch bytes out of the GLB itself and decodes those.
#include "ergc/embedded_sketch.h"

namespace ergc {

bool is_glb(std::string_view bytes) { return bytes.substr(0, 4) == "glTF"; }

Expected<std::optional<EmbeddedSketch>> read_embedded_sketch(std::string_view,
                                                             const std::string& name) {
  return usage_error(name +
                     ": the WebAssembly decoder reads .erg bytes; decode a GLB's ERGC_sketch "
                     "through web/ERGCLoaderPlugin.js");
}

}  // namespace ergc
