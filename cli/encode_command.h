// `ergc encode MESH -o OUT.erg ...`: the shape sketch of a closed mesh, and
// the .erg branch of `ergc info`.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace ergc::cli {

//! Registers the verb; its result lands in `exit_code`.
void add_encode_command(CLI::App& app, int& exit_code);

//! True when `path` names a .erg sketch: by extension, or by its magic bytes.
bool is_sketch_file(const std::string& path);

//! `ergc info FILE.erg [--json]`: header, graph counts, section sizes and the
//! original's genus per component. Returns the exit code.
int run_sketch_info(const std::string& path, bool json);

}  // namespace ergc::cli
