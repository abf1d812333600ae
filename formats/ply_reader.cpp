#include "formats/ply_reader.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "core/byte_order.h"
#include "core/huge_pages.h"
#include "core/parse_error.h"
#include "formats/polygon_triangulation.h"
#include "formats/text_cursor.h"

namespace ergc::formats {
namespace {

enum class PlyType : std::uint8_t {
  kInt8,
  kUInt8,
  kInt16,
  kUInt16,
  kInt32,
  kUInt32,
  kFloat32,
  kFloat64
};

std::size_t type_size(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUInt8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUInt16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUInt32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 1;
}

bool is_integer(PlyType type) { return type != PlyType::kFloat32 && type != PlyType::kFloat64; }

bool parse_type(std::string_view word, PlyType* type) {
  struct Name {
    std::string_view name;
    PlyType type;
  };
  static constexpr Name kNames[] = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUInt8},
      {"uint8", PlyType::kUInt8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUInt16},  {"uint16", PlyType::kUInt16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUInt32},     {"uint32", PlyType::kUInt32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const Name& entry : kNames) {
    if (entry.name == word) {
      *type = entry.type;
      return true;
    }
  }
  return false;
}

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::kUInt8;
  PlyType value_type = PlyType::kFloat32;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  std::size_t line = 0;

  bool has_lists() const {
    for (const PlyProperty& p : properties) {
      if (p.is_list) return true;
    }
    return false;
  }
  // Bytes one instance takes at least in binary: scalars, and list counts with
  // `min_list_entries` entries for the list property `list_index` (if any).
  std::size_t min_binary_size(int list_index, std::size_t min_list_entries) const {
    std::size_t size = 0;
    for (std::size_t i = 0; i < properties.size(); ++i) {
      const PlyProperty& p = properties[i];
      if (!p.is_list) {
        size += type_size(p.value_type);
      } else {
        size += type_size(p.count_type);
        if (static_cast<int>(i) == list_index) size += min_list_entries * type_size(p.value_type);
      }
    }
    return size;
  }
  // The same in ascii: every number takes at least two bytes ("0 ").
  std::size_t min_ascii_size(int list_index, std::size_t min_list_entries) const {
    return 2 * (properties.size() + (list_index >= 0 ? min_list_entries : 0));
  }
  int find(std::string_view wanted) const {
    for (std::size_t i = 0; i < properties.size(); ++i) {
      if (properties[i].name == wanted) return static_cast<int>(i);
    }
    return -1;
  }
};

enum class Encoding { kAscii, kLittleEndian, kBigEndian };

struct PlyHeader {
  Encoding encoding = Encoding::kAscii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;
  std::size_t body_line = 0;
};

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && TextCursor::is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !TextCursor::is_blank(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

Expected<PlyHeader> parse_header(std::string_view bytes, const std::string& name) {
  PlyHeader header;
  std::size_t pos = 0;
  std::size_t line = 0;
  bool have_format = false;
  for (;;) {
    const std::size_t newline = bytes.find('\n', pos);
    ++line;
    if (newline == std::string_view::npos) {
      if (line == 1) return parse_error(name, "not a PLY file (no header)");
      return parse_error_at_line(name, "header has no end_header", line);
    }
    std::string_view text = bytes.substr(pos, newline - pos);
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    pos = newline + 1;
    const std::vector<std::string_view> words = split_words(text);
    if (line == 1) {
      if (words.size() != 1 || words[0] != "ply") {
        return parse_error_at_line(name, "not a PLY file (expected 'ply')", 1);
      }
      continue;
    }
    if (words.empty()) continue;
    const std::string_view keyword = words[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      if (!have_format) return parse_error_at_line(name, "header has no format line", line);
      header.body_offset = pos;
      header.body_line = line + 1;
      return header;
    }
    if (keyword == "format") {
      if (words.size() < 2) return parse_error_at_line(name, "format line without a format", line);
      if (words[1] == "ascii") {
        header.encoding = Encoding::kAscii;
      } else if (words[1] == "binary_little_endian") {
        header.encoding = Encoding::kLittleEndian;
      } else if (words[1] == "binary_big_endian") {
        header.encoding = Encoding::kBigEndian;
      } else {
        return parse_error_at_line(name, "unknown PLY format " + quoted(words[1]), line);
      }
      have_format = true;
    } else if (keyword == "element") {
      if (words.size() != 3) return parse_error_at_line(name, "malformed element line", line);
      PlyElement element;
      element.name = std::string(words[1]);
      element.line = line;
      const auto [stop, error] =
          std::from_chars(words[2].data(), words[2].data() + words[2].size(), element.count);
      if (error != std::errc() || stop != words[2].data() + words[2].size()) {
        return parse_error_at_line(name, "element count " + quoted(words[2]) + " is not a count",
                                   line);
      }
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) {
        return parse_error_at_line(name, "property before any element", line);
      }
      PlyProperty property;
      if (words.size() == 5 && words[1] == "list") {
        property.is_list = true;
        if (!parse_type(words[2], &property.count_type) || !is_integer(property.count_type)) {
          return parse_error_at_line(name, "bad list count type " + quoted(words[2]), line);
        }
        if (!parse_type(words[3], &property.value_type)) {
          return parse_error_at_line(name, "unknown property type " + quoted(words[3]), line);
        }
        property.name = std::string(words[4]);
      } else if (words.size() == 3) {
        if (!parse_type(words[1], &property.value_type)) {
          return parse_error_at_line(name, "unknown property type " + quoted(words[1]), line);
        }
        property.name = std::string(words[2]);
      } else {
        return parse_error_at_line(name, "malformed property line", line);
      }
      header.elements.back().properties.push_back(std::move(property));
    } else {
      return parse_error_at_line(name, "unknown header line " + quoted(text), line);
    }
  }
}

