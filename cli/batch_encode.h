// `ergc encode A B DIR/ ... -o OUT_DIR [-j N] [--shard I/N]`: many meshes in
// parallel, each failure reported and the rest finished, interrupts leaving
// only complete outputs.
#pragma once

#include "cli/encode_command.h"

namespace ergc::cli {

//! The encode help's footer: batch mode, its output and exit codes.
extern const char* const kBatchHelp;

//! True when `options` asks for a batch: several inputs, a directory, or --shard.
bool is_batch(const EncodeCliOptions& options);

//! Encodes every mesh of the batch with a pool of `options.jobs` threads, the
//! largest files first. Reports one line per file (or one JSON object per file
//! and a summary under --json), a progress bar on a terminal. SIGINT/SIGTERM
//! stop scheduling, abandon files not yet being written, wait for the writes
//! in flight and exit 130/143 at once. Returns 0 when every file was encoded,
//! otherwise the highest exit code among the failures (3 unreadable, 4
//! topology refused; 2 or 1 for an unwritable output or an internal error);
//! 2 for bad batch arguments.
int run_batch_encode(const EncodeCliOptions& options);

}  // namespace ergc::cli
