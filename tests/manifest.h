// Rows of ../shared/meshes/MANIFEST.tsv: the corpus with its measured topology.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace ergc::test {

struct ManifestRow {
  std::string file;      //!< relative to the corpus folder, e.g. "good/bunny.off"
  std::string category;  //!< good, valid or bad
  std::string defect;    //!< none, malformed_file, open, ...
  long vertices = -1, faces = -1, components = -1;
  bool closed = false;
  bool all_triangles = false;
  std::vector<long> genus;  //!< per component, sorted; empty when undefined
  long euler = 0;
};

//! gtest prints a row by its file name.
inline void PrintTo(const ManifestRow& row, std::ostream* out) { *out << row.file; }

//! A gtest parameter name for a row: its file with every character that is
//! not a letter or digit replaced by '_' ("good/bunny.off" -> good_bunny_off).
std::string test_name(const ManifestRow& row);
struct ManifestRowName {
  template <typename ParamInfo>
  std::string operator()(const ParamInfo& info) const {
    return test_name(info.param);
  }
};

//! All rows, or none when the corpus is absent.
std::vector<ManifestRow> read_manifest();

//! The rows whose category is one of `categories` ("good", "valid", "bad").
std::vector<ManifestRow> manifest_rows(std::initializer_list<const char*> categories);

}  // namespace ergc::test