// What the body reader gathers, and the roles of the header's elements.
struct Layout {
  int vertex_element = -1;
  int xyz[3] = {-1, -1, -1};
  int face_element = -1;
  int face_list = -1;
  int strip_element = -1;
  int strip_list = -1;
  std::uint64_t vertex_count = 0;
};

int find_index_list(const PlyElement& element) {
  int list = element.find("vertex_indices");
  if (list < 0) list = element.find("vertex_index");
  return list;
}

Expected<Layout> plan(const PlyHeader& header, const std::string& name) {
  Layout layout;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    if (element.name == "vertex" && layout.vertex_element < 0) {
      layout.vertex_element = static_cast<int>(e);
      static constexpr const char* kAxes[3] = {"x", "y", "z"};
      for (int axis = 0; axis < 3; ++axis) {
        layout.xyz[axis] = element.find(kAxes[axis]);
        if (layout.xyz[axis] < 0) {
          return parse_error_at_line(
              name, std::string("vertex element has no property ") + kAxes[axis], element.line);
        }
        if (element.properties[static_cast<std::size_t>(layout.xyz[axis])].is_list) {
          return parse_error_at_line(
              name, std::string("vertex property ") + kAxes[axis] + " is a list", element.line);
        }
      }
      layout.vertex_count = element.count;
    } else if ((element.name == "face" && layout.face_element < 0) ||
               (element.name == "tristrips" && layout.strip_element < 0)) {
      const int list = find_index_list(element);
      if (list < 0) {
        return parse_error_at_line(name, element.name + " element has no vertex_indices list",
                                   element.line);
      }
      const PlyProperty& property = element.properties[static_cast<std::size_t>(list)];
      if (!property.is_list || !is_integer(property.value_type)) {
        return parse_error_at_line(
            name, element.name + " " + property.name + " is not a list of integers", element.line);
      }
      if (element.name == "face") {
        layout.face_element = static_cast<int>(e);
        layout.face_list = list;
      } else {
        layout.strip_element = static_cast<int>(e);
        layout.strip_list = list;
      }
    }
  }
  if (layout.vertex_element < 0) return parse_error(name, "no vertex element in the header");
  if (layout.face_element < 0 && layout.strip_element < 0) {
    return parse_error(name, "no face or tristrips element in the header (a point cloud?)");
  }
  if (layout.vertex_count >= std::numeric_limits<VertexIndex>::max()) {
    return parse_error(name, "too many vertices (" + std::to_string(layout.vertex_count) + ")");
  }
  return layout;
}

