// The keyword arguments that choose a height function, as the library's
// settings: the module's counterpart of `--direction`, `--slices`, `--levels`.
#pragma once

#include <pybind11/pybind11.h>

#include "ergc/mesh.h"
#include "ergc/reeb_graph.h"

namespace ergc::python {

//! 'x', 'y' or 'z' (either case), or any sequence of three finite numbers,
//! as given: the library makes it a unit vector and refuses zero. Raises
//! UsageError otherwise.
Vec3 direction_from(pybind11::handle direction);

//! `slices` uniform levels along `direction`, or the heights in `levels`
//! (None, or a sequence of finite numbers) when it is not None. Raises
//! UsageError for a bad direction or a level that is not a finite number.
GraphSettings graph_settings_from(int slices, pybind11::handle direction, pybind11::handle levels);

}  // namespace ergc::python
