#include "python/errors.h"

#include <array>
#include <optional>
#include <string>

namespace ergc::python {
namespace {

namespace py = pybind11;

// Indexed by StatusCode. The classes live as long as the interpreter: their
// references are never released, as pybind11 does with its own exception
// types (a static py::object would be destroyed after the interpreter).
std::array<PyObject*, 5> error_classes{};

// Creates module.NAME deriving from `bases` (a class or a tuple of classes)
// with `exit_code` set to `code`'s value, or None for the base class.
PyObject* add_class(py::module_& module, const char* name, const char* doc, py::handle bases,
                    std::optional<StatusCode> code) {
  const std::string qualified = std::string(PyModule_GetName(module.ptr())) + "." + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (cls == nullptr) throw py::error_already_set();
  py::handle(cls).attr("exit_code") =
      code ? py::object(py::int_(static_cast<int>(*code))) : py::object(py::none());
  module.add_object(name, py::handle(cls));  // takes its own reference
  if (code) error_classes[static_cast<int>(*code)] = cls;
  return cls;
}

}  // namespace

void add_error_classes(py::module_& module) {
  const py::handle error = add_class(
      module, "Error",
      "Base of every ergc error. Each subclass sets `exit_code`: the exit code of the ergc "
      "command line tool for the same failure.",
      PyExc_RuntimeError, std::nullopt);
  add_class(module, "InternalError",
            "A bug in ergc or an unexpected library failure (exit code 1).", error,
            StatusCode::kInternal);
  // Also a ValueError: what Python code expects a bad argument to raise.
  add_class(module, "UsageError",
            "An argument ergc cannot use: a wrong array shape or dtype, an index out of range, a "
            "setting out of range (exit code 2).",
            py::make_tuple(error, py::handle(PyExc_ValueError)), StatusCode::kUsage);
  add_class(module, "UnreadableInput",
            "A missing, unreadable, truncated or corrupt file or container (exit code 3).", error,
            StatusCode::kBadInput);
  add_class(module, "TopologyError",
            "A mesh that is not a closed orientable manifold, or a decoded surface that does not "
            "keep the original's topology (exit code 4).",
            error, StatusCode::kTopology);
}

void raise_status(const Status& status) {
  const int code = static_cast<int>(status.code());
  // An ok status here would be a bug of the caller: report it as one.
  PyObject* cls = code >= 1 && code < static_cast<int>(error_classes.size())
                      ? error_classes[code]
                      : error_classes[static_cast<int>(StatusCode::kInternal)];
  PyErr_SetString(cls, status.message().c_str());
  throw py::error_already_set();
}

void raise_usage(const std::string& message) { raise_status(usage_error(message)); }

}  // namespace ergc::python
