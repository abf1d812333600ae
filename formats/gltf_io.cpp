// The one translation unit that compiles tinygltf. Debian's libdraco exports
// symbols of its own, older tinygltf, so ours is renamed into ergc_tinygltf and
// never linked from elsewhere (see formats/CMakeLists.txt).
#define tinygltf ergc_tinygltf
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_USE_CPP14
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-variable"
#pragma GCC diagnostic ignored "-Wpedantic"
#ifndef __clang__  // a GCC-only warning (clang builds the sanitized suite)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <tiny_gltf.h>
#pragma GCC diagnostic pop

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <new>
#include <optional>
#include <sstream>

#include "core/byte_order.h"
#include "core/huge_pages.h"
#include "core/memory.h"
#include "core/parse_error.h"
#include "ergc/version.h"
#include "formats/draco_glb.h"
#include "formats/gltf_io.h"
#include "formats/gzip_input.h"
#include "formats/json_nesting.h"
#include "formats/meshopt_buffers.h"
#include "formats/sketch_glb.h"
#include "formats/vertex_welding.h"

namespace ergc::formats {
namespace {

namespace gltf = ::ergc_tinygltf;

//! Where the JSON rewrite below keeps a Draco primitive's index accessor.
constexpr const char* kDracoIndicesKey = "ergc_indices";

//! The extension object the JSON rewrite below puts on a meshopt fallback
//! buffer, whose data it replaces by a single byte.
constexpr const char* kMeshoptPlaceholderKey = "ERGC_meshopt_placeholder";

//! The two names of the meshopt buffer view compression, same layout.
constexpr std::array<const char*, 2> kMeshoptExtensions = {"EXT_meshopt_compression",
                                                           "KHR_meshopt_compression"};

//! A scene may instance its meshes many times; refuse to build more than this.
constexpr std::size_t kMaxSceneTriangles = std::size_t{1} << 27;
constexpr std::size_t kMaxSceneVertices = std::size_t{1} << 26;

// ---------------------------------------------------------------------------
// File access for external buffers: only regular files inside the glTF's own
// directory, and never through an absolute path, "..", or a symbolic link
// (of the file or of a folder on the way) that leads out of it: the check is
// made on the real paths, so that a server converting uploads cannot be made
// to read its own files.

struct FileAccess {
  std::string base_dir;
  std::string real_base_dir;  // realpath of base_dir; empty when it has none
};

std::string real_path(const std::string& path) {
  char* resolved = ::realpath(path.c_str(), nullptr);
  if (resolved == nullptr) return {};
  std::string result(resolved);
  std::free(resolved);
  return result;
}

bool below(const std::string& path, const std::string& directory) {
  const std::string prefix = directory.back() == '/' ? directory : directory + "/";
  return path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0;
}

// Whether the path's text stays below the glTF's directory: no absolute
// path, no URL, no ".." component.
bool spelled_inside_base(const std::string& path, const FileAccess& access) {
  if (!below(path, access.base_dir)) return false;
  const std::string_view relative = std::string_view(path).substr(
      access.base_dir.size() + (access.base_dir.back() == '/' ? 0 : 1));
  if (relative.front() == '/' || relative.find("://") != std::string_view::npos) return false;
  std::size_t start = 0;
  while (start <= relative.size()) {
    std::size_t end = relative.find('/', start);
    if (end == std::string_view::npos) end = relative.size();
    if (relative.substr(start, end - start) == "..") return false;
    start = end + 1;
  }
  return true;
}

// The real path of `path` when it names a file inside the glTF's directory,
// else nothing. Callers open the real path, which has no link left to follow.
std::optional<std::string> resolve_inside_base(const std::string& path, const FileAccess& access) {
  if (!spelled_inside_base(path, access) || access.real_base_dir.empty()) return std::nullopt;
  std::string real = real_path(path);
  if (real.empty() || !below(real, access.real_base_dir)) return std::nullopt;
  return real;
}

// Existence only; read_whole_file refuses what lies outside, with a message
// that says so.
bool file_exists(const std::string& path, void* user) {
  const auto& access = *static_cast<const FileAccess*>(user);
  struct stat info {};
  return spelled_inside_base(path, access) && ::stat(path.c_str(), &info) == 0 &&
         S_ISREG(info.st_mode);
}

std::string expand_file_path(const std::string& path, void*) { return path; }

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user) {
  const auto& access = *static_cast<const FileAccess*>(user);
  const std::optional<std::string> real = resolve_inside_base(path, access);
  if (!real.has_value()) {
    if (err != nullptr) {
      *err += "refused: it lies outside the glTF's directory";
    }
    return false;
  }
  Expected<std::string> bytes = read_file_bytes(*real);
  if (!bytes) {
    if (err != nullptr) *err += bytes.status().message();
    return false;
  }
  out->assign(bytes->begin(), bytes->end());
  return true;
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
  if (err != nullptr) *err += "writing files is disabled";
  return false;
}

// Images are never decoded: only geometry is read.
bool ignore_image(gltf::Image*, const int, std::string*, std::string*, int, int,
                  const unsigned char*, int, void*) {
  return true;
}

std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (text.size() > 200) text = text.substr(0, 200) + "...";
  return text;
}

std::string directory_of(const std::string& name) {
  const std::size_t slash = name.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return name.substr(0, slash);
}

// Checks the GLB container (header and chunk table) before tinygltf sees it;
// returns the length the header declares.
Expected<std::size_t> check_glb(std::string_view bytes, const std::string& name) {
  if (bytes.size() < 12) return parse_error(name, "GLB shorter than its 12-byte header");
  const std::uint32_t version = load_le<std::uint32_t>(bytes.data() + 4);
  const std::uint32_t length = load_le<std::uint32_t>(bytes.data() + 8);
  if (version != 2) {
    return parse_error_at_byte(
        name, "GLB version " + std::to_string(version) + " (only 2 is supported)", 4);
  }
  if (length > bytes.size()) {
    return parse_error_at_byte(name,
                               "file ends before the end of the GLB (header says " +
                                   std::to_string(length) + " bytes, file has " +
                                   std::to_string(bytes.size()) + ")",
                               bytes.size());
  }
  std::size_t offset = 12;
  int chunk = 0;
  while (offset < length) {
    if (length - offset < 8) return parse_error_at_byte(name, "truncated GLB chunk header", offset);
    const std::uint32_t chunk_length = load_le<std::uint32_t>(bytes.data() + offset);
    const std::uint32_t chunk_type = load_le<std::uint32_t>(bytes.data() + offset + 4);
    if (chunk_length > length - offset - 8) {
      return parse_error_at_byte(name,
                                 "GLB chunk " + std::to_string(chunk) + " (" +
                                     std::to_string(chunk_length) + " bytes) overruns the file",
                                 offset);
    }
    if (chunk == 0 && chunk_type != 0x4E4F534Au) {
      return parse_error_at_byte(name, "first GLB chunk is not JSON", offset + 4);
    }
    if (chunk == 0) {
      ERGC_RETURN_IF_ERROR(check_json_nesting(bytes.substr(offset + 8, chunk_length), name,
                                              kMaxJsonNesting, offset + 8));
    }
    offset += 8 + std::size_t{chunk_length};
    ++chunk;
  }
  if (chunk == 0) return parse_error(name, "GLB has no JSON chunk");
  return static_cast<std::size_t>(length);
}

// ---------------------------------------------------------------------------
// Accessors, read with every offset and length checked against the buffers.

int component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

double load_component(const unsigned char* p, int component_type, bool normalized) {
  const char* c = reinterpret_cast<const char*>(p);
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = load_le<std::int8_t>(c);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double v = load_le<std::uint8_t>(c);
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double v = load_le<std::int16_t>(c);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double v = load_le<std::uint16_t>(c);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return load_le<std::uint32_t>(c);
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return load_le<float>(c);
    default:
      return 0;
  }
}

