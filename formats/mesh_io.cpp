// The dispatcher: picks a reader or writer by extension, inflates .gz input,
// refuses empty meshes, and keeps every exception inside the module.
#include "formats/mesh_io.h"

#include <new>

#include "core/atomic_file.h"
#include "core/parse_error.h"
#include "formats/compact_glb.h"
#include "formats/draco_glb.h"
#include "formats/gltf_io.h"
#include "formats/gzip_input.h"
#include "formats/mesh_writers.h"
#include "formats/obj_reader.h"
#include "formats/off_reader.h"
#include "formats/ply_reader.h"
#include "formats/stl_reader.h"

namespace ergc::formats {
namespace {

enum class Format { kUnknown, kObj, kOff, kPly, kStl, kGltf, kGlb };

struct PathFormat {
  Format format = Format::kUnknown;
  bool gzip = false;
  std::string extension;  // lower case, with the dot, without ".gz"
};

PathFormat classify(std::string_view path) {
  PathFormat result;
  const std::size_t slash = path.find_last_of('/');
  std::string_view file = slash == std::string_view::npos ? path : path.substr(slash + 1);
  if (has_gz_suffix(file)) {
    result.gzip = true;
    file.remove_suffix(3);
  }
  const std::size_t dot = file.find_last_of('.');
  if (dot == std::string_view::npos) return result;
  for (const char c : file.substr(dot)) {
    result.extension += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  }
  if (result.extension == ".obj") result.format = Format::kObj;
  if (result.extension == ".off") result.format = Format::kOff;
  if (result.extension == ".ply") result.format = Format::kPly;
  if (result.extension == ".stl") result.format = Format::kStl;
  if (result.extension == ".gltf") result.format = Format::kGltf;
  if (result.extension == ".glb") result.format = Format::kGlb;
  return result;
}

Status unknown_input_format(const std::string& name, const PathFormat& format) {
  return parse_error(name,
                     (format.extension.empty() ? std::string("no file extension")
                                               : "unknown extension " + quoted(format.extension)) +
                         " (expected .obj .off .ply .stl .gltf .glb, optionally .gz)");
}

Expected<Mesh> parse(std::string_view bytes, const std::string& name, Format format,
                     MeshReadInfo& info) {
  switch (format) {
    case Format::kObj:
      return read_obj(bytes, name, info);
    case Format::kOff:
      return read_off(bytes, name, info);
    case Format::kPly:
      return read_ply(bytes, name, info);
    case Format::kStl:
      return read_stl(bytes, name, info);
    case Format::kGltf:
    case Format::kGlb:
      return read_gltf(bytes, name, info);
    case Format::kUnknown:
      break;
  }
  return internal_error(name + ": no reader");
}

Expected<Mesh> read_bytes(std::string_view bytes, const std::string& name, const PathFormat& format,
                          MeshReadInfo& info) {
  if (bytes.empty())
    return parse_error(name, format.gzip ? "empty file (after gunzip)" : "empty file");
  Expected<Mesh> mesh = parse(bytes, name, format.format, info);
  if (!mesh) return mesh;
  if (mesh->triangles.empty()) {
    return parse_error(name, "no faces: the mesh is empty (" +
                                 std::to_string(mesh->positions.size()) + " vertices, 0 faces)");
  }
  const Status in_range = check_mesh(*mesh);
  if (!in_range.is_ok()) return in_range.with_context(name);
  return mesh;
}

// How much of an inflated file its format can read, where its header says:
// a binary PLY's elements at their largest. The rest is inflated to check it
// but not kept (a small header before a gigabyte of zeros costs kilobytes).
std::function<std::optional<std::uint64_t>(std::string_view)> extent_of(const PathFormat& format) {
  if (format.format == Format::kPly) return ply_binary_extent;
  return {};
}

template <typename Function>
auto guarded(const std::string& name, Function&& function) -> decltype(function()) {
  try {
    return function();
  } catch (const std::bad_alloc&) {
    return parse_error(name, "out of memory while reading");
  } catch (const std::exception& e) {
    return internal_error(name + ": unexpected error: " + e.what());
  } catch (...) {
    return internal_error(name + ": unexpected error");
  }
}

}  // namespace

Expected<Mesh> read_mesh(const std::string& path, MeshReadInfo* info) {
  return guarded(path, [&]() -> Expected<Mesh> {
    MeshReadInfo local;
    const PathFormat format = classify(path);
    if (format.format == Format::kUnknown) return unknown_input_format(path, format);
    Expected<std::string> bytes = read_file_bytes(path);
    if (!bytes) return bytes.status();
    if (format.gzip) {
      local.compressed = true;
      Expected<std::string> inflated = gunzip(*bytes, path, kMaxInflatedBytes, extent_of(format));
      if (!inflated) return inflated.status();
      *bytes = std::move(*inflated);
    }
    Expected<Mesh> mesh = read_bytes(*bytes, path, format, local);
    if (info != nullptr) *info = local;
    return mesh;
  });
}

Expected<Mesh> read_mesh_from_memory(std::string_view bytes, const std::string& name,
                                     MeshReadInfo* info) {
  return guarded(name, [&]() -> Expected<Mesh> {
    MeshReadInfo local;
    const PathFormat format = classify(name);
    if (format.format == Format::kUnknown) return unknown_input_format(name, format);
    std::string inflated_bytes;
    std::string_view input = bytes;
    if (format.gzip) {
      local.compressed = true;
      Expected<std::string> inflated = gunzip(bytes, name, kMaxInflatedBytes, extent_of(format));
      if (!inflated) return inflated.status();
      inflated_bytes = std::move(*inflated);
      input = inflated_bytes;
    }
    Expected<Mesh> mesh = read_bytes(input, name, format, local);
    if (info != nullptr) *info = local;
    return mesh;
  });
}

Status write_mesh(const Mesh& mesh, const std::string& path, const WriteSettings& settings,
                  const GlbSketch* sketch) {
  try {
    const PathFormat format = classify(path);
    if (format.gzip) return usage_error(path + ": compressed (.gz) output is not supported");
    const bool draco = settings.draco || settings.compression == GlbCompression::kDraco;
    if (draco && format.format != Format::kGlb) {
      return usage_error(path + ": Draco compression needs a .glb output");
    }
    if (!settings.is_plain() && format.format != Format::kGlb) {
      return usage_error(path + ": compression, quantization and normals need a .glb output");
    }
    const bool embeds = settings.sketch_embedding != SketchEmbedding::kNone;
    if (embeds && format.format != Format::kGlb) {
      return usage_error(path + ": an embedded sketch needs a .glb output");
    }
    if (embeds && sketch == nullptr) return internal_error(path + ": no sketch to embed");
    if (settings.position_bits < 0 || settings.position_bits > 16) {
      return usage_error(path + ": position bits must be 0 (float) to 16");
    }
    Expected<std::string> bytes = Status(StatusCode::kInternal, "no writer");
    switch (format.format) {
      case Format::kObj:
        bytes = write_obj_bytes(mesh);
        break;
      case Format::kOff:
        bytes = write_off_bytes(mesh);
        break;
      case Format::kPly:
        bytes = write_ply_bytes(mesh);
        break;
      case Format::kStl:
        bytes = write_stl_bytes(mesh);
        break;
      case Format::kGlb:
        if (settings.sketch_embedding == SketchEmbedding::kSketchOnly) {
          bytes = write_sketch_only_glb(*sketch);
        } else if (draco) {
          bytes = write_draco_glb(mesh, settings.position_bits > 0 ? settings.position_bits : 14,
                                  settings.normals, embeds ? sketch : nullptr);
        } else if (settings.is_plain()) {
          bytes = write_glb(mesh);
        } else {
          // Also the float, uncompressed GLB with a sketch: the plain
          // writer (tinygltf) has no place for one.
          bytes = write_compact_glb(
              mesh, {settings.position_bits, settings.normals,
                     settings.compression == GlbCompression::kMeshopt, embeds ? sketch : nullptr});
        }
        break;
      case Format::kGltf:
        bytes = write_gltf_embedded(mesh);
        break;
      case Format::kUnknown:
        return usage_error(
            path + ": unknown output format " +
            (format.extension.empty() ? std::string("(no extension)") : quoted(format.extension)) +
            " (expected .obj .off .ply .stl .glb .gltf)");
    }
    if (!bytes) return bytes.status().with_context(path);
    return write_file_atomically(path, *bytes);
  } catch (const std::bad_alloc&) {
    return internal_error(path + ": out of memory while writing");
  } catch (const std::exception& e) {
    return internal_error(path + ": unexpected error: " + e.what());
  }
}

}  // namespace ergc::formats
