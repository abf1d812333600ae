// What the .erg writer accepts: a sketch that keeps its own invariants and
// whose values the container can hold.
#pragma once

#include "core/sketch.h"
#include "ergc/status.h"

namespace ergc::container {

//! Ok for a sketch the writer can store. kUsage when sketch.bits is outside
//! kMinBits..kMaxBits; kInternal when the sketch breaks its own invariants
//! (an empty or degenerate box, a direction that is not a unit vector,
//! levels not finite and ascending, an index out of range, a contour with
//! fewer than three points, a non-finite point, more than kMaxCount items).
Status check_sketch(const Sketch& sketch);

}  // namespace ergc::container
