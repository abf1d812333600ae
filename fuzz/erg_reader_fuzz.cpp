// libFuzzer target for the .erg reader: any bytes must give a Sketch or a
// kBadInput status, never a crash, a hang or an outsized allocation; and
// whatever decodes (any version) must be accepted by the writer. Seeds: the
// golden files of every version in tests/data.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "formats/erg_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  ergc::formats::SketchFileInfo info;
  auto sketch = ergc::formats::decode_sketch(bytes, "fuzz.erg", &info);
  if (!sketch) {
    if (sketch.status().code() != ergc::StatusCode::kBadInput) std::abort();
    return 0;
  }
  auto again = ergc::formats::encode_sketch(*sketch, info.options);
  // A decodable file is a valid sketch, so the writer must accept it.
  if (!again) std::abort();
  return 0;
}
