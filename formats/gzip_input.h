// Reading input files whole, and inflating gzip data with a bound on the
// output so that a small malicious file cannot exhaust memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "ergc/status.h"

namespace ergc::formats {

//! The largest file read_file_bytes accepts (4 GiB).
inline constexpr std::uint64_t kMaxInputBytes = std::uint64_t{4} << 30;
//! The largest output gunzip produces by default (4 GiB).
inline constexpr std::uint64_t kMaxInflatedBytes = std::uint64_t{4} << 30;

//! The whole content of the regular file at `path`.
//! Errors (kBadInput): missing or unreadable file, not a regular file (a
//! directory, a FIFO, a device), larger than kMaxInputBytes. Messages name
//! the path: "PATH: cannot open (No such file or directory)".
Expected<std::string> read_file_bytes(const std::string& path);

//! True when `bytes` starts with the gzip magic number 1f 8b.
bool has_gzip_magic(std::string_view bytes);

//! Inflates gzip data (one or more concatenated members; zlib streams are
//! accepted too). `name` names the input in messages. Fails with kBadInput on
//! corrupt or truncated data, trailing garbage, when the output would exceed
//! `max_output` bytes, or when past 64 MiB it is more than 100 times the input
//! (a decompression bomb). Allocates at most about twice the output so far.
//!
//! `extent`, when given, is asked (once at least 64 KiB are out, or at the
//! end) how many bytes the data's own header says it can use; past that
//! many, the rest is still inflated and checked (checksum, bomb ratio) but not
//! kept, so that memory follows what the format can read, not what the
//! archive holds.
Expected<std::string> gunzip(
    std::string_view compressed, const std::string& name,
    std::uint64_t max_output = kMaxInflatedBytes,
    const std::function<std::optional<std::uint64_t>(std::string_view head)>& extent = {});

//! True when `path` ends in ".gz" (case-insensitive).
bool has_gz_suffix(std::string_view path);

//! Reads the file at `path` and inflates it when its name ends in ".gz";
//! sets `*compressed` (when given) to whether it did.
Expected<std::string> read_input_file(const std::string& path, bool* compressed = nullptr);

}  // namespace ergc::formats
