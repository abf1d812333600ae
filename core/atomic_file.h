// Writing an output file so that readers only ever see the old file or the
// complete new one: a temporary file beside it, fsync, then rename.
#pragma once

#include <string>
#include <string_view>

#include "ergc/status.h"

namespace ergc {

//! Writes `bytes` to `path` atomically: a new temporary file in the same
//! directory ("DIR/.NAME.ergc-tmp-HOST-PID-XXXXXXXXXX", created exclusively so
//! it can never be an existing file), written in full, fsync'ed, then renamed
//! over `path` (and the directory fsync'ed). Before its first write into a
//! directory, a process removes the temporary files there that ergc processes
//! of this host which no longer exist left behind (killed by SIGKILL). An existing destination
//! keeps its permission bits; a new one gets 0666 minus the umask. On any failure the temporary
//! file is removed and `path` is untouched. Errors, all kUsage (the output cannot be written
//! there): `path` is empty, names a directory or another non-regular file, its directory does not
//! exist or is not writable, or writing, syncing or renaming fails (a full
//! disk or quota, a file-size limit, an I/O error).
Status write_file_atomically(const std::string& path, std::string_view bytes);

//! Unlinks every temporary file write_file_atomically is writing now.
//! Async-signal-safe: for a SIGINT/SIGTERM handler, which then lets the
//! signal end the process.
void remove_temporary_files();

//! True when `a` and `b` name the same existing file (same device and inode),
//! however they are spelled; false when either does not exist.
bool is_same_file(const std::string& a, const std::string& b);

//! kUsage "OUTPUT: refusing to overwrite the input file INPUT" when `output`
//! is `input`; ok otherwise. Call before reading and writing, so that an
//! output never replaces the file it was computed from.
Status refuse_to_overwrite_input(const std::string& input, const std::string& output);

}  // namespace ergc
