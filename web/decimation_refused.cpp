// The decimation stage of ergc::decode (api/decode_decimation.h) in the
// WebAssembly build: the blended surface as it is, and a refusal when
// decimation is asked for. The native stage needs OpenMesh's Decimater and
// compare's sampled distances (CGAL's AABB trees), neither of which the web
// build links; a page that wants fewer triangles decodes with `ergc decode
// --max-error/--triangles` on a server.
#include <utility>

#include "api/decode_decimation.h"

namespace ergc::api {

Expected<DecimatedSurface> decimate_decoded(Mesh blended, const Sketch&, const std::string& name,
                                            const DecodeSettings& settings) {
  // The native stage collapses nothing for max_error 0, nor when neither a
  // bound nor `decimate` is set.
  const bool asked = settings.max_triangles > 0 || settings.max_error.value_or(0) != 0 ||
                     (!settings.max_error && settings.decimate);
  if (asked) return usage_error(name + ": the WebAssembly decoder does not decimate");
  const std::size_t triangles = blended.triangles.size();
  return DecimatedSurface{std::move(blended), triangles, 0};
}

}  // namespace ergc::api
