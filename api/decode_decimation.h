// The decimation stage of ergc::decode (DESIGN "Reconstruction": decimation
// after blending), apart from the rest of the pipeline so the WebAssembly
// build can swap it for a refusal (web/decimation_refused.cpp) and link
// neither OpenMesh (decoder/decimation) nor compare's distances.
#pragma once

#include <cstddef>
#include <string>

#include "core/sketch.h"
#include "ergc/decode.h"

namespace ergc::api {

struct DecimatedSurface {
  Mesh mesh;
  std::size_t triangles_before = 0;  //!< the blended surface's
  //! The distance decimation added, relative to the original's diagonal (0
  //! when nothing was collapsed).
  double error_rel = 0;
};

//! The bound (relative) a default decimation of `sketch` holds:
//! kDefaultDecimationShare of the error it was encoded for, or
//! kDefaultDecimationError when it records none.
inline double default_decimation_error(const Sketch& sketch) {
  return sketch.error.max_error > 0 ? sketch.error.max_error * kDefaultDecimationShare
                                    : kDefaultDecimationError;
}

//! Decimates the blended surface of `sketch` as settings.max_error,
//! settings.decimate and settings.max_triangles ask (ergc/decode.h), or
//! returns it unchanged when they ask for nothing. Errors: kUsage for a
//! negative or non-finite max_error; "NAME: ..." (`name` the input's) kUsage
//! for a max_triangles the topology cannot reach, kInternal for a surface
//! the decimation cannot hold.
Expected<DecimatedSurface> decimate_decoded(Mesh blended, const Sketch& sketch,
                                            const std::string& name,
                                            const DecodeSettings& settings);

}  // namespace ergc::api
