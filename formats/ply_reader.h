// Stanford PLY: ascii, binary_little_endian and binary_big_endian. Positions
// come from the "vertex" element's x, y, z (any numeric type, among any other
// properties); faces from the "face" element's "vertex_indices" (or
// "vertex_index") list of any count and index types, other face properties
// allowed before or after it; or from a "tristrips" element (index lists with
// -1 restarts). Every other element is skipped.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "ergc/mesh.h"
#include "ergc/status.h"
#include "ergc/mesh_io.h"

namespace ergc::formats {

//! Parses PLY bytes. Polygons are triangulated; strips are unrolled with
//! alternating winding and their degenerate (stitching) triangles dropped and
//! counted in info.dropped_strip_triangles. Fails with kBadInput ("NAME: what
//! (line N)" in the header and ascii data, "(byte N)" in binary data) on a
//! malformed header, element counts the remaining bytes cannot hold, a file
//! that ends inside an element, a non-finite coordinate, a face with fewer
//! than three corners, an index out of range, or no face/tristrips element.
Expected<Mesh> read_ply(std::string_view bytes, const std::string& name, MeshReadInfo& info);

//! For a binary PLY whose header lies in `head`: the most bytes the file can
//! use (the header, then every element at its largest: lists at the most
//! entries their count type can say). Nothing for ascii, an incomplete or bad
//! header, or list counts of 32 bits (no useful bound). gunzip's extent.
std::optional<std::uint64_t> ply_binary_extent(std::string_view head);

}  // namespace ergc::formats