// Unrolls strips: triangle j of a strip is (s[j], s[j+1], s[j+2]) for even j and
// (s[j+1], s[j], s[j+2]) for odd j, so all keep the strip's orientation.
class StripBuilder {
 public:
  // Counts emitted triangles in info->polygons and dropped ones in
  // info->dropped_strip_triangles.
  StripBuilder(std::vector<Triangle>* triangles, MeshReadInfo* info)
      : triangles_(triangles), info_(info) {}
  void restart() { length_ = 0; }
  void add(VertexIndex v) {
    if (length_ >= 2) {
      const bool odd = (length_ - 2) % 2 == 1;
      const VertexIndex a = odd ? b_ : a_, b = odd ? a_ : b_;
      if (a == b || b == v || a == v) {
        ++info_->dropped_strip_triangles;
      } else {
        triangles_->push_back({a, b, v});
        ++info_->polygons;
      }
    }
    a_ = b_;
    b_ = v;
    ++length_;
  }

 private:
  std::vector<Triangle>* triangles_;
  MeshReadInfo* info_;
  std::size_t length_ = 0;
  VertexIndex a_ = 0, b_ = 0;
};

const std::string& element_word(const PlyElement& element) { return element.name; }

// The messages both body readers give for a count the data cannot hold and
// for data that stops inside element `i`.
std::string too_many_for(const PlyElement& element, std::size_t bytes_left) {
  return "header claims " + std::to_string(element.count) + " " + element.name +
         " elements, more than the " + std::to_string(bytes_left) + " bytes of data can hold";
}

std::string ends_inside_text(const PlyElement& element, std::uint64_t i) {
  return "file ends inside " + element_word(element) + " " + std::to_string(i) + " of " +
         std::to_string(element.count);
}

// ---------------------------------------------------------------------------
// Binary bodies.

// One stored value of any PLY type as `Result`. Integer results are only
// asked of integer properties (list counts and indices, checked by plan()),
// so a float property there reads as 0 rather than through a lossy cast.
template <bool kBig, typename Result>
Result load_as(const char* p, PlyType type) {
  switch (type) {
    case PlyType::kInt8:
      return static_cast<Result>(load<kBig, std::int8_t>(p));
    case PlyType::kUInt8:
      return static_cast<Result>(load<kBig, std::uint8_t>(p));
    case PlyType::kInt16:
      return static_cast<Result>(load<kBig, std::int16_t>(p));
    case PlyType::kUInt16:
      return static_cast<Result>(load<kBig, std::uint16_t>(p));
    case PlyType::kInt32:
      return static_cast<Result>(load<kBig, std::int32_t>(p));
    case PlyType::kUInt32:
      return static_cast<Result>(load<kBig, std::uint32_t>(p));
    case PlyType::kFloat32:
    case PlyType::kFloat64:
      if constexpr (std::is_floating_point_v<Result>) {
        return type == PlyType::kFloat32 ? static_cast<Result>(load<kBig, float>(p))
                                         : static_cast<Result>(load<kBig, double>(p));
      } else {
        return 0;
      }
  }
  return 0;
}

template <bool kBig>
double load_double(const char* p, PlyType type) {
  return load_as<kBig, double>(p, type);
}

template <bool kBig>
std::int64_t load_integer(const char* p, PlyType type) {
  return load_as<kBig, std::int64_t>(p, type);
}

template <bool kBig>
class BinaryBody {
 public:
  BinaryBody(std::string_view bytes, const PlyHeader& header, const Layout& layout,
             const std::string& name, Mesh* mesh, FaceTriangulator* faces, MeshReadInfo* info)
      : bytes_(bytes),
        header_(header),
        layout_(layout),
        name_(name),
        mesh_(mesh),
        faces_(faces),
        info_(info),
        pos_(header.body_offset) {}

  Status read() {
    for (std::size_t e = 0; e < header_.elements.size(); ++e) {
      const PlyElement& element = header_.elements[e];
      const int role = static_cast<int>(e);
      if (role == layout_.vertex_element) {
        ERGC_RETURN_IF_ERROR(read_vertices(element));
      } else if (role == layout_.face_element) {
        ERGC_RETURN_IF_ERROR(read_faces(element));
      } else if (role == layout_.strip_element) {
        ERGC_RETURN_IF_ERROR(read_strips(element));
      } else {
        ERGC_RETURN_IF_ERROR(skip_element(element));
      }
    }
    return Status::ok();
  }

