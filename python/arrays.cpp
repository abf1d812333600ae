#include "python/arrays.h"

#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include "python/errors.h"

namespace ergc::python {
namespace {

namespace py = pybind11;

// Positions go out with one memcpy.
static_assert(sizeof(Vec3) == 3 * sizeof(double) && std::is_trivially_copyable_v<Vec3>);

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t axis = 0; axis < array.ndim(); ++axis) {
    if (axis > 0) text += ", ";
    text += std::to_string(array.shape(axis));
  }
  return text + (array.ndim() == 1 ? ",)" : ")");
}

// `object` as an array of shape (rows, 3) whose dtype kind is one of
// `kinds` ("fiu": real numbers, "iu": integers).
py::array checked_array(py::handle object, const char* name, const char* kinds,
                        const char* kind_text) {
  py::array array = py::array::ensure(object);
  if (!array) raise_usage(std::string(name) + " must be an array of shape (N, 3)");
  const char kind = array.dtype().kind();
  if (std::strchr(kinds, kind) == nullptr) {
    raise_usage(std::string(name) + " must hold " + kind_text + ", not dtype " +
                py::str(array.dtype()).cast<std::string>());
  }
  if (array.ndim() != 2 || array.shape(1) != 3) {
    raise_usage(std::string(name) + " must have shape (N, 3), not " + shape_text(array));
  }
  // Vertex indices are 32-bit (include/ergc/mesh.h).
  if (static_cast<std::uint64_t>(array.shape(0)) > std::numeric_limits<VertexIndex>::max()) {
    raise_usage(std::string(name) + " has " + std::to_string(array.shape(0)) +
                " rows, more than ergc's 32-bit indices address");
  }
  return array;
}

std::vector<Vec3> positions_from(py::handle object, const char* name) {
  const py::array checked = checked_array(object, name, "fiu", "real numbers");
  using Float64 = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Float64 array = Float64::ensure(checked);
  if (!array) raise_usage(std::string(name) + ": cannot convert to float64");
  const auto values = array.unchecked<2>();
  std::vector<Vec3> positions(static_cast<std::size_t>(values.shape(0)));
  for (py::ssize_t row = 0; row < values.shape(0); ++row)
    positions[static_cast<std::size_t>(row)] = {values(row, 0), values(row, 1), values(row, 2)};
  return positions;
}

// check_mesh's finding in the module's words: the argument and the element.
[[noreturn]] void raise_defect(const MeshDefect& defect, const char* vertices_name) {
  char text[200];
  if (defect.kind == MeshDefect::Kind::kTooSmall) {
    std::snprintf(text, sizeof text,
                  "%s spans only %.6g (the largest side of its bounding box), below the "
                  "smallest size ergc accepts (1e-50)",
                  vertices_name, defect.value);
  } else {
    std::snprintf(text, sizeof text, "%s[%zu, %d] is %.6g: %s", vertices_name, defect.element,
                  defect.axis, defect.value,
                  defect.kind == MeshDefect::Kind::kCoordinateOutOfRange
                      ? "beyond the range ergc accepts (magnitude at most 1e38)"
                      : "coordinates must be finite");
  }
  raise_usage(text);
}

template <typename Index>
std::vector<Triangle> triangles_as(const py::array& checked, std::size_t vertex_count,
                                   const char* name, const char* vertices_name) {
  using Indices = py::array_t<Index, py::array::c_style | py::array::forcecast>;
  const Indices array = Indices::ensure(checked);
  if (!array)
    raise_usage(std::string(name) + ": cannot convert to " + std::to_string(sizeof(Index) * 8) +
                "-bit integers");
  const auto values = array.template unchecked<2>();
  std::vector<Triangle> triangles(static_cast<std::size_t>(values.shape(0)));
  for (py::ssize_t row = 0; row < values.shape(0); ++row) {
    for (py::ssize_t corner = 0; corner < 3; ++corner) {
      const Index index = values(row, corner);
      bool negative = false;
      if constexpr (std::is_signed_v<Index>) negative = index < 0;
      if (negative || static_cast<std::uint64_t>(index) >= vertex_count) {
        raise_usage(std::string(name) + "[" + std::to_string(row) + ", " + std::to_string(corner) +
                    "] is " + std::to_string(index) + ": " +
                    (negative ? "indices must not be negative"
                              : "out of range for the " + std::to_string(vertex_count) +
                                    " vertices of " + vertices_name));
      }
      triangles[static_cast<std::size_t>(row)][static_cast<std::size_t>(corner)] =
          static_cast<VertexIndex>(index);
    }
  }
  return triangles;
}

std::vector<Triangle> triangles_from(py::handle object, std::size_t vertex_count, const char* name,
                                     const char* vertices_name) {
  const py::array checked = checked_array(object, name, "iu", "integers");
  // Unsigned 64-bit indices would wrap to negative ones as int64.
  if (checked.dtype().kind() == 'u') {
    return triangles_as<std::uint64_t>(checked, vertex_count, name, vertices_name);
  }
  return triangles_as<std::int64_t>(checked, vertex_count, name, vertices_name);
}

}  // namespace

Mesh mesh_from_arrays(py::handle vertices, py::handle faces, const char* vertices_name,
                      const char* faces_name) {
  Mesh mesh;
  mesh.positions = positions_from(vertices, vertices_name);
  // Without triangles yet, check_mesh sees the coordinates and the extent:
  // coordinates are reported before the faces are converted (and their
  // indices checked), the extent after, as the module always has.
  MeshDefect defect;
  if (!check_mesh(mesh, &defect).is_ok() && defect.kind != MeshDefect::Kind::kTooSmall)
    raise_defect(defect, vertices_name);
  mesh.triangles = triangles_from(faces, mesh.positions.size(), faces_name, vertices_name);
  if (defect.kind == MeshDefect::Kind::kTooSmall) raise_defect(defect, vertices_name);
  return mesh;
}

py::array_t<double> point_array(const std::vector<Vec3>& points) {
  py::array_t<double> array({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  if (!points.empty())
    std::memcpy(array.mutable_data(), points.data(), points.size() * sizeof(Vec3));
  return array;
}

py::array_t<double> vector_array(const Vec3& point) { return py::array_t<double>(3, &point.x); }

py::array_t<std::int64_t> triangle_array(const std::vector<Triangle>& triangles) {
  py::array_t<std::int64_t> array({static_cast<py::ssize_t>(triangles.size()), py::ssize_t{3}});
  auto values = array.mutable_unchecked<2>();
  for (std::size_t row = 0; row < triangles.size(); ++row) {
    for (std::size_t corner = 0; corner < 3; ++corner) {
      values(static_cast<py::ssize_t>(row), static_cast<py::ssize_t>(corner)) =
          triangles[row][corner];
    }
  }
  return array;
}

}  // namespace ergc::python
