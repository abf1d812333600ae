// ergc.Error and its subclasses: the library's Status codes as Python
// exceptions, one class per exit code of the command line tool.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <utility>

#include "ergc/status.h"

namespace ergc::python {

//! Adds Error (a RuntimeError) and InternalError (1), UsageError (2, also a
//! ValueError), UnreadableInput (3) and TopologyError (4) to `module`, each
//! with the class attribute `exit_code`. Call once, before any raise_status.
void add_error_classes(pybind11::module_& module);

//! Raises the class of `status.code()` with the status's message.
[[noreturn]] void raise_status(const Status& status);

//! Raises UsageError with `message`: an argument the module cannot use.
[[noreturn]] void raise_usage(const std::string& message);

//! The value of `result`, or raises its status.
template <typename T>
T value_or_raise(Expected<T>&& result) {
  if (!result) raise_status(result.status());
  return std::move(result).value();
}

}  // namespace ergc::python
