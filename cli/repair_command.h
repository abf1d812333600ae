// `ergc repair IN -o OUT [--json]`: weld, clean, orient, split, fill holes.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "ergc/repair.h"

namespace ergc::cli {

void add_repair_command(CLI::App& app, int& exit_code);

//! The report's counts as JSON (also used by `--repair` on other verbs).
nlohmann::json repair_json(const ergc::RepairReport& report);

}  // namespace ergc::cli
