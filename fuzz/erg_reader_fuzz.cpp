// libFuzzer target for the .erg reader: any bytes must give a Sketch or a
// kBadInput status, never a crash, a hang or an outsized allocation; and
// whatever decodes (any version, and any prefix of a v4 file's chunks) must
// be accepted by the writer. Seeds: the
// golden files of every version in tests/data.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "container/container.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  ergc::ContainerInfo info;
  auto sketch = ergc::container::decode_sketch(bytes, "fuzz.erg", &info);
  if (!sketch) {
    if (sketch.status().code() != ergc::StatusCode::kBadInput) std::abort();
    return 0;
  }
  auto again = ergc::container::encode_sketch(*sketch, info.draco);
  // A decodable file is a valid sketch, so the writer must accept it.
  if (!again) std::abort();
  // So is every prefix of its chunks a byte budget reads.
  for (const ergc::ChunkInfo& chunk : info.chunks) {
    auto prefix = ergc::container::decode_sketch(bytes, "fuzz.erg", nullptr, chunk.bytes);
    if (!prefix || !ergc::container::encode_sketch(*prefix, info.draco)) std::abort();
  }
  return 0;
}