 private:
  std::size_t remaining() const { return bytes_.size() - pos_; }

  // Refuses counts the remaining bytes cannot possibly hold (so nothing huge
  // is reserved); a count a little too large is left to the element loop,
  // which reports exactly where the file ends.
  Status check_count(const PlyElement& element, std::size_t min_size) {
    if (min_size > 0 && element.count / 2 > remaining() / min_size + 8) {
      return parse_error_at_line(name_, too_many_for(element, remaining()), element.line);
    }
    return Status::ok();
  }

  Status ends_inside(const PlyElement& element, std::uint64_t i) const {
    return parse_error_at_byte(name_, ends_inside_text(element, i), pos_);
  }

  // Moves past one property value (a scalar or a whole list).
  Status skip_property(const PlyElement& element, const PlyProperty& property, std::uint64_t i) {
    if (!property.is_list) {
      const std::size_t size = type_size(property.value_type);
      if (remaining() < size) return ends_inside(element, i);
      pos_ += size;
      return Status::ok();
    }
    std::size_t length = 0;
    ERGC_RETURN_IF_ERROR(read_list_length(element, property, i, &length));
    pos_ += length * type_size(property.value_type);
    return Status::ok();
  }

  // Reads a list's length and checks that its entries are all there.
  Status read_list_length(const PlyElement& element, const PlyProperty& property, std::uint64_t i,
                          std::size_t* length) {
    const std::size_t count_size = type_size(property.count_type);
    if (remaining() < count_size) return ends_inside(element, i);
    const std::int64_t count = load_integer<kBig>(bytes_.data() + pos_, property.count_type);
    if (count < 0) {
      return parse_error_at_byte(name_,
                                 element_word(element) + " " + std::to_string(i) +
                                     " has a negative list length " + std::to_string(count),
                                 pos_);
    }
    pos_ += count_size;
    const std::size_t value_size = type_size(property.value_type);
    if (static_cast<std::uint64_t>(count) > remaining() / value_size)
      return ends_inside(element, i);
    *length = static_cast<std::size_t>(count);
    return Status::ok();
  }

