// `ergc graph MESH [-o OUT] [--slices N | --levels ...] [--direction D] [--json]`.
#pragma once

#include <CLI/CLI.hpp>

namespace ergc::cli {

void add_graph_command(CLI::App& app, int& exit_code);

}  // namespace ergc::cli
