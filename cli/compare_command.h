// `ergc compare A B [--json] [--require-same-topology]`: the round-trip tester.
#pragma once

#include <CLI/CLI.hpp>

namespace ergc::cli {

//! Registers the verb; its result lands in `exit_code`.
void add_compare_command(CLI::App& app, int& exit_code);

}  // namespace ergc::cli
