// `ergc info MESH [--json]`: the topology report of a mesh.
#pragma once

#include <CLI/CLI.hpp>

namespace ergc::cli {

//! Registers the verb; its result lands in `exit_code`.
void add_info_command(CLI::App& app, int& exit_code);

}  // namespace ergc::cli
