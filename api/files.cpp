#include "ergc/files.h"

#include "core/atomic_file.h"
#include "formats/gzip_input.h"

namespace ergc {

Expected<std::string> read_file(const std::string& path) { return formats::read_file_bytes(path); }

Status write_file(const std::string& path, std::string_view bytes) {
  return write_file_atomically(path, bytes);
}

}  // namespace ergc