class AccessorReader {
 public:
  AccessorReader(const gltf::Model& model, const std::string& name) : model_(model), name_(name) {}

  // The bytes [offset, offset + size) of buffer view `view`, or an error.
  Expected<const unsigned char*> view_bytes(int view, std::size_t offset, std::size_t size,
                                            std::size_t* view_stride, const std::string& what) {
    if (view < 0 || static_cast<std::size_t>(view) >= model_.bufferViews.size()) {
      return error(what + " refers to buffer view " + std::to_string(view) + " of " +
                   std::to_string(model_.bufferViews.size()));
    }
    Expected<std::string_view> data = view_data(static_cast<std::size_t>(view));
    if (!data) return data.status();
    if (offset > data->size() || size > data->size() - offset) {
      return error(what + " overruns buffer view " + std::to_string(view) + " (" +
                   std::to_string(data->size()) + " bytes)");
    }
    if (view_stride != nullptr) {
      *view_stride = model_.bufferViews[static_cast<std::size_t>(view)].byteStride;
    }
    return reinterpret_cast<const unsigned char*>(data->data()) + offset;
  }
  // Calls visit(i, values) for each element i of accessor `index`, `values`
  // pointing at its `components` components as doubles. Dense data is read in
  // place; a sparse accessor is materialised first.
  template <typename Visit>
  Status for_each(int index, int components, std::size_t* count_out, Visit&& visit) {
    const std::string what = "accessor " + std::to_string(index);
    if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size()) {
      return error("reference to accessor " + std::to_string(index) + " of " +
                   std::to_string(model_.accessors.size()));
    }
    const gltf::Accessor& accessor = model_.accessors[static_cast<std::size_t>(index)];
    const int wanted_type = components == 1 ? TINYGLTF_TYPE_SCALAR : TINYGLTF_TYPE_VEC3;
    if (accessor.type != wanted_type) {
      return error(what + " has type " + std::to_string(accessor.type) + ", expected " +
                   (components == 1 ? "SCALAR" : "VEC3"));
    }
    const int size = component_size(accessor.componentType);
    if (size == 0) {
      return error(what + " has unsupported component type " +
                   std::to_string(accessor.componentType));
    }
    const std::size_t count = accessor.count;
    const std::size_t element = static_cast<std::size_t>(size * components);
    *count_out = count;
    if (accessor.bufferView < 0 && !accessor.sparse.isSparse) {
      return error(what + " has neither a buffer view nor sparse values");
    }
    const unsigned char* dense = nullptr;
    std::size_t stride = element;
    if (accessor.bufferView >= 0 && count > 0) {
      std::size_t view_stride = 0;
      Expected<const unsigned char*> probe =
          view_bytes(accessor.bufferView, accessor.byteOffset, 0, &view_stride, what);
      if (!probe) return probe.status();
      if (view_stride != 0) stride = view_stride;
      if (stride < element) return error(what + " has a byte stride smaller than its elements");
      if (count - 1 > (std::numeric_limits<std::size_t>::max() - element) / stride) {
        return error(what + " overruns its buffer view");
      }
      Expected<const unsigned char*> data = view_bytes(
          accessor.bufferView, accessor.byteOffset, (count - 1) * stride + element, nullptr, what);
      if (!data) return data.status();
      dense = *data;
    }
    double values[4] = {0, 0, 0, 0};
    if (!accessor.sparse.isSparse) {
      const bool plain_float =
          accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && !accessor.normalized;
      const unsigned char* p = dense;
      for (std::size_t i = 0; i < count; ++i, p += stride) {
        for (int c = 0; c < components; ++c) {
          values[c] = plain_float ? load_le<float>(reinterpret_cast<const char*>(p) + 4 * c)
                                  : load_component(p + size * c, accessor.componentType,
                                                   accessor.normalized);
        }
        ERGC_RETURN_IF_ERROR(visit(i, values));
      }
      return Status::ok();
    }
    // Sparse: zeros (or the dense data), then the listed replacements. A sparse
    // accessor without data may not claim absurdly many elements.
    if (dense == nullptr && count > (std::size_t{1} << 26)) {
      return error(what + " has an absurd count " + std::to_string(count));
    }
    std::vector<double> all(count * static_cast<std::size_t>(components), 0.0);
    if (dense != nullptr) {
      for (std::size_t i = 0; i < count; ++i) {
        for (int c = 0; c < components; ++c) {
          all[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
              load_component(dense + i * stride + static_cast<std::size_t>(size * c),
                             accessor.componentType, accessor.normalized);
        }
      }
    }
    ERGC_RETURN_IF_ERROR(apply_sparse(accessor, what, components, &all));
    for (std::size_t i = 0; i < count; ++i) {
      ERGC_RETURN_IF_ERROR(visit(i, all.data() + i * static_cast<std::size_t>(components)));
    }
    return Status::ok();
  }

  Status error(const std::string& what) const { return parse_error(name_, what); }

 private:
  // The bytes of buffer view `view`: a range of its buffer, or what its
  // meshopt extension decodes to (decoded on first use, then kept, so that
  // views no triangle needs are never decoded).
  Expected<std::string_view> view_data(std::size_t view) {
    const gltf::BufferView& bv = model_.bufferViews[view];
    for (const char* extension : kMeshoptExtensions) {
      const auto found = bv.extensions.find(extension);
      if (found == bv.extensions.end()) continue;
      auto decoded = decoded_views_.find(view);
      if (decoded == decoded_views_.end()) {
        Expected<std::vector<unsigned char>> bytes = decode_meshopt(view, extension, found->second);
        if (!bytes) return bytes.status();
        decoded = decoded_views_.emplace(view, std::move(*bytes)).first;
      }
      return std::string_view(reinterpret_cast<const char*>(decoded->second.data()),
                              decoded->second.size());
    }
    const std::string what = "buffer view " + std::to_string(view);
    Expected<std::string_view> buffer = buffer_data(bv.buffer, what);
    if (!buffer) return buffer.status();
    if (bv.byteOffset > buffer->size() || bv.byteLength > buffer->size() - bv.byteOffset) {
      return error(what + " overruns buffer " + std::to_string(bv.buffer) + " (" +
                   std::to_string(buffer->size()) + " bytes)");
    }
    return buffer->substr(bv.byteOffset, bv.byteLength);
  }

  // The bytes of buffer `index`, which `what` refers to; a meshopt fallback
  // buffer has none to give.
  Expected<std::string_view> buffer_data(int index, const std::string& what) const {
    if (index < 0 || static_cast<std::size_t>(index) >= model_.buffers.size()) {
      return error(what + " refers to buffer " + std::to_string(index) + " of " +
                   std::to_string(model_.buffers.size()));
    }
    const gltf::Buffer& buffer = model_.buffers[static_cast<std::size_t>(index)];
    if (buffer.extensions.count(kMeshoptPlaceholderKey) != 0) {
      return error(what + " refers to buffer " + std::to_string(index) +
                   ", a meshopt fallback buffer that holds no data");
    }
    return std::string_view(reinterpret_cast<const char*>(buffer.data.data()), buffer.data.size());
  }

