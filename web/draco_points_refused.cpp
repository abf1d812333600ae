// The container's Draco point stream (container/draco_points.h) in the
// WebAssembly build: refused. Linking Draco's decoder would add several
// hundred kilobytes for a stream no smaller than the default one at the
// sizes sketches have, so a `--draco` sketch gets a clear one-line error
// (kBadInput, through the container's usual message with file and byte).
#include "container/draco_points.h"

namespace ergc::container {

Expected<std::string> draco_encode_points(const std::vector<std::int32_t>&) {
  return internal_error("the WebAssembly decoder does not write Draco point streams");
}

std::string draco_decode_points(std::string_view, std::size_t, std::vector<std::int32_t>*) {
  return "a Draco point stream (an `ergc encode --draco` sketch), which the WebAssembly decoder "
         "does not read: encode without --draco";
}

}  // namespace ergc::container
