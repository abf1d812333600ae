#include "python/arguments.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <string>

#include "python/errors.h"

namespace ergc::python {
namespace {

namespace py = pybind11;

// `object` as a one-dimensional float64 array, or an error naming `name`.
py::array_t<double> numbers_from(py::handle object, const char* name, const char* expected) {
  // Strings are sequences too; numpy would read '1,2,3' as one string.
  if (!py::isinstance<py::str>(object)) {
    using Float64 = py::array_t<double, py::array::c_style | py::array::forcecast>;
    Float64 numbers = Float64::ensure(object);
    if (numbers && numbers.ndim() == 1) return numbers;
  }
  raise_usage(std::string(name) + " must be " + expected + ", not " +
              py::repr(object).cast<std::string>());
}

}  // namespace

Vec3 direction_from(py::handle direction) {
  constexpr const char* kExpected = "'x', 'y', 'z' or three numbers (x, y, z)";
  if (py::isinstance<py::str>(direction)) {
    const std::string axis = direction.cast<std::string>();
    if (axis == "x" || axis == "X") return {1, 0, 0};
    if (axis == "y" || axis == "Y") return {0, 1, 0};
    if (axis == "z" || axis == "Z") return {0, 0, 1};
    raise_usage(std::string("direction must be ") + kExpected + ", not '" + axis + "'");
  }
  const py::array_t<double> numbers = numbers_from(direction, "direction", kExpected);
  if (numbers.shape(0) != 3) {
    raise_usage(std::string("direction must be ") + kExpected + ", not " +
                std::to_string(numbers.shape(0)) + " numbers");
  }
  const Vec3 d{numbers.at(0), numbers.at(1), numbers.at(2)};
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z)) {
    raise_usage("direction must be a finite vector, not " +
                py::repr(direction).cast<std::string>());
  }
  return d;
}

GraphSettings graph_settings_from(int slices, py::handle direction, py::handle levels) {
  GraphSettings settings;
  settings.direction = direction_from(direction);
  settings.slices = slices;
  if (levels.is_none()) return settings;
  const py::array_t<double> heights =
      numbers_from(levels, "levels", "None or a sequence of heights");
  // An empty list would silently mean `slices` uniform levels.
  if (heights.shape(0) == 0) raise_usage("levels must hold at least one height (or be None)");
  for (py::ssize_t k = 0; k < heights.shape(0); ++k) {
    const double height = heights.at(k);
    if (!std::isfinite(height)) {
      raise_usage("levels[" + std::to_string(k) + "] is " + std::to_string(height) +
                  ": levels must be finite");
    }
    settings.levels.push_back(height);
  }
  return settings;
}

}  // namespace ergc::python