  Status read_vertices(const PlyElement& element) {
    ERGC_RETURN_IF_ERROR(check_count(element, element.min_binary_size(-1, 0)));
    const auto count = static_cast<std::size_t>(element.count);
    resize_huge(mesh_->positions, count);
    const PlyProperty* axes[3];
    for (int axis = 0; axis < 3; ++axis) {
      axes[axis] = &element.properties[static_cast<std::size_t>(layout_.xyz[axis])];
    }
    if (!element.has_lists()) {
      // Fixed stride: one bounds check for the whole element.
      const std::size_t stride = element.min_binary_size(-1, 0);
      std::size_t offsets[3] = {0, 0, 0};
      for (int axis = 0; axis < 3; ++axis) {
        for (int k = 0; k < layout_.xyz[axis]; ++k) {
          offsets[axis] += type_size(element.properties[static_cast<std::size_t>(k)].value_type);
        }
      }
      const bool all_float = axes[0]->value_type == PlyType::kFloat32 &&
                             axes[1]->value_type == PlyType::kFloat32 &&
                             axes[2]->value_type == PlyType::kFloat32;
      if (count > remaining() / stride) {
        const std::size_t complete = remaining() / stride;
        pos_ += complete * stride;
        return ends_inside(element, complete);
      }
      const char* base = bytes_.data() + pos_;
      for (std::size_t v = 0; v < count; ++v, base += stride) {
        Vec3& p = mesh_->positions[v];
        if (all_float) {
          p = {load<kBig, float>(base + offsets[0]), load<kBig, float>(base + offsets[1]),
               load<kBig, float>(base + offsets[2])};
        } else {
          p = {load_double<kBig>(base + offsets[0], axes[0]->value_type),
               load_double<kBig>(base + offsets[1], axes[1]->value_type),
               load_double<kBig>(base + offsets[2], axes[2]->value_type)};
        }
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
          return parse_error_at_byte(name_,
                                     "vertex " + std::to_string(v) + " has a non-finite coordinate",
                                     static_cast<std::size_t>(base - bytes_.data()));
        }
      }
      pos_ += stride * count;
      return Status::ok();
    }
    for (std::size_t v = 0; v < count; ++v) {
      double coordinates[3] = {0, 0, 0};
      const std::size_t start = pos_;
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const PlyProperty& property = element.properties[k];
        for (int axis = 0; axis < 3; ++axis) {
          if (static_cast<int>(k) == layout_.xyz[axis] &&
              remaining() >= type_size(property.value_type)) {
            coordinates[axis] = load_double<kBig>(bytes_.data() + pos_, property.value_type);
          }
        }
        ERGC_RETURN_IF_ERROR(skip_property(element, property, v));
      }
      const Vec3 p{coordinates[0], coordinates[1], coordinates[2]};
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        return parse_error_at_byte(
            name_, "vertex " + std::to_string(v) + " has a non-finite coordinate", start);
      }
      mesh_->positions[v] = p;
    }
    return Status::ok();
  }

  // Reads the index list of face or strip `i`, calling `sink(index)` for each
  // entry after checking it against the vertex count; `restart` marks -1.
  template <typename Sink>
  Status read_indices(const PlyElement& element, const PlyProperty& property, std::uint64_t i,
                      std::size_t length, bool strips, Sink&& sink) {
    const std::size_t value_size = type_size(property.value_type);
    const std::int64_t restart = property.value_type == PlyType::kUInt32   ? 0xffffffffLL
                                 : property.value_type == PlyType::kUInt16 ? 0xffffLL
                                 : property.value_type == PlyType::kUInt8  ? 0xffLL
                                                                           : -1;
    const char* p = bytes_.data() + pos_;
    for (std::size_t k = 0; k < length; ++k, p += value_size) {
      const std::int64_t index = load_integer<kBig>(p, property.value_type);
      if (strips && (index == restart || index == -1)) {
        sink(-1);
        continue;
      }
      if (index < 0 || static_cast<std::uint64_t>(index) >= layout_.vertex_count) {
        return parse_error_at_byte(name_,
                                   element_word(element) + " " + std::to_string(i) +
                                       " refers to vertex " + std::to_string(index) +
                                       " but there are " + std::to_string(layout_.vertex_count) +
                                       " vertices",
                                   static_cast<std::size_t>(p - bytes_.data()));
      }
      sink(index);
    }
    pos_ += length * value_size;
    return Status::ok();
  }

  Status read_faces(const PlyElement& element) {
    const std::size_t min_size = element.min_binary_size(layout_.face_list, 3);
    ERGC_RETURN_IF_ERROR(check_count(element, min_size));
    reserve_huge(mesh_->triangles,
                 mesh_->triangles.size() + static_cast<std::size_t>(element.count));
    const bool positions_ready = layout_.vertex_element < layout_.face_element;
    for (std::uint64_t f = 0; f < element.count; ++f) {
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const PlyProperty& property = element.properties[k];
        if (static_cast<int>(k) != layout_.face_list) {
          ERGC_RETURN_IF_ERROR(skip_property(element, property, f));
          continue;
        }
        const std::size_t at = pos_;
        std::size_t length = 0;
        ERGC_RETURN_IF_ERROR(read_list_length(element, property, f, &length));
        if (length < 3) {
          return parse_error_at_byte(name_,
                                     "face " + std::to_string(f) + " has " +
                                         std::to_string(length) + " corners (at least 3 needed)",
                                     at);
        }
        corners_.clear();
        ERGC_RETURN_IF_ERROR(read_indices(element, property, f, length, false, [&](std::int64_t v) {
          corners_.push_back(static_cast<VertexIndex>(v));
        }));
        if (positions_ready) {
          faces_->add(mesh_->positions, corners_);
        } else {
          faces_->add_deferred(corners_);
        }
      }
    }
    return Status::ok();
  }

  Status read_strips(const PlyElement& element) {
    ERGC_RETURN_IF_ERROR(check_count(element, element.min_binary_size(layout_.strip_list, 0)));
    StripBuilder builder(&mesh_->triangles, info_);
    for (std::uint64_t s = 0; s < element.count; ++s) {
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const PlyProperty& property = element.properties[k];
        if (static_cast<int>(k) != layout_.strip_list) {
          ERGC_RETURN_IF_ERROR(skip_property(element, property, s));
          continue;
        }
        std::size_t length = 0;
        ERGC_RETURN_IF_ERROR(read_list_length(element, property, s, &length));
        mesh_->triangles.reserve(mesh_->triangles.size() + length);
        builder.restart();
        ERGC_RETURN_IF_ERROR(read_indices(element, property, s, length, true, [&](std::int64_t v) {
          if (v < 0) {
            builder.restart();
          } else {
            builder.add(static_cast<VertexIndex>(v));
          }
        }));
      }
    }
    return Status::ok();
  }

  Status skip_element(const PlyElement& element) {
    const std::size_t min_size = element.min_binary_size(-1, 0);
    if (min_size == 0) return Status::ok();  // no properties: nothing stored
    ERGC_RETURN_IF_ERROR(check_count(element, min_size));
    if (!element.has_lists()) {
      // check_count only bounds absurd claims; the element must also fit.
      if (element.count > remaining() / min_size) {
        const std::size_t complete = remaining() / min_size;
        pos_ += complete * min_size;
        return ends_inside(element, complete);
      }
      pos_ += static_cast<std::size_t>(element.count) * min_size;
      return Status::ok();
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
      for (const PlyProperty& property : element.properties) {
        ERGC_RETURN_IF_ERROR(skip_property(element, property, i));
      }
    }
    return Status::ok();
  }

  std::string_view bytes_;
  const PlyHeader& header_;
  const Layout& layout_;
  const std::string& name_;
  Mesh* mesh_;
  FaceTriangulator* faces_;
  std::vector<VertexIndex> corners_;
  MeshReadInfo* info_;
  std::size_t pos_;
};

