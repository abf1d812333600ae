// `ergc encode MESH -o OUT.erg ...`: the shape sketch of a closed mesh (or of
// many, see cli/batch_encode.h), and the .erg branch of `ergc info`.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/graph_input.h"
#include "ergc/encode.h"
#include "ergc/sketch_info.h"
#include "ergc/status.h"

namespace ergc::cli {

//! Everything `encode` accepts. `in.input` is the single-file input; `inputs`
//! holds all positional arguments (several files or directories: batch mode).
struct EncodeCliOptions {
  GraphInputOptions in;
  std::vector<std::string> inputs;
  std::string output;
  int sections = 0;
  double tolerance = 0;
  //! The error bound; 0 when a fixed slicing was asked for (--slices,
  //! --levels, --sections or --tolerance), else --max-error or its default.
  double max_error = kDefaultMaxError;
  bool require_error = false;  //!< exit 4 when max_error is not reached
  int bits = 12;
  bool draco = false;
  double simplify = -1;
  bool json = false;
  int jobs = 0;       //!< batch worker threads; 0: std::thread::hardware_concurrency()
  std::string shard;  //!< "I/N", empty: all inputs
};

//! The outcome of encoding one mesh file: either `status` failed (its code is
//! `exit_code`), or the sketch was written to `output` and `json` holds the
//! single-file `--json` object.
struct EncodeResult {
  Status status;
  int exit_code = 0;
  bool abandoned = false;  //!< `begin_write` refused: nothing was written
  std::string output;
  nlohmann::json json;
  ContainerInfo info;
  std::size_t bytes = 0;
  std::uint64_t triangles = 0;
  double seconds = 0;  //!< the verb's own work (DESIGN's `seconds`)
  std::size_t points_before = 0;
  double tolerance = 0;
  std::size_t nodes = 0, arcs = 0;
  long genus = 0;
  bool morse_ok = false;
  EncodeReport report;
};

//! Reads `input`, builds its ERG and sketch with `options` and writes the .erg
//! to `output` atomically; notes go to stderr unless `quiet`. Prints nothing
//! else. When `begin_write` is given it is called just before the write; if it
//! returns false the file is abandoned (nothing written); otherwise
//! `end_write` is called right after the write, whether it succeeded or not.
//! Thread-safe: batch workers call it concurrently.
EncodeResult encode_mesh_file(const EncodeCliOptions& options, const std::string& input,
                              const std::string& output, bool quiet,
                              const std::function<bool()>& begin_write = {},
                              const std::function<void()>& end_write = {});

//! Registers the verb; its result lands in `exit_code`.
void add_encode_command(CLI::App& app, int& exit_code);

//! True when `path` names a .erg sketch: by extension, or by its magic bytes.
bool is_sketch_file(const std::string& path);

//! `ergc info FILE.erg [--json]`: header, graph counts, section sizes and the
//! original's genus per component. Returns the exit code.
int run_sketch_info(const std::string& path, bool json);

}  // namespace ergc::cli
