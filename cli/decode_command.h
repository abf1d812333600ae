// `ergc decode FILE.erg -o OUT [--draco] [--json]`: the surface a sketch
// describes, checked against the original's topology, as glTF/OBJ/PLY/OFF/STL.
#pragma once

#include <CLI/CLI.hpp>

namespace ergc::cli {

//! Registers the verb; its result lands in `exit_code`.
void add_decode_command(CLI::App& app, int& exit_code);

}  // namespace ergc::cli