// ---------------------------------------------------------------------------
// Ascii bodies: whitespace-separated numbers, one element per line by custom
// but not by necessity.

class AsciiBody {
 public:
  AsciiBody(std::string_view bytes, const PlyHeader& header, const Layout& layout,
            const std::string& name, Mesh* mesh, FaceTriangulator* faces, MeshReadInfo* info)
      : cursor_(bytes.substr(header.body_offset)),
        header_(header),
        layout_(layout),
        name_(name),
        mesh_(mesh),
        faces_(faces),
        info_(info) {}

  Status read() {
    for (std::size_t e = 0; e < header_.elements.size(); ++e) {
      const PlyElement& element = header_.elements[e];
      const int role = static_cast<int>(e);
      if (role == layout_.vertex_element) {
        ERGC_RETURN_IF_ERROR(read_vertices(element));
      } else if (role == layout_.face_element) {
        ERGC_RETURN_IF_ERROR(read_lists(element, layout_.face_list, false));
      } else if (role == layout_.strip_element) {
        ERGC_RETURN_IF_ERROR(read_lists(element, layout_.strip_list, true));
      } else {
        ERGC_RETURN_IF_ERROR(skip_element(element));
      }
    }
    return Status::ok();
  }

 private:
  std::size_t line() const { return header_.body_line + cursor_.line() - 1; }

  Status check_count(const PlyElement& element, std::size_t min_size) {
    const std::size_t left = cursor_.remaining() + 1;  // the last number needs no separator
    if (min_size > 0 && element.count / 2 > left / min_size + 8) {
      return parse_error_at_line(name_, too_many_for(element, cursor_.remaining()), element.line);
    }
    return Status::ok();
  }

  Status ends_inside(const PlyElement& element, std::uint64_t i) const {
    return parse_error_at_line(name_, ends_inside_text(element, i), line());
  }

  Status bad_number(const PlyElement& element, std::uint64_t i, std::string_view token) const {
    return parse_error_at_line(name_,
                               element_word(element) + " " + std::to_string(i) +
                                   ": expected a number but found " + quoted(token),
                               line());
  }

  Status read_integer(const PlyElement& element, std::uint64_t i, std::int64_t* value) {
    cursor_.skip_whitespace();
    if (cursor_.at_end()) return ends_inside(element, i);
    const std::string_view token = cursor_.peek_token();
    if (cursor_.read_int(value) != NumberResult::kOk) {
      return parse_error_at_line(name_,
                                 element_word(element) + " " + std::to_string(i) +
                                     ": expected an integer but found " + quoted(token),
                                 line());
    }
    return Status::ok();
  }