  // Buffer view `view` decoded from its `extension` object (EXT_ or
  // KHR_meshopt_compression), after checking the object against the view and
  // its source range against the buffer.
  Expected<std::vector<unsigned char>> decode_meshopt(std::size_t view, const char* extension,
                                                      const gltf::Value& object) {
    const gltf::BufferView& bv = model_.bufferViews[view];
    const std::string what = "buffer view " + std::to_string(view) + " (" + extension + ")";
    if (!object.IsObject()) return error(what + " is not an object");
    // A non-negative integer property, or nothing (absent or malformed).
    const auto size_property = [&object](const char* key) -> std::optional<std::size_t> {
      if (!object.Has(key) || !object.Get(key).IsNumber()) return std::nullopt;
      const double value = object.Get(key).GetNumberAsDouble();
      if (!(value >= 0 && value <= 9007199254740992.0) || value != std::floor(value)) {
        return std::nullopt;
      }
      return static_cast<std::size_t>(value);
    };
    const auto string_property = [&object](const char* key, const char* otherwise) {
      if (!object.Has(key)) return std::optional<std::string>(otherwise);
      if (!object.Get(key).IsString()) return std::optional<std::string>();
      return std::optional<std::string>(object.Get(key).Get<std::string>());
    };
    const std::optional<std::size_t> buffer = size_property("buffer");
    const std::optional<std::size_t> byte_offset =
        object.Has("byteOffset") ? size_property("byteOffset") : std::optional<std::size_t>(0);
    const std::optional<std::size_t> byte_length = size_property("byteLength");
    const std::optional<std::size_t> byte_stride = size_property("byteStride");
    const std::optional<std::size_t> count = size_property("count");
    for (const auto& [key, value] :
         {std::pair{"buffer", buffer}, std::pair{"byteOffset", byte_offset},
          std::pair{"byteLength", byte_length}, std::pair{"byteStride", byte_stride},
          std::pair{"count", count}}) {
      if (!value.has_value()) return error(what + " has no valid " + key);
    }
    const std::optional<std::string> mode_text = string_property("mode", "");
    const std::optional<std::string> filter_text = string_property("filter", "NONE");
    const std::optional<MeshoptMode> mode =
        mode_text ? meshopt_mode(*mode_text) : std::optional<MeshoptMode>();
    if (!mode) {
      return error(what + " has mode " + ergc::quoted(mode_text.value_or("(not a string)")) +
                   ", which ergc cannot read (ATTRIBUTES, TRIANGLES or INDICES)");
    }
    const std::optional<MeshoptFilter> filter =
        filter_text ? meshopt_filter(*filter_text) : std::optional<MeshoptFilter>();
    if (!filter) {
      return error(what + " has filter " + ergc::quoted(filter_text.value_or("(not a string)")) +
                   ", which ergc cannot read (NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL)");
    }
    if (*buffer > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      return error(what + " refers to buffer " + std::to_string(*buffer) + " of " +
                   std::to_string(model_.buffers.size()));
    }
    Expected<std::string_view> source = buffer_data(static_cast<int>(*buffer), what);
    if (!source) return source.status();
    if (*byte_offset > source->size() || *byte_length > source->size() - *byte_offset) {
      return error(what + " overruns buffer " + std::to_string(*buffer) + " (" +
                   std::to_string(source->size()) + " bytes)");
    }
    // The spec's consistency rules, which also keep the accessors' reading of
    // the view within what is decoded.
    if (bv.byteStride != 0 && bv.byteStride != *byte_stride) {
      return error(what + " has byteStride " + std::to_string(*byte_stride) +
                   " but its buffer view " + std::to_string(bv.byteStride));
    }
    if (*byte_stride != 0 &&
        (bv.byteLength % *byte_stride != 0 || bv.byteLength / *byte_stride != *count)) {
      return error(what + " decodes " + std::to_string(*count) + " elements of " +
                   std::to_string(*byte_stride) + " bytes but its buffer view holds " +
                   std::to_string(bv.byteLength) + " bytes");
    }
    const MeshoptView compressed{source->substr(*byte_offset, *byte_length), *count, *byte_stride,
                                 *mode, *filter};
    Expected<std::vector<unsigned char>> decoded =
        decode_meshopt_view(compressed, available_memory_bytes() / 2);
    if (!decoded) return error(what + ": " + decoded.status().message());
    return decoded;
  }

  Status apply_sparse(const gltf::Accessor& accessor, const std::string& what, int components,
                      std::vector<double>* values) {
    const int sparse_count = accessor.sparse.count;
    if (sparse_count < 0 || static_cast<std::size_t>(sparse_count) > accessor.count) {
      return error(what + " has a bad sparse count " + std::to_string(sparse_count));
    }
    const int index_type = accessor.sparse.indices.componentType;
    const int index_size = component_size(index_type);
    if (index_size == 0 || index_type == TINYGLTF_COMPONENT_TYPE_FLOAT ||
        index_type == TINYGLTF_COMPONENT_TYPE_BYTE || index_type == TINYGLTF_COMPONENT_TYPE_SHORT) {
      return error(what + " has a bad sparse index type");
    }
    const auto n = static_cast<std::size_t>(sparse_count);
    const int value_size = component_size(accessor.componentType);
    if (accessor.sparse.indices.byteOffset < 0 || accessor.sparse.values.byteOffset < 0) {
      return error(what + " has a negative sparse offset");
    }
    Expected<const unsigned char*> indices =
        view_bytes(accessor.sparse.indices.bufferView,
                   static_cast<std::size_t>(accessor.sparse.indices.byteOffset),
                   n * static_cast<std::size_t>(index_size), nullptr, what + " sparse indices");
    if (!indices) return indices.status();
    Expected<const unsigned char*> sparse_values = view_bytes(
        accessor.sparse.values.bufferView,
        static_cast<std::size_t>(accessor.sparse.values.byteOffset),
        n * static_cast<std::size_t>(value_size * components), nullptr, what + " sparse values");
    if (!sparse_values) return sparse_values.status();
    for (std::size_t i = 0; i < n; ++i) {
      const auto target = static_cast<std::size_t>(
          load_component(*indices + i * static_cast<std::size_t>(index_size), index_type, false));
      if (target >= accessor.count) {
        return error(what + " sparse index " + std::to_string(target) + " is out of range");
      }
      for (int c = 0; c < components; ++c) {
        (*values)[target * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
            load_component(*sparse_values + (i * static_cast<std::size_t>(components) +
                                             static_cast<std::size_t>(c)) *
                                                static_cast<std::size_t>(value_size),
                           accessor.componentType, accessor.normalized);
      }
    }
    return Status::ok();
  }

  const gltf::Model& model_;
  const std::string& name_;
  std::map<std::size_t, std::vector<unsigned char>> decoded_views_;
};

// ---------------------------------------------------------------------------
// Node transforms: column-major 4x4 matrices, as glTF stores them.

using Matrix = std::array<double, 16>;

constexpr Matrix kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix m{};
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += a[k * 4 + row] * b[col * 4 + k];
      m[col * 4 + row] = sum;
    }
  }
  return m;
}

Vec3 transform_point(const Matrix& m, const Vec3& p) {
  return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12],
          m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
          m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}

double determinant3(const Matrix& m) {
  return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
         m[8] * (m[1] * m[6] - m[5] * m[2]);
}

bool all_finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

Expected<Matrix> local_matrix(const gltf::Node& node, std::size_t index, const std::string& name) {
  const std::string what = "node " + std::to_string(index);
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16 || !all_finite(node.matrix)) {
      return parse_error(name, what + " has a malformed matrix");
    }
    Matrix m;
    std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
    return m;
  }
  if ((!node.translation.empty() && node.translation.size() != 3) ||
      (!node.rotation.empty() && node.rotation.size() != 4) ||
      (!node.scale.empty() && node.scale.size() != 3) || !all_finite(node.translation) ||
      !all_finite(node.rotation) || !all_finite(node.scale)) {
    return parse_error(name, what + " has a malformed translation, rotation or scale");
  }
  Matrix t = kIdentity, r = kIdentity, s = kIdentity;
  if (!node.translation.empty()) {
    t[12] = node.translation[0];
    t[13] = node.translation[1];
    t[14] = node.translation[2];
  }
  if (!node.rotation.empty()) {
    double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    const double length = std::sqrt(x * x + y * y + z * z + w * w);
    if (length > 0) {
      x /= length, y /= length, z /= length, w /= length;
    }
    r = {1 - 2 * (y * y + z * z),
         2 * (x * y + z * w),
         2 * (x * z - y * w),
         0,
         2 * (x * y - z * w),
         1 - 2 * (x * x + z * z),
         2 * (y * z + x * w),
         0,
         2 * (x * z + y * w),
         2 * (y * z - x * w),
         1 - 2 * (x * x + y * y),
         0,
         0,
         0,
         0,
         1};
  }
  if (!node.scale.empty()) {
    s[0] = node.scale[0];
    s[5] = node.scale[1];
    s[10] = node.scale[2];
  }
  return multiply(t, multiply(r, s));
}

