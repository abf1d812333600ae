#include "cli/batch_inputs.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <map>
#include <system_error>

namespace ergc::cli {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The length of the mesh extension ending `name` (".ply", ".ply.gz"), or 0.
std::size_t mesh_extension_length(const std::string& name) {
  static const char* const kExtensions[] = {".obj", ".off", ".ply", ".stl", ".gltf", ".glb"};
  std::string base = lower(name);
  std::size_t gz = 0;
  if (ends_with(base, ".gz")) {
    gz = 3;
    base.resize(base.size() - 3);
  }
  for (const char* ext : kExtensions) {
    const std::string e = ext;
    if (base.size() > e.size() && ends_with(base, e)) return e.size() + gz;
  }
  return 0;
}

Expected<std::size_t> parse_count(const std::string& text) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    return usage_error("--shard: '" + text + "' is not a non-negative integer");
  }
  return value;
}

}  // namespace

Expected<Shard> parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return usage_error("--shard takes I/N, e.g. 0/16");
  auto index = parse_count(text.substr(0, slash));
  if (!index) return index.status();
  auto count = parse_count(text.substr(slash + 1));
  if (!count) return count.status();
  if (*count == 0 || *index >= *count) {
    return usage_error("--shard " + text + ": needs 0 <= I < N");
  }
  return Shard{*index, *count};
}

bool is_mesh_file_name(const std::string& name) { return mesh_extension_length(name) > 0; }

std::string erg_relative_path(const std::string& relative) {
  const std::size_t ext = mesh_extension_length(relative);
  return relative.substr(0, relative.size() - ext) + ".erg";
}

Expected<std::vector<BatchInput>> collect_batch_inputs(const std::vector<std::string>& arguments,
                                                       const std::string& output_directory) {
  std::vector<BatchInput> inputs;
  const auto add = [&](const fs::path& path, const std::string& relative) {
    std::error_code error;
    const std::uintmax_t size = fs::file_size(path, error);
    inputs.push_back({path.string(), relative, "", error ? 0 : size});
  };
  for (const std::string& argument : arguments) {
    std::error_code error;
    const fs::file_status status = fs::status(argument, error);
    if (!fs::is_directory(status)) {
      // A file given by name is taken whatever its extension; a missing one
      // fails when it is read, like the single-file verb.
      add(argument, fs::path(argument).filename().string());
      continue;
    }
    fs::recursive_directory_iterator it(argument, error), end;
    if (error)
      return usage_error(argument + ": cannot list the directory (" + error.message() + ")");
    for (; it != end; it.increment(error)) {
      if (error) break;
      std::error_code file_error;
      if (!it->is_regular_file(file_error)) continue;
      const std::string name = it->path().filename().string();
      if (!is_mesh_file_name(name)) continue;
      add(it->path(), it->path().lexically_relative(argument).generic_string());
    }
    if (error)
      return usage_error(argument + ": cannot list the directory (" + error.message() + ")");
  }
  std::sort(inputs.begin(), inputs.end(), [](const BatchInput& a, const BatchInput& b) {
    return a.relative != b.relative ? a.relative < b.relative : a.path < b.path;
  });
  // Meshes that differ only in their extension (elephant.obj, elephant.off)
  // keep it: elephant.obj.erg, elephant.off.erg. Decided on the whole list,
  // so every shard names them alike.
  std::map<std::string, std::size_t> claims;
  for (const BatchInput& input : inputs) ++claims[erg_relative_path(input.relative)];
  for (BatchInput& input : inputs) {
    const std::string relative = erg_relative_path(input.relative);
    input.output =
        (fs::path(output_directory) / (claims[relative] > 1 ? input.relative + ".erg" : relative))
            .string();
  }
  std::map<std::string, const BatchInput*> by_output;
  for (const BatchInput& input : inputs) {
    const auto [it, inserted] = by_output.emplace(input.output, &input);
    if (!inserted) {
      return usage_error(input.output + ": both " + it->second->path + " and " + input.path +
                         " would be written there; encode them separately");
    }
  }
  return inputs;
}

std::vector<BatchInput> select_shard(const std::vector<BatchInput>& inputs, Shard shard) {
  std::vector<BatchInput> share;
  for (std::size_t i = shard.index; i < inputs.size(); i += shard.count) share.push_back(inputs[i]);
  return share;
}

}  // namespace ergc::cli