  Status read_value(const PlyElement& element, std::uint64_t i, PlyType type, double* value) {
    if (is_integer(type)) {
      std::int64_t integer = 0;
      ERGC_RETURN_IF_ERROR(read_integer(element, i, &integer));
      *value = static_cast<double>(integer);
      return Status::ok();
    }
    cursor_.skip_whitespace();
    if (cursor_.at_end()) return ends_inside(element, i);
    const std::string_view token = cursor_.peek_token();
    if (cursor_.read_double(value) != NumberResult::kOk) return bad_number(element, i, token);
    return Status::ok();
  }

  Status skip_token(const PlyElement& element, std::uint64_t i) {
    cursor_.skip_whitespace();
    if (cursor_.at_end()) return ends_inside(element, i);
    cursor_.next_token();
    return Status::ok();
  }

  Status read_list_length(const PlyElement& element, std::uint64_t i, std::size_t* length) {
    std::int64_t count = 0;
    ERGC_RETURN_IF_ERROR(read_integer(element, i, &count));
    if (count < 0) {
      return parse_error_at_line(name_,
                                 element_word(element) + " " + std::to_string(i) +
                                     " has a negative list length " + std::to_string(count),
                                 line());
    }
    if (static_cast<std::uint64_t>(count) > cursor_.remaining() / 2 + 1) {
      return ends_inside(element, i);
    }
    *length = static_cast<std::size_t>(count);
    return Status::ok();
  }

  Status skip_property(const PlyElement& element, const PlyProperty& property, std::uint64_t i) {
    if (!property.is_list) return skip_token(element, i);
    std::size_t length = 0;
    ERGC_RETURN_IF_ERROR(read_list_length(element, i, &length));
    for (std::size_t k = 0; k < length; ++k) ERGC_RETURN_IF_ERROR(skip_token(element, i));
    return Status::ok();
  }

  Status read_vertices(const PlyElement& element) {
    ERGC_RETURN_IF_ERROR(check_count(element, element.min_ascii_size(-1, 0)));
    resize_huge(mesh_->positions, static_cast<std::size_t>(element.count));
    for (std::uint64_t v = 0; v < element.count; ++v) {
      double coordinates[3] = {0, 0, 0};
      const std::size_t start_line = line();
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const PlyProperty& property = element.properties[k];
        int axis = -1;
        for (int a = 0; a < 3; ++a) {
          if (static_cast<int>(k) == layout_.xyz[a]) axis = a;
        }
        if (axis < 0) {
          ERGC_RETURN_IF_ERROR(skip_property(element, property, v));
        } else {
          ERGC_RETURN_IF_ERROR(read_value(element, v, property.value_type, &coordinates[axis]));
        }
      }
      const Vec3 p{coordinates[0], coordinates[1], coordinates[2]};
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        return parse_error_at_line(
            name_, "vertex " + std::to_string(v) + " has a non-finite coordinate", start_line);
      }
      mesh_->positions[static_cast<std::size_t>(v)] = p;
    }
    return Status::ok();
  }

  Status read_lists(const PlyElement& element, int list, bool strips) {
    ERGC_RETURN_IF_ERROR(check_count(element, element.min_ascii_size(list, strips ? 0 : 3)));
    StripBuilder builder(&mesh_->triangles, info_);
    if (!strips) {
      reserve_huge(mesh_->triangles,
                   mesh_->triangles.size() + static_cast<std::size_t>(element.count));
    }
    const bool positions_ready = layout_.vertex_element < layout_.face_element;
    for (std::uint64_t i = 0; i < element.count; ++i) {
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const PlyProperty& property = element.properties[k];
        if (static_cast<int>(k) != list) {
          ERGC_RETURN_IF_ERROR(skip_property(element, property, i));
          continue;
        }
        std::size_t length = 0;
        const std::size_t at_line = line();
        ERGC_RETURN_IF_ERROR(read_list_length(element, i, &length));
        if (!strips && length < 3) {
          return parse_error_at_line(name_,
                                     "face " + std::to_string(i) + " has " +
                                         std::to_string(length) + " corners (at least 3 needed)",
                                     at_line);
        }
        builder.restart();
        corners_.clear();
        for (std::size_t c = 0; c < length; ++c) {
          std::int64_t index = 0;
          ERGC_RETURN_IF_ERROR(read_integer(element, i, &index));
          if (strips && index == -1) {
            builder.restart();
            continue;
          }
          if (index < 0 || static_cast<std::uint64_t>(index) >= layout_.vertex_count) {
            return parse_error_at_line(name_,
                                       element_word(element) + " " + std::to_string(i) +
                                           " refers to vertex " + std::to_string(index) +
                                           " but there are " +
                                           std::to_string(layout_.vertex_count) + " vertices",
                                       line());
          }
          if (strips) {
            builder.add(static_cast<VertexIndex>(index));
          } else {
            corners_.push_back(static_cast<VertexIndex>(index));
          }
        }
        if (!strips && positions_ready) faces_->add(mesh_->positions, corners_);
        if (!strips && !positions_ready) faces_->add_deferred(corners_);
      }
    }
    return Status::ok();
  }

  Status skip_element(const PlyElement& element) {
    if (element.properties.empty()) return Status::ok();
    ERGC_RETURN_IF_ERROR(check_count(element, element.min_ascii_size(-1, 0)));
    for (std::uint64_t i = 0; i < element.count; ++i) {
      for (const PlyProperty& property : element.properties) {
        ERGC_RETURN_IF_ERROR(skip_property(element, property, i));
      }
    }
    return Status::ok();
  }

  TextCursor cursor_;
  const PlyHeader& header_;
  const Layout& layout_;
  const std::string& name_;
  Mesh* mesh_;
  FaceTriangulator* faces_;
  std::vector<VertexIndex> corners_;
  MeshReadInfo* info_;
};

}  // namespace