// ---------------------------------------------------------------------------
// Gathering the scene's triangles.

class SceneCollector {
 public:
  SceneCollector(const gltf::Model& model, const std::string& name, MeshReadInfo& info)
      : model_(model), name_(name), info_(info), accessors_(model, name) {}

  Status add_scene_roots(const std::vector<int>& roots) {
    std::vector<char> visited(model_.nodes.size(), 0);
    for (const int root : roots) ERGC_RETURN_IF_ERROR(add_node_tree(root, visited));
    return Status::ok();
  }

  Status add_mesh(int mesh_index, const Matrix& transform) {
    if (mesh_index < 0 || static_cast<std::size_t>(mesh_index) >= model_.meshes.size()) {
      return accessors_.error("reference to mesh " + std::to_string(mesh_index) + " of " +
                              std::to_string(model_.meshes.size()));
    }
    const gltf::Mesh& mesh = model_.meshes[static_cast<std::size_t>(mesh_index)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      ERGC_RETURN_IF_ERROR(add_primitive(mesh.primitives[p], mesh_index, p, transform));
    }
    return Status::ok();
  }

  std::size_t accessor_count(int index) const {
    return model_.accessors[static_cast<std::size_t>(index)].count;
  }

  Mesh finish() {
    Mesh mesh;
    mesh.positions = std::move(welder_.positions());
    mesh.triangles = std::move(triangles_);
    info_.welded_vertices = welder_.welded();
    return mesh;
  }

 private:
  Status add_node_tree(int root, std::vector<char>& visited) {
    struct Pending {
      int node;
      Matrix parent;
    };
    std::vector<Pending> stack{{root, kIdentity}};
    while (!stack.empty()) {
      const Pending pending = stack.back();
      stack.pop_back();
      if (pending.node < 0 || static_cast<std::size_t>(pending.node) >= model_.nodes.size()) {
        return accessors_.error("reference to node " + std::to_string(pending.node) + " of " +
                                std::to_string(model_.nodes.size()));
      }
      const auto index = static_cast<std::size_t>(pending.node);
      if (visited[index]) {
        return accessors_.error(
            "node " + std::to_string(index) +
            " is reached twice (the node hierarchy has a cycle or a shared child)");
      }
      visited[index] = 1;
      const gltf::Node& node = model_.nodes[index];
      Expected<Matrix> local = local_matrix(node, index, name_);
      if (!local) return local.status();
      const Matrix global = multiply(pending.parent, *local);
      if (node.mesh >= 0) ERGC_RETURN_IF_ERROR(add_mesh(node.mesh, global));
      for (const int child : node.children) stack.push_back({child, global});
    }
    return Status::ok();
  }

  Status add_primitive(const gltf::Primitive& primitive, int mesh_index, std::size_t p,
                       const Matrix& transform) {
    const std::string what =
        "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p);
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode < TINYGLTF_MODE_TRIANGLES) return Status::ok();  // points and lines
    if (mode > TINYGLTF_MODE_TRIANGLE_FAN) {
      return accessors_.error(what + " has unknown mode " + std::to_string(mode));
    }
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) {
      return accessors_.error(what + " has no POSITION attribute");
    }
    std::size_t vertex_count = 0;
    remap_.clear();
    indices_.clear();
    const auto draco = primitive.extensions.find("KHR_draco_mesh_compression");
    if (draco != primitive.extensions.end()) {
      if (mode != TINYGLTF_MODE_TRIANGLES) {
        return accessors_.error(what + " is Draco-compressed but not of mode TRIANGLES");
      }
      ERGC_RETURN_IF_ERROR(
          gather_draco(draco->second, position->second, what, transform, &vertex_count));
    } else {
      ERGC_RETURN_IF_ERROR(gather(primitive, position->second, what, transform, &vertex_count));
    }
    return emit_triangles(mode, what, transform);
  }

  // The welded vertices of a Draco-compressed primitive into remap_, its
  // triangles' corners into indices_.
  Status gather_draco(const gltf::Value& extension, int position_accessor, const std::string& what,
                      const Matrix& transform, std::size_t* vertex_count) {
    const auto integer = [](const gltf::Value& object, const char* key) {
      return object.IsObject() && object.Has(key) && object.Get(key).IsNumber()
                 ? object.Get(key).GetNumberAsInt()
                 : -1;
    };
    const int view = integer(extension, "bufferView");
    const int position_id = extension.IsObject() && extension.Has("attributes")
                                ? integer(extension.Get("attributes"), "POSITION")
                                : -1;
    const int index_accessor = integer(extension, kDracoIndicesKey);
    if (view < 0 || position_id < 0 || index_accessor < 0) {
      return accessors_.error(what + " has a malformed KHR_draco_mesh_compression extension");
    }
    if (static_cast<std::size_t>(view) >= model_.bufferViews.size()) {
      return accessors_.error(what + " refers to buffer view " + std::to_string(view) + " of " +
                              std::to_string(model_.bufferViews.size()));
    }
    const std::size_t length = model_.bufferViews[static_cast<std::size_t>(view)].byteLength;
    Expected<const unsigned char*> bytes = accessors_.view_bytes(view, 0, length, nullptr, what);
    if (!bytes) return bytes.status();
    const std::size_t points = accessor_count(position_accessor);
    const std::size_t corners = accessor_count(index_accessor);
    if (points > kMaxSceneVertices - welder_.positions().size() ||
        triangles_.size() + corners / 3 > kMaxSceneTriangles) {
      return accessors_.error("the scene instantiates more than " +
                              std::to_string(kMaxSceneVertices) + " vertices or " +
                              std::to_string(kMaxSceneTriangles) + " triangles; refusing it");
    }
    Expected<DracoPrimitive> decoded =
        decode_draco_primitive(std::string_view(reinterpret_cast<const char*>(*bytes), length),
                               position_id, points, corners);
    if (!decoded) return accessors_.error(what + ": " + decoded.status().message());
    *vertex_count = decoded->positions.size();
    remap_.reserve(decoded->positions.size());
    for (std::size_t v = 0; v < decoded->positions.size(); ++v) {
      const Vec3 world = transform_point(transform, decoded->positions[v]);
      if (!std::isfinite(world.x) || !std::isfinite(world.y) || !std::isfinite(world.z)) {
        return accessors_.error(what + " vertex " + std::to_string(v) +
                                " has a non-finite position");
      }
      remap_.push_back(welder_.add(world));
    }
    indices_.reserve(3 * decoded->triangles.size());
    for (const Triangle& t : decoded->triangles)
      indices_.insert(indices_.end(), t.begin(), t.end());
    return Status::ok();
  }

  // The welded vertices of a plain primitive into remap_, its indices (or
  // 0..n-1) into indices_.
  Status gather(const gltf::Primitive& primitive, int position_accessor, const std::string& what,
                const Matrix& transform, std::size_t* vertex_count_out) {
    const std::size_t first_vertex = welder_.positions().size();
    std::size_t& vertex_count = *vertex_count_out;
    std::vector<VertexIndex>& order = indices_;
    ERGC_RETURN_IF_ERROR(accessors_.for_each(
        position_accessor, 3, &vertex_count, [&](std::size_t v, const double* xyz) -> Status {
          if (v == 0) {  // the accessor is valid: reserve for all of it
            if (accessor_count(position_accessor) > kMaxSceneVertices - first_vertex) {
              return accessors_.error("the scene instantiates more than " +
                                      std::to_string(kMaxSceneVertices) + " vertices; refusing it");
            }
            remap_.reserve(accessor_count(position_accessor));
            welder_.reserve(first_vertex + accessor_count(position_accessor));
          }
          const Vec3 world = transform_point(transform, Vec3{xyz[0], xyz[1], xyz[2]});
          if (!std::isfinite(world.x) || !std::isfinite(world.y) || !std::isfinite(world.z)) {
            return accessors_.error(what + " vertex " + std::to_string(v) +
                                    " has a non-finite position");
          }
          remap_.push_back(welder_.add(world));
          return Status::ok();
        }));

    if (primitive.indices >= 0) {
      std::size_t index_count = 0;
      ERGC_RETURN_IF_ERROR(accessors_.for_each(
          primitive.indices, 1, &index_count, [&](std::size_t i, const double* value) -> Status {
            if (i == 0) order.reserve(accessor_count(primitive.indices));
            if (!(*value >= 0 && *value < static_cast<double>(vertex_count))) {
              return accessors_.error(
                  what + " index " + std::to_string(i) + " refers to vertex " +
                  (std::abs(*value) < 9e18 ? std::to_string(static_cast<long long>(*value))
                                           : std::string("(not a finite integer)")) +
                  " but there are " + std::to_string(vertex_count) + " vertices");
            }
            order.push_back(static_cast<VertexIndex>(*value));
            return Status::ok();
          }));
    } else {
      order.resize(vertex_count);
      for (std::size_t i = 0; i < vertex_count; ++i) order[i] = static_cast<VertexIndex>(i);
    }
    return Status::ok();
  }

  // The triangles of indices_ (as `mode` strings them) over remap_'s vertices.
  Status emit_triangles(int mode, const std::string& what, const Matrix& transform) {
    const std::vector<VertexIndex>& order = indices_;
    const bool mirrored = determinant3(transform) < 0;
    auto emit = [&](VertexIndex a, VertexIndex b, VertexIndex c, bool from_strip) {
      const VertexIndex ga = remap_[a], gb = remap_[b], gc = remap_[c];
      if (from_strip && (a == b || b == c || a == c)) {
        ++info_.dropped_strip_triangles;
        return;
      }
      if (mirrored) {
        triangles_.push_back({ga, gc, gb});
      } else {
        triangles_.push_back({ga, gb, gc});
      }
    };
    const std::size_t n = order.size();
    std::size_t added = 0;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (n % 3 != 0) {
        return accessors_.error(what + " has " + std::to_string(n) +
                                " indices, not a multiple of 3");
      }
      added = n / 3;
    } else if (n >= 3) {
      added = n - 2;
    }
    if (triangles_.size() + added > kMaxSceneTriangles) {
      return accessors_.error("the scene instantiates more than " +
                              std::to_string(kMaxSceneTriangles) + " triangles; refusing it");
    }
    triangles_.reserve(triangles_.size() + added);
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      for (std::size_t i = 0; i + 2 < n; i += 3) emit(order[i], order[i + 1], order[i + 2], false);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (std::size_t i = 0; i + 2 < n; ++i) {
        if (i % 2 == 0) {
          emit(order[i], order[i + 1], order[i + 2], true);
        } else {
          emit(order[i + 1], order[i], order[i + 2], true);
        }
      }
    } else {
      for (std::size_t i = 1; i + 1 < n; ++i) emit(order[0], order[i], order[i + 1], true);
    }
    info_.polygons += added;
    return Status::ok();
  }

  const gltf::Model& model_;
  const std::string& name_;
  MeshReadInfo& info_;
  AccessorReader accessors_;
  VertexWelder welder_;
  std::vector<Triangle> triangles_;
  std::vector<VertexIndex> remap_;
  std::vector<VertexIndex> indices_;
};

