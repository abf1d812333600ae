// What `graph` and `encode` share: the options that choose the levels, and
// reading (and repairing) the input mesh with its notes.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "cli/command_support.h"
#include "ergc/reeb_graph.h"
#include "ergc/repair.h"

namespace ergc::cli {

struct GraphInputOptions {
  std::string input;
  int slices = 32;
  std::string levels;
  std::string direction = "z";
  bool repair = false;
  CLI::Option* levels_option = nullptr;  //!< set by add_graph_input_options
  CLI::Option* slices_option = nullptr;  //!< set by add_graph_input_options
};

//! Adds MESH, --slices | --levels, --direction and --repair to `verb`.
void add_graph_input_options(CLI::App* verb, GraphInputOptions& options);

//! The graph settings the options ask for; progress stages go to the
//! terminal's status line (cli/progress.h).
Expected<GraphSettings> graph_settings(const GraphInputOptions& options);

//! The input mesh, read and, when asked, repaired. `clock` starts after the
//! file is read, so it times the verb's own work (DESIGN's `seconds`).
struct InputMesh {
  Mesh mesh;
  Stopwatch clock;
  std::optional<RepairReport> repairs;
};

//! Refuses an `output` that is the input, reads the mesh and repairs it when
//! asked (a note on stderr unless `quiet`). The Status carries the exit code.
Expected<InputMesh> read_input_mesh(const GraphInputOptions& options, const std::string& output,
                                    bool quiet);

//! `refusal` (an error of reeb_graph or encode on `input`) with the input's
//! name in front, and, when the mesh is not a closed orientable manifold and
//! was not repaired, the CLI's way out: `ergc repair` or `--repair`.
Status explain_refusal(const Status& refusal, const GraphInputOptions& options,
                       const InputMesh& input);

//! The note that the graph's build reoriented faces, unless quiet or none were.
void note_reoriented_faces(const std::string& input, const ReebGraph& graph, bool quiet);

}  // namespace ergc::cli
