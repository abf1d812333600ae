// Unit directions in four bytes: the octahedral map (Meyer et al., "On
// Floating-Point Normal Vectors", 2010) with 16 bits per coordinate. A
// direction the encoder chooses itself (`--direction auto`) is snapped to this
// grid before anything is sliced, so the container stores it exactly in four
// bytes rather than three f64.
#pragma once

#include <array>
#include <cstdint>

#include "ergc/mesh.h"

namespace ergc {

//! The two 16-bit codes of the grid direction nearest `unit` (a unit vector).
std::array<std::uint16_t, 2> octahedral_code(const Vec3& unit);

//! The unit direction of a code: the octahedral point, normalized after
//! dividing by its largest component (so its length is 1 within 1e-15).
Vec3 octahedral_direction(const std::array<std::uint16_t, 2>& code);

}  // namespace ergc
