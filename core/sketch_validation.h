// Whether a Sketch describes a closed surface the decoder can build: the
// checks shared by `ergc decode` and `ergc info FILE.erg`, so that both
// accept and refuse the same files.
#pragma once

#include "core/sketch.h"
#include "ergc/status.h"

namespace ergc {

//! Ok when `sketch` is structurally sound: a unit direction, finite levels,
//! points and representatives, every index in range, every contour the top
//! of exactly one patch and the bottom of exactly one (an arc's section or a
//! node's loop), and every node's contours exactly the ends of its arcs.
//! Otherwise kBadInput "sketch: what is wrong", naming the contour, arc or
//! node. Linear in the sketch's size.
Status validate_sketch(const Sketch& sketch);

}  // namespace ergc
