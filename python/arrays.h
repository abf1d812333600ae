// numpy arrays <-> ergc::Mesh. A Mesh built here keeps the invariant every
// mesh reader keeps (include/ergc/mesh.h), so the library may rely on it.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <vector>

#include "ergc/mesh.h"

namespace ergc::python {

//! The mesh of `vertices` (N x 3, any real dtype, any layout; converted to
//! float64) and `faces` (M x 3, any integer dtype). Raises UsageError naming
//! the argument (`vertices_name`, `faces_name`) and the offending element
//! for a wrong shape or dtype, a non-finite coordinate or one beyond
//! kMaxCoordinate, an extent below kMinExtent, or an index that is negative
//! or not below N. Needs the GIL.
Mesh mesh_from_arrays(pybind11::handle vertices, pybind11::handle faces, const char* vertices_name,
                      const char* faces_name);

//! `points` as a float64 N x 3 array.
pybind11::array_t<double> point_array(const std::vector<Vec3>& points);

//! `point` as a float64 array of shape (3,).
pybind11::array_t<double> vector_array(const Vec3& point);

//! `triangles` as an int64 M x 3 array (numpy's index type).
pybind11::array_t<std::int64_t> triangle_array(const std::vector<Triangle>& triangles);

}  // namespace ergc::python
