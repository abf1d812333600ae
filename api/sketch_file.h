// A .erg container on disk: container/container.h plus the platform's safe
// file reading and atomic writing.
#pragma once

#include <string>

#include "container/container.h"

namespace ergc::api {

//! encode_sketch, then write_file_atomically: on failure nothing is written.
Status write_sketch(const std::string& path, const Sketch& sketch, bool draco = false,
                    ContainerInfo* info = nullptr);
//! read_file_bytes, then decode_sketch with the path as the name.
Expected<Sketch> read_sketch(const std::string& path, ContainerInfo* info = nullptr);

}  // namespace ergc::api
