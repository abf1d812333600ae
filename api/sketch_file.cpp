#include "api/sketch_file.h"

#include "core/atomic_file.h"
#include "formats/gzip_input.h"

namespace ergc::api {

Status write_sketch(const std::string& path, const Sketch& sketch, bool draco,
                    ContainerInfo* info) {
  auto bytes = container::encode_sketch(sketch, draco, info);
  if (!bytes) return bytes.status();
  return write_file_atomically(path, *bytes);
}

Expected<Sketch> read_sketch(const std::string& path, ContainerInfo* info) {
  auto bytes = formats::read_file_bytes(path);
  if (!bytes) return bytes.status();
  return container::decode_sketch(*bytes, path, info);
}

}  // namespace ergc::api