Expected<Mesh> read_ply(std::string_view bytes, const std::string& name, MeshReadInfo& info) {
  info.format = "PLY";
  if (bytes.empty()) return parse_error(name, "empty file");
  Expected<PlyHeader> header = parse_header(bytes, name);
  if (!header) return header.status();
  Expected<Layout> layout = plan(*header, name);
  if (!layout) return layout.status();

  Mesh mesh;
  FaceTriangulator faces(&mesh.triangles);
  Status status;
  switch (header->encoding) {
    case Encoding::kAscii:
      info.format = "ascii PLY";
      status = AsciiBody(bytes, *header, *layout, name, &mesh, &faces, &info).read();
      break;
    case Encoding::kLittleEndian:
      info.format = "binary little-endian PLY";
      status = BinaryBody<false>(bytes, *header, *layout, name, &mesh, &faces, &info).read();
      break;
    case Encoding::kBigEndian:
      info.format = "binary big-endian PLY";
      status = BinaryBody<true>(bytes, *header, *layout, name, &mesh, &faces, &info).read();
      break;
  }
  if (!status.is_ok()) return status;

  faces.finish(mesh.positions);
  info.polygons += faces.faces();  // strip triangles are already counted
  info.triangulated_polygons = faces.triangulated();
  return mesh;
}

std::optional<std::uint64_t> ply_binary_extent(std::string_view head) {
  if (head.find("end_header") == std::string_view::npos) return std::nullopt;
  const Expected<PlyHeader> header = parse_header(head, "head");
  if (!header || header->encoding == Encoding::kAscii) return std::nullopt;
  const auto most_entries = [](PlyType count_type) -> std::optional<std::uint64_t> {
    switch (count_type) {
      case PlyType::kInt8:
        return 127;
      case PlyType::kUInt8:
        return 255;
      case PlyType::kInt16:
        return 32767;
      case PlyType::kUInt16:
        return 65535;
      default:
        return std::nullopt;
    }
  };
  constexpr std::uint64_t kLimit = std::uint64_t{1} << 62;
  std::uint64_t total = header->body_offset;
  for (const PlyElement& element : header->elements) {
    std::uint64_t largest = 0;
    for (const PlyProperty& p : element.properties) {
      if (!p.is_list) {
        largest += type_size(p.value_type);
        continue;
      }
      const std::optional<std::uint64_t> entries = most_entries(p.count_type);
      if (!entries) return std::nullopt;
      largest += type_size(p.count_type) + *entries * type_size(p.value_type);
    }
    if (largest > 0 && element.count > (kLimit - total) / largest) return std::nullopt;
    total += element.count * largest;
  }
  return total;
}

}  // namespace ergc::formats
