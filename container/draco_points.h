// The Draco point stream of the .erg container: quantized 2D contour points
// as a Draco point cloud (one 2-component int32 attribute, sequential
// encoding, so point order is kept and values are exact). The only translation
// unit that includes Draco: libdraco exports an old tinygltf, so nothing else
// may see its headers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ergc/status.h"

namespace ergc::container {

//! Draco bytes for the points (x0, y0, x1, y1, ...); kInternal if Draco fails.
Expected<std::string> draco_encode_points(const std::vector<std::int32_t>& xy);

//! Decodes Draco bytes holding exactly `points` 2D int32 points into `xy`.
//! Returns an empty string on success, else what is wrong (for a kBadInput message).
std::string draco_decode_points(std::string_view bytes, std::size_t points,
                                std::vector<std::int32_t>* xy);

}  // namespace ergc::container