// Whether ergc reads a file that requires `extension` correctly: the ones
// that store geometry it decodes, and those that touch only materials,
// textures, lights or metadata. Any other (EXT_mesh_gpu_instancing, a vendor
// extension) may change the triangles, so a file requiring it is refused.
bool readable_required_extension(const std::string& extension) {
  static const std::array<const char*, 12> kReadable = {
      "KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_meshopt_compression",
      "KHR_mesh_quantization",      "KHR_texture_transform",   "KHR_texture_basisu",
      "EXT_texture_webp",           "EXT_texture_avif",        "KHR_lights_punctual",
      "KHR_materials_variants",     "KHR_xmp_json_ld",         "KHR_animation_pointer"};
  if (extension.rfind("KHR_materials_", 0) == 0) return true;
  return std::find(kReadable.begin(), kReadable.end(), extension) != kReadable.end();
}

Expected<Mesh> collect(const gltf::Model& model, const std::string& name, MeshReadInfo& info) {
  for (const std::string& extension : model.extensionsRequired) {
    if (extension == kSketchExtension) {
      // Its mesh is a placeholder: the surface is the sketch's to rebuild.
      return parse_error(name, std::string("holds a shape sketch and no mesh (") +
                                   kSketchExtension + " required): decode it with ergc decode");
    }
    if (!readable_required_extension(extension)) {
      return parse_error(name,
                         "requires extension " + one_line(extension) + ", which ergc cannot read");
    }
  }
  SceneCollector collector(model, name, info);
  if (model.defaultScene >= 0 &&
      static_cast<std::size_t>(model.defaultScene) < model.scenes.size()) {
    ERGC_RETURN_IF_ERROR(collector.add_scene_roots(
        model.scenes[static_cast<std::size_t>(model.defaultScene)].nodes));
  } else if (model.defaultScene >= 0) {
    return parse_error(name, "default scene " + std::to_string(model.defaultScene) + " of " +
                                 std::to_string(model.scenes.size()) + " does not exist");
  } else if (!model.scenes.empty()) {
    for (const gltf::Scene& scene : model.scenes) {
      ERGC_RETURN_IF_ERROR(collector.add_scene_roots(scene.nodes));
    }
  } else if (!model.nodes.empty()) {
    // No scene at all: every node that is nobody's child is a root.
    std::vector<char> is_child(model.nodes.size(), 0);
    for (const gltf::Node& node : model.nodes) {
      for (const int child : node.children) {
        if (child >= 0 && static_cast<std::size_t>(child) < model.nodes.size()) {
          is_child[static_cast<std::size_t>(child)] = 1;
        }
      }
    }
    std::vector<int> roots;
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
      if (!is_child[i]) roots.push_back(static_cast<int>(i));
    }
    ERGC_RETURN_IF_ERROR(collector.add_scene_roots(roots));
  } else {
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
      ERGC_RETURN_IF_ERROR(collector.add_mesh(static_cast<int>(m), kIdentity));
    }
  }
  return collector.finish();
}

// Strict base64 (no whitespace), or nothing.
std::optional<std::string> decode_base64(std::string_view text) {
  static const std::array<signed char, 256> kValues = [] {
    std::array<signed char, 256> values{};
    values.fill(-1);
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i)
      values[static_cast<unsigned char>(alphabet[i])] = static_cast<signed char>(i);
    return values;
  }();
  while (!text.empty() && text.back() == '=') text.remove_suffix(1);
  if (text.size() % 4 == 1) return std::nullopt;
  std::string out;
  resize_huge(out, text.size() / 4 * 3 + (text.size() % 4 == 0 ? 0 : text.size() % 4 - 1));
  char* p = out.data();
  const auto* in = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t full = text.size() / 4 * 4;
  for (std::size_t i = 0; i < full; i += 4) {
    const int a = kValues[in[i]], b = kValues[in[i + 1]], c = kValues[in[i + 2]],
              d = kValues[in[i + 3]];
    if ((a | b | c | d) < 0) return std::nullopt;
    const auto bits = static_cast<std::uint32_t>(a << 18 | b << 12 | c << 6 | d);
    *p++ = static_cast<char>(bits >> 16);
    *p++ = static_cast<char>(bits >> 8);
    *p++ = static_cast<char>(bits);
  }
  std::uint32_t bits = 0;
  for (std::size_t i = full; i < text.size(); ++i) {
    const int value = kValues[in[i]];
    if (value < 0) return std::nullopt;
    bits = (bits << 6) | static_cast<std::uint32_t>(value);
  }
  if (text.size() - full == 2) *p++ = static_cast<char>(bits >> 4);
  if (text.size() - full == 3) {
    *p++ = static_cast<char>(bits >> 10);
    *p++ = static_cast<char>(bits >> 2);
  }
  return out;
}

