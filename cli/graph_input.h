// What `graph` and `encode` share: the options that choose the levels, and the
// read -> (repair) -> prepare -> ERG pipeline with its notes.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "cli/command_support.h"
#include "erg/reeb_graph.h"
#include "repair/mesh_repair.h"

namespace ergc::cli {

struct GraphInputOptions {
  std::string input;
  int slices = 32;
  std::string levels;
  std::string direction = "z";
  bool repair = false;
  CLI::Option* levels_option = nullptr;  //!< set by add_graph_input_options
};

//! Adds MESH, --slices | --levels, --direction and --repair to `verb`.
void add_graph_input_options(CLI::App* verb, GraphInputOptions& options);

//! The mesh prepared and its ERG built. `clock` starts after the file is read,
//! so it times the verb's own work (DESIGN's `seconds`).
struct GraphRun {
  Stopwatch clock;
  erg::PreparedMesh prepared;
  erg::ReebGraph graph;
  erg::ErgTrace trace;
  std::optional<repair::RepairReport> repairs;
};

//! Parses the options, refuses an `output` that is the input, reads the mesh,
//! repairs it when asked, prepares it (notes on stderr unless `quiet`) and
//! builds the ERG (keeping the trace when `keep_trace`). The Status carries the
//! exit code.
Expected<std::unique_ptr<GraphRun>> run_graph_pipeline(const GraphInputOptions& options,
                                                       const std::string& output, bool quiet,
                                                       bool keep_trace);

}  // namespace ergc::cli
