// The file list of a batch `ergc encode`: directories expanded to the mesh
// files under them, each mapped to its output, and the deterministic shard.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ergc/status.h"

namespace ergc::cli {

//! One mesh of a batch.
struct BatchInput {
  std::string path;         //!< as found: the argument, or DIR/relative
  std::string relative;     //!< the path under its directory argument, or the file name
  std::string output;       //!< OUTPUT_DIR/relative with the mesh extension replaced by .erg
  std::uintmax_t size = 0;  //!< input bytes, to weigh progress and schedule large files first
};

//! `--shard I/N`: the inputs whose index in the sorted list is I modulo N.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
};

//! Parses "I/N" with 0 <= I < N; kUsage otherwise.
Expected<Shard> parse_shard(const std::string& text);

//! True for the mesh extensions a directory scan picks up, case-insensitively:
//! .obj .off .ply .stl .gltf .glb, each optionally followed by .gz.
bool is_mesh_file_name(const std::string& name);

//! `relative` with its mesh extension (and .gz) replaced by .erg
//! ("a/b.ply.gz" -> "a/b.erg"); any other name just gets .erg appended.
std::string erg_relative_path(const std::string& relative);

//! Expands `arguments` (files taken as given, directories scanned recursively
//! for mesh files, following no directory symlinks) into the batch, sorted by
//! relative path (then path). Inputs that differ only in their mesh extension
//! keep it ("a.obj.erg", "a.off.erg"). kUsage when an argument is neither a file nor a
//! directory that can be listed, or when two inputs would write the same
//! output. A missing file is kept: encoding it reports the error.
Expected<std::vector<BatchInput>> collect_batch_inputs(const std::vector<std::string>& arguments,
                                                       const std::string& output_directory);

//! The share `shard` of the sorted `inputs` (index % count == index).
std::vector<BatchInput> select_shard(const std::vector<BatchInput>& inputs, Shard shard);

}  // namespace ergc::cli
