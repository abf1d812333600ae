// The GLB container (glTF 2.0 binary): the 12-byte header, then a JSON chunk
// and a BIN chunk, shared by the writers that build their own glTF JSON
// (compact_glb.cpp, draco_glb.cpp).
#pragma once

#include <array>
#include <string>

namespace ergc::formats {

//! A GLB of `json` (padded with spaces) and `bin` (padded with zeros), each
//! to 4 bytes as the container requires.
std::string glb_container(std::string json, std::string bin);

//! `value` as the double with the fewest decimal digits that reads back as
//! the same float, so the JSON (whose writer prints a double's shortest
//! round trip) holds "122.89754" rather than "122.89753723144531": a
//! client reading the float gets exactly `value`.
double shortest_float_for_json(float value);
//! shortest_float_for_json of each of the three.
std::array<double, 3> shortest_floats_for_json(const float (&xyz)[3]);

}  // namespace ergc::formats
