// Tighter upper bounds for CGAL's interval arithmetic in round-to-nearest
// mode (CGAL_ALWAYS_ROUND_TO_NEAREST, the only mode WebAssembly has).
// CGAL then bounds every sum and product by the next double up, so even an
// exact 0 (x - x, or 0 * y) becomes [-4.9e-324, 4.9e-324]: no sign can be
// certified zero, and every degenerate predicate (collinear contour points,
// triangles that share a vertex) runs CGAL's exact arithmetic without GMP
// (MP_Float), about 20 us a call; the decoder took 10 times the native time.
// Here a sum is widened only when it was rounded down (Knuth's TwoSum gives
// the exact rounding error in round-to-nearest), and a product or quotient
// with a zero operand is exact; anything else is widened as CGAL does. The
// bounds stay conservative, so the predicates stay exact.
// Force-included wherever CGAL is (the CGAL::CGAL stand-in of
// web/CMakeLists.txt): the operator macros must be replaced before
// CGAL/Interval_nt.h expands them.
#pragma once

#ifdef CGAL_ALWAYS_ROUND_TO_NEAREST
#include <CGAL/FPU.h>

#include <cmath>
#include <limits>

namespace ergc::web {

//! The double just above `d` unless `d` is already an upper bound.
inline double next_up(double d) {
  return std::nextafter(d, std::numeric_limits<double>::infinity());
}

//! An upper bound of a + b: the rounded sum, or the next double when the
//! rounding went down (or overflowed, which TwoSum sees as NaN).
inline double add_up(double a, double b) {
  const double s = a + b;
  const double b_virtual = s - a;
  const double error = (a - (s - b_virtual)) + (b - b_virtual);
  return error <= 0 ? s : next_up(s);
}

inline double mul_up(double a, double b) { return a == 0 || b == 0 ? a * b : next_up(a * b); }
inline double div_up(double a, double b) { return a == 0 && b != 0 ? a / b : next_up(a / b); }
inline double square_up(double a) { return a == 0 ? 0.0 : next_up(a * a); }

}  // namespace ergc::web

#undef CGAL_IA_ADD
#undef CGAL_IA_SUB
#undef CGAL_IA_MUL
#undef CGAL_IA_DIV
#define CGAL_IA_ADD(a, b) ::ergc::web::add_up((a), (b))
#define CGAL_IA_SUB(a, b) ::ergc::web::add_up((a), -(b))
#define CGAL_IA_MUL(a, b) ::ergc::web::mul_up((a), (b))
#define CGAL_IA_DIV(a, b) ::ergc::web::div_up((a), (b))
#define CGAL_IA_SQUARE(a) ::ergc::web::square_up(a)
#endif
