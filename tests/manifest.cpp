#include "tests/manifest.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

#include "tests/helpers.h"

namespace ergc::test {
namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) fields.push_back(field);
  if (!line.empty() && line.back() == sep) fields.emplace_back();
  return fields;
}

long number_or(const std::string& text, long fallback) {
  try {
    return std::stol(text);
  } catch (...) {
    return fallback;
  }
}

// "3", "26x0" or "6,4,2" into a sorted list.
std::vector<long> parse_genus(const std::string& text) {
  std::vector<long> genus;
  if (text.empty() || text == "-") return genus;
  if (const auto x = text.find('x'); x != std::string::npos) {
    genus.assign(static_cast<std::size_t>(std::stol(text.substr(0, x))),
                 std::stol(text.substr(x + 1)));
  } else {
    for (const std::string& g : split(text, ',')) genus.push_back(std::stol(g));
  }
  std::sort(genus.begin(), genus.end());
  return genus;
}

}  // namespace

std::string test_name(const ManifestRow& row) {
  std::string name = row.file;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

std::vector<ManifestRow> read_manifest() {
  const std::string path = shared_mesh("MANIFEST.tsv");
  std::vector<ManifestRow> rows;
  if (path.empty()) return rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::size_t> column;
  const std::vector<std::string> header = split(line, '\t');
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line, '\t');
    if (f.size() < header.size()) continue;
    ManifestRow row;
    row.file = f[column["file"]];
    row.category = f[column["category"]];
    row.defect = f[column["defect"]];
    row.vertices = number_or(f[column["V"]], -1);
    row.faces = number_or(f[column["F"]], -1);
    row.components = number_or(f[column["components"]], -1);
    row.closed = f[column["closed"]] == "yes";
    row.all_triangles = f[column["all_triangles"]] == "yes";
    row.genus = parse_genus(f[column["genus"]]);
    row.euler = number_or(f[column["euler"]], 0);
    rows.push_back(row);
  }
  return rows;
}

std::vector<ManifestRow> manifest_rows(std::initializer_list<const char*> categories) {
  std::vector<ManifestRow> selected;
  for (const ManifestRow& row : read_manifest()) {
    for (const char* c : categories) {
      if (row.category == c) selected.push_back(row);
    }
  }
  return selected;
}

}  // namespace ergc::test
