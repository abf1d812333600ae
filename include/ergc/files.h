// Reading and writing whole files the way every ergc verb does: only regular
// files are read, and every write is atomic.
#pragma once

#include <string>
#include <string_view>

#include "ergc/export.h"
#include "ergc/status.h"

namespace ergc {

//! The bytes of the regular file at `path`. A FIFO, device or directory is
//! refused before it is opened (it could block or never end). Errors:
//! kBadInput "PATH: what" for a missing, unreadable or irregular file.
ERGC_API Expected<std::string> read_file(const std::string& path);

//! Writes `bytes` to `path` through a temporary file beside it and a rename,
//! so a failure never leaves a half-written file or clobbers what was there.
//! Errors: kUsage "PATH: what" for an unwritable path or a full disk.
ERGC_API Status write_file(const std::string& path, std::string_view bytes);

}  // namespace ergc