// A GLB of `json` (padded to 4 bytes) followed by the chunks in `chunks`;
// nothing when it would not fit the 32-bit length.
std::optional<std::string> glb_of(std::string json, std::string_view chunks) {
  while (json.size() % 4 != 0) json += ' ';
  const std::uint64_t total = 12 + 8 + json.size() + std::uint64_t{chunks.size()};
  if (total >= std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
  std::string glb = "glTF";
  glb.reserve(static_cast<std::size_t>(total));
  append_le<std::uint32_t>(glb, 2);
  append_le<std::uint32_t>(glb, static_cast<std::uint32_t>(total));
  append_le<std::uint32_t>(glb, static_cast<std::uint32_t>(json.size()));
  append_le<std::uint32_t>(glb, 0x4E4F534Au);
  glb += json;
  glb += chunks;
  return glb;
}

// A large embedded buffer makes a .gltf slow to read: JSON parsers take a
// string literal a character at a time (about 1.4 s for the 28 MB one of a
// million triangles), and tinygltf decodes base64 a byte at a time. So when the
// first buffer is a base64 data URI, as our own writer makes it, cut that
// literal out before parsing, decode it here, and hand tinygltf the equivalent
// GLB. Anything unusual returns nothing, and tinygltf reads the text as it is.
std::optional<std::string> embedded_buffer_as_glb(std::string_view text) {
  constexpr std::string_view kPlaceholder = "ergc:embedded-buffer";
  const std::size_t open = text.find("\"data:");
  if (open == std::string_view::npos) return std::nullopt;
  const std::size_t close = text.find('"', open + 1);
  if (close == std::string_view::npos) return std::nullopt;
  const std::string_view uri = text.substr(open + 1, close - open - 1);
  const std::size_t comma = uri.find(";base64,");
  if (comma == std::string_view::npos || uri.find('\\') != std::string_view::npos) {
    return std::nullopt;
  }
  std::string rest;
  rest.reserve(text.size() - uri.size() + kPlaceholder.size());
  rest.append(text.substr(0, open + 1)).append(kPlaceholder).append(text.substr(close));
  nlohmann::json document = nlohmann::json::parse(rest, nullptr, false);
  if (document.is_discarded() || !document.is_object()) return std::nullopt;
  const auto buffers = document.find("buffers");
  if (buffers == document.end() || !buffers->is_array() || buffers->empty()) return std::nullopt;
  nlohmann::json& buffer = (*buffers)[0];
  // The literal cut out must be exactly the first buffer's uri.
  if (!buffer.is_object() || buffer.value("uri", std::string()) != kPlaceholder ||
      !buffer.contains("byteLength") || !buffer["byteLength"].is_number_unsigned()) {
    return std::nullopt;
  }
  std::optional<std::string> data = decode_base64(uri.substr(comma + 8));
  if (!data.has_value() || data->empty() ||
      data->size() != buffer["byteLength"].get<std::uint64_t>()) {
    return std::nullopt;
  }
  buffer.erase("uri");
  std::string json = document.dump();
  while (data->size() % 4 != 0) *data += '\0';
  std::string bin;
  bin.reserve(8 + data->size());
  append_le<std::uint32_t>(bin, static_cast<std::uint32_t>(data->size()));
  append_le<std::uint32_t>(bin, 0x004E4942u);
  bin += *data;
  return glb_of(std::move(json), bin);
}

// tinygltf refuses an index accessor without a buffer view, which is how
// KHR_draco_mesh_compression declares it (the indices are in the Draco
// buffer). So such a primitive's "indices" moves into its extension object,
// under kDracoIndicesKey, before tinygltf parses the JSON; gather_draco reads
// the count from it. Nothing when no primitive needs it.
std::optional<std::string> with_draco_indices_moved(std::string_view json) {
  if (json.find("KHR_draco_mesh_compression") == std::string_view::npos) return std::nullopt;
  nlohmann::json document = nlohmann::json::parse(json, nullptr, false);
  if (document.is_discarded() || !document.is_object()) return std::nullopt;
  const auto meshes = document.find("meshes");
  if (meshes == document.end() || !meshes->is_array()) return std::nullopt;
  bool moved = false;
  for (nlohmann::json& mesh : *meshes) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) {
      continue;
    }
    for (nlohmann::json& primitive : mesh["primitives"]) {
      if (!primitive.is_object() || !primitive.contains("indices")) continue;
      const auto extensions = primitive.find("extensions");
      if (extensions == primitive.end() || !extensions->is_object()) continue;
      const auto draco = extensions->find("KHR_draco_mesh_compression");
      if (draco == extensions->end() || !draco->is_object()) continue;
      (*draco)[kDracoIndicesKey] = primitive["indices"];
      primitive.erase("indices");
      moved = true;
    }
  }
  if (!moved) return std::nullopt;
  return document.dump();
}

// tinygltf loads every buffer: in a GLB a buffer without a uri is taken to
// be the BIN chunk, and one longer than the chunk fails ("Invalid
// `byteLength'"); in a .gltf it fails for want of a file. A meshopt fallback
// buffer is exactly that, a byteLength and no data (which lie in the
// compressed views). So before tinygltf parses the JSON, every buffer without
// a uri (but a GLB's first) gets a one-byte data URI and the
// kMeshoptPlaceholderKey extension, which the accessor reader honours.
// Nothing when the document names no meshopt extension or has no such buffer.
std::optional<std::string> with_meshopt_placeholders(std::string_view json, bool glb) {
  if (json.find("meshopt_compression") == std::string_view::npos) return std::nullopt;
  nlohmann::json document = nlohmann::json::parse(json, nullptr, false);
  if (document.is_discarded() || !document.is_object()) return std::nullopt;
  const auto buffers = document.find("buffers");
  if (buffers == document.end() || !buffers->is_array()) return std::nullopt;
  bool changed = false;
  for (std::size_t i = glb ? 1 : 0; i < buffers->size(); ++i) {
    nlohmann::json& buffer = (*buffers)[i];
    if (!buffer.is_object() || buffer.contains("uri")) continue;
    const auto extensions = buffer.find("extensions");
    if (extensions != buffer.end() && !extensions->is_object()) continue;
    buffer["uri"] = "data:application/octet-stream;base64,AA==";
    buffer["byteLength"] = 1;
    buffer["extensions"][kMeshoptPlaceholderKey] = nlohmann::json::object();
    changed = true;
  }
  if (!changed) return std::nullopt;
  return document.dump();
}

// The GLB `bytes` (of declared `length`) with its JSON chunk replaced.
std::optional<std::string> glb_with_json(std::string_view bytes, std::size_t length,
                                         std::string json) {
  const std::uint32_t old_json = load_le<std::uint32_t>(bytes.data() + 12);
  return glb_of(std::move(json), bytes.substr(20 + old_json, length - 20 - old_json));
}

// Parses `bytes` (a GLB or .gltf) into `model` with every container check
// and the JSON rewrites above, but reads no geometry.
Status load_model(std::string_view bytes, const std::string& name, MeshReadInfo& info,
                  gltf::Model& model) {
  if (bytes.empty()) return parse_error(name, "empty file");
  if (bytes.size() >= std::numeric_limits<unsigned int>::max()) {
    return parse_error(name, "file too large for glTF (4 GiB or more)");
  }
  FileAccess access{directory_of(name), {}};
  access.real_base_dir = real_path(access.base_dir);
  gltf::TinyGLTF loader;
  loader.SetFsCallbacks(
      {&file_exists, &expand_file_path, &read_whole_file, &write_whole_file, &access});
  loader.SetImageLoader(&ignore_image, nullptr);
  std::string error, warning;
  bool loaded = false;
  if (is_glb(bytes)) {
    info.format = "GLB";
    Expected<std::size_t> length = check_glb(bytes, name);
    if (!length) return length.status();
    std::string rewritten;
    const std::uint32_t json_length = load_le<std::uint32_t>(bytes.data() + 12);
    std::optional<std::string> json = with_draco_indices_moved(bytes.substr(20, json_length));
    if (auto placeholders =
            with_meshopt_placeholders(json ? *json : bytes.substr(20, json_length), true)) {
      json = std::move(placeholders);
    }
    if (auto glb = json ? glb_with_json(bytes, *length, *json) : std::nullopt) {
      rewritten = std::move(*glb);
      bytes = rewritten;
      *length = rewritten.size();
    }
    loaded = loader.LoadBinaryFromMemory(&model, &error, &warning,
                                         reinterpret_cast<const unsigned char*>(bytes.data()),
                                         static_cast<unsigned int>(*length), access.base_dir);
  } else {
    info.format = "glTF";
    const std::size_t first = bytes.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos || bytes[first] != '{') {
      return parse_error_at_byte(name, "not glTF (neither a JSON object nor a GLB)",
                                 first == std::string_view::npos ? 0 : first);
    }
    ERGC_RETURN_IF_ERROR(check_json_nesting(bytes, name));
    const std::optional<std::string> rewritten = with_draco_indices_moved(bytes);
    if (rewritten) bytes = *rewritten;
    const std::optional<std::string> placeholders = with_meshopt_placeholders(bytes, false);
    if (placeholders) bytes = *placeholders;
    const std::optional<std::string> glb = embedded_buffer_as_glb(bytes);
    if (glb.has_value()) {
      loaded = loader.LoadBinaryFromMemory(&model, &error, &warning,
                                           reinterpret_cast<const unsigned char*>(glb->data()),
                                           static_cast<unsigned int>(glb->size()), access.base_dir);
    } else {
      loaded = loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                          static_cast<unsigned int>(bytes.size()), access.base_dir);
    }
  }
  if (!loaded) {
    return parse_error(name,
                       "invalid " + info.format + ": " +
                           (error.empty() ? std::string("tinygltf failed") : one_line(error)));
  }
  return Status();
}

Expected<Mesh> read_gltf_unguarded(std::string_view bytes, const std::string& name,
                                   MeshReadInfo& info) {
  gltf::Model model;
  ERGC_RETURN_IF_ERROR(load_model(bytes, name, info, model));
  return collect(model, name, info);
}

// ---------------------------------------------------------------------------
// ERGC_sketch (formats/sketch_glb.h): the extension object on a mesh, each
// property checked, and its buffer view's range checked against the loaded
// buffer before the bytes are copied.

// A non-negative integer property of `object`, or nothing.
std::optional<std::size_t> count_property(const gltf::Value& object, const char* key) {
  if (!object.Has(key)) return std::nullopt;
  const gltf::Value& value = object.Get(key);
  if (!value.IsInt() || value.GetNumberAsInt() < 0) return std::nullopt;
  return static_cast<std::size_t>(value.GetNumberAsInt());
}

Expected<GltfSketch> sketch_of(const gltf::Model& model, const gltf::Value& extension,
                               std::size_t mesh, const std::string& name) {
  const std::string where = std::string("meshes[") + std::to_string(mesh) + "]." + kSketchExtension;
  const auto fail = [&](const std::string& what) { return parse_error(name, where + ": " + what); };
  if (!extension.IsObject()) return fail("not an object");
  const std::optional<std::size_t> view_index = count_property(extension, "bufferView");
  const std::optional<std::size_t> length = count_property(extension, "byteLength");
  const std::optional<std::size_t> genus = count_property(extension, "originalGenus");
  const std::optional<std::size_t> components = count_property(extension, "originalComponents");
  if (!view_index) return fail("bufferView is missing or not an index");
  if (!length || *length == 0) return fail("byteLength is missing or not a positive integer");
  if (!genus || !components) {
    return fail("originalGenus and originalComponents must be integers >= 0");
  }
  if (*view_index >= model.bufferViews.size()) {
    return fail("bufferView " + std::to_string(*view_index) + " of " +
                std::to_string(model.bufferViews.size()) + " does not exist");
  }
  const gltf::BufferView& view = model.bufferViews[*view_index];
  if (view.buffer != 0 || view.byteStride != 0) {
    return fail("its buffer view must be of buffer 0 (the binary chunk), without byteStride");
  }
  if (view.byteLength != *length) {
    return fail("byteLength " + std::to_string(*length) + " differs from its buffer view's " +
                std::to_string(view.byteLength));
  }
  const std::size_t stored = model.buffers.empty() ? 0 : model.buffers[0].data.size();
  if (view.byteOffset > stored || view.byteLength > stored - view.byteOffset) {
    return fail("its buffer view (" + std::to_string(view.byteLength) + " bytes at " +
                std::to_string(view.byteOffset) + ") overruns the " + std::to_string(stored) +
                " bytes of buffer 0");
  }
  GltfSketch sketch;
  const auto* begin = reinterpret_cast<const char*>(model.buffers[0].data.data()) + view.byteOffset;
  sketch.bytes.assign(begin, view.byteLength);
  sketch.original_genus = static_cast<long>(*genus);
  sketch.original_components = *components;
  sketch.required = std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(),
                              kSketchExtension) != model.extensionsRequired.end();
  return sketch;
}

Expected<std::optional<GltfSketch>> read_gltf_sketch_unguarded(std::string_view bytes,
                                                               const std::string& name) {
  MeshReadInfo info;
  gltf::Model model;
  ERGC_RETURN_IF_ERROR(load_model(bytes, name, info, model));
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    const auto found = model.meshes[m].extensions.find(kSketchExtension);
    if (found == model.meshes[m].extensions.end()) continue;
    auto sketch = sketch_of(model, found->second, m, name);
    if (!sketch) return sketch.status();
    return std::optional<GltfSketch>(std::move(*sketch));
  }
  if (std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(),
                kSketchExtension) != model.extensionsRequired.end()) {
    return parse_error(name, std::string("requires ") + kSketchExtension + " but no mesh has it");
  }
  return std::optional<GltfSketch>();
}

// ---------------------------------------------------------------------------
// Writing.

class ModelBuilder {
 public:
  ModelBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "ergc " ERGC_VERSION_STRING;
    model_.buffers.emplace_back();
    model_.scenes.emplace_back();
    model_.defaultScene = 0;
  }

  // Appends `size` bytes as a new 4-byte aligned buffer view.
  int add_view(const void* bytes, std::size_t size, int target) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    while (data.size() % 4 != 0) data.push_back(0);
    gltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), begin, begin + size);
    model_.bufferViews.push_back(std::move(view));
    return static_cast<int>(model_.bufferViews.size() - 1);
  }

  int add_accessor(int view, int component_type, int type, std::size_t count,
                   std::vector<double> min = {}, std::vector<double> max = {}) {
    gltf::Accessor accessor;
    accessor.bufferView = view;
    accessor.byteOffset = 0;
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = count;
    accessor.minValues = std::move(min);
    accessor.maxValues = std::move(max);
    model_.accessors.push_back(std::move(accessor));
    return static_cast<int>(model_.accessors.size() - 1);
  }

  // POSITION as float VEC3 with exact min/max of the stored floats.
  Expected<int> add_positions(const std::vector<Vec3>& positions, const std::string& what) {
    std::vector<float> floats;
    floats.reserve(positions.size() * 3);
    std::vector<double> lo(3, HUGE_VAL), hi(3, -HUGE_VAL);
    for (const Vec3& p : positions) {
      for (int axis = 0; axis < 3; ++axis) {
        const auto f = static_cast<float>(p[axis]);
        if (!std::isfinite(f)) {
          return internal_error(what + ": coordinate " + std::to_string(p[axis]) +
                                " is not a finite float");
        }
        floats.push_back(f);
        lo[static_cast<std::size_t>(axis)] =
            std::min<double>(lo[static_cast<std::size_t>(axis)], f);
        hi[static_cast<std::size_t>(axis)] =
            std::max<double>(hi[static_cast<std::size_t>(axis)], f);
      }
    }
    const int view =
        add_view(floats.data(), floats.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, positions.size(),
                        std::move(lo), std::move(hi));
  }

  Expected<int> add_indices(const VertexIndex* indices, std::size_t count, std::size_t vertex_count,
                            const std::string& what) {
    for (std::size_t i = 0; i < count; ++i) {
      if (indices[i] >= vertex_count) {
        return internal_error(what + ": index " + std::to_string(indices[i]) + " out of range (" +
                              std::to_string(vertex_count) + " vertices)");
      }
    }
    const int view =
        add_view(indices, count * sizeof(VertexIndex), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    return add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, count);
  }

  int add_material(const std::string& name, const Rgba& color) {
    gltf::Material material;
    material.name = name;
    material.pbrMetallicRoughness.baseColorFactor = {color[0], color[1], color[2], color[3]};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 1.0;
    if (color[3] < 1.0f) material.alphaMode = "BLEND";
    model_.materials.push_back(std::move(material));
    return static_cast<int>(model_.materials.size() - 1);
  }

  void add_node(const std::string& name, gltf::Primitive primitive) {
    gltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(std::move(primitive));
    model_.meshes.push_back(std::move(mesh));
    gltf::Node node;
    node.name = name;
    node.mesh = static_cast<int>(model_.meshes.size() - 1);
    model_.nodes.push_back(std::move(node));
    model_.scenes[0].nodes.push_back(static_cast<int>(model_.nodes.size() - 1));
  }

  gltf::Model& model() { return model_; }

 private:
  gltf::Model model_;
};

Rgba clamped(const Rgba& color) {
  Rgba out;
  for (std::size_t i = 0; i < 4; ++i) {
    out[i] = std::isfinite(color[i]) ? std::clamp(color[i], 0.0f, 1.0f) : 1.0f;
  }
  return out;
}

Expected<std::string> serialize(const Mesh& mesh, const std::string& mesh_name,
                                const std::vector<Rgba>& vertex_colors,
                                const std::vector<LineSet>& lines,
                                const std::vector<PointSet>& points, bool binary) {
  ModelBuilder builder;
  if (!vertex_colors.empty() && vertex_colors.size() != mesh.positions.size()) {
    return internal_error("GLB: " + std::to_string(vertex_colors.size()) + " vertex colours for " +
                          std::to_string(mesh.positions.size()) + " vertices");
  }
  if (!mesh.triangles.empty()) {
    gltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    Expected<int> positions = builder.add_positions(mesh.positions, "GLB mesh");
    if (!positions) return positions.status();
    primitive.attributes["POSITION"] = *positions;
    Expected<int> indices =
        builder.add_indices(mesh.triangles.front().data(), mesh.triangles.size() * 3,
                            mesh.positions.size(), "GLB mesh");
    if (!indices) return indices.status();
    primitive.indices = *indices;
    if (!vertex_colors.empty()) {
      std::vector<Rgba> colors;
      colors.reserve(vertex_colors.size());
      for (const Rgba& c : vertex_colors) colors.push_back(clamped(c));
      const int view = builder.add_view(colors.data(), colors.size() * sizeof(Rgba),
                                        TINYGLTF_TARGET_ARRAY_BUFFER);
      primitive.attributes["COLOR_0"] = builder.add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                             TINYGLTF_TYPE_VEC4, colors.size());
    }
    builder.add_node(mesh_name.empty() ? "mesh" : mesh_name, std::move(primitive));
  }
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const LineSet& set = lines[l];
    if (set.segments.empty()) continue;
    const std::string name = set.name.empty() ? "lines " + std::to_string(l) : set.name;
    gltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_LINE;
    Expected<int> positions = builder.add_positions(set.positions, "GLB " + name);
    if (!positions) return positions.status();
    primitive.attributes["POSITION"] = *positions;
    Expected<int> indices = builder.add_indices(
        set.segments.front().data(), set.segments.size() * 2, set.positions.size(), "GLB " + name);
    if (!indices) return indices.status();
    primitive.indices = *indices;
    primitive.material = builder.add_material(name, clamped(set.color));
    builder.add_node(name, std::move(primitive));
  }
  for (std::size_t s = 0; s < points.size(); ++s) {
    const PointSet& set = points[s];
    if (set.positions.empty()) continue;
    const std::string name = set.name.empty() ? "points " + std::to_string(s) : set.name;
    gltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_POINTS;
    Expected<int> positions = builder.add_positions(set.positions, "GLB " + name);
    if (!positions) return positions.status();
    primitive.attributes["POSITION"] = *positions;
    primitive.material = builder.add_material(name, clamped(set.color));
    builder.add_node(name, std::move(primitive));
  }

  gltf::Model& model = builder.model();
  std::vector<unsigned char>& data = model.buffers[0].data;
  while (data.size() % 4 != 0) data.push_back(0);
  if (data.empty()) model.buffers.clear();  // a buffer may not be empty
  if (data.size() >= (std::size_t{1} << 32) - 1024) {
    return internal_error("GLB: " + std::to_string(data.size()) + " bytes exceed the 4 GiB limit");
  }
  gltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary)) {
    return internal_error("GLB: tinygltf could not serialise the scene");
  }
  return std::move(out).str();
}

}  // namespace

bool is_glb(std::string_view bytes) { return bytes.size() >= 4 && bytes.substr(0, 4) == "glTF"; }

namespace {

// `read()`, with whatever the glTF parsers throw turned into a one-line
// parse error naming `name`.
template <typename Read>
auto guarded(const std::string& name, Read read) -> decltype(read()) {
  try {
    return read();
  } catch (const std::bad_alloc&) {
    return parse_error(name, "out of memory while reading glTF");
  } catch (const std::exception& e) {
    return parse_error(name, std::string("invalid glTF (") + one_line(e.what()) + ")");
  } catch (...) {
    return parse_error(name, "invalid glTF");
  }
}

}  // namespace

Expected<Mesh> read_gltf(std::string_view bytes, const std::string& name, MeshReadInfo& info) {
  return guarded(name, [&] { return read_gltf_unguarded(bytes, name, info); });
}

Expected<std::optional<GltfSketch>> read_gltf_sketch(std::string_view bytes,
                                                     const std::string& name) {
  return guarded(name, [&] { return read_gltf_sketch_unguarded(bytes, name); });
}

Expected<std::string> write_glb(const GlbScene& scene) {
  try {
    return serialize(scene.mesh, scene.mesh_name, scene.vertex_colors, scene.lines, scene.points,
                     true);
  } catch (const std::exception& e) {
    return internal_error(std::string("GLB: ") + e.what());
  }
}

Expected<std::string> write_glb(const Mesh& mesh) {
  try {
    return serialize(mesh, "mesh", {}, {}, {}, true);
  } catch (const std::exception& e) {
    return internal_error(std::string("GLB: ") + e.what());
  }
}

Expected<std::string> write_gltf_embedded(const GlbScene& scene) {
  try {
    return serialize(scene.mesh, scene.mesh_name, scene.vertex_colors, scene.lines, scene.points,
                     false);
  } catch (const std::exception& e) {
    return internal_error(std::string("glTF: ") + e.what());
  }
}

Expected<std::string> write_gltf_embedded(const Mesh& mesh) {
  try {
    return serialize(mesh, "mesh", {}, {}, {}, false);
  } catch (const std::exception& e) {
    return internal_error(std::string("glTF: ") + e.what());
  }
}

}  // namespace ergc::formats
