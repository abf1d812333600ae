// How the .erg container predicts contour points (docs/FORMAT.md, "Points"):
// along the loop (previous point, linear, the previous edge turned by a
// regular polygon's angle) and, in format version 2, from an earlier contour
// of about the same shape. Integer arithmetic only, so that the writer and
// every reader predict the same grid points. Used by container/contour_section.cpp.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace ergc::container::point_prediction {

//! A contour on the quantization grid: what both sides of the codec serialize.
struct QuantizedContour {
  std::uint32_t level = 0;
  std::vector<std::int32_t> xy;  // x0 y0 x1 y1 ...
};

//! How a contour's points are predicted from the ones before: version 1
//! has the first two; version 2 adds turning the previous edge by the exterior
//! angle of a regular polygon with the contour's point count, because the
//! simplified contours are short, roughly convex loops (a few points each)
//! whose edges turn by about that angle at every vertex.
enum PointPredictor : int { kPreviousPoint = 0, kLinear = 1, kTurnLeft = 2, kTurnRight = 3 };
inline constexpr int kPredictorsV2 = 4;

//! The rotation by the exterior angle 2 pi / n of a regular n-gon as Q14
//! cosine and sine. Integer arithmetic only (Cayley form with
//! t = tan(pi / n) ~ pi / n + (pi / n)^3 / 3 in Q16), so that every platform
//! predicts the same grid points.
struct PolygonTurn {
  std::int64_t cos_q14 = 1 << 14, sin_q14 = 0;
  explicit PolygonTurn(std::size_t n) {
    constexpr std::int64_t kPiQ16 = 205887;  // round(pi * 2^16)
    const auto count = static_cast<std::int64_t>(std::max<std::size_t>(n, 3));
    const std::int64_t a = (kPiQ16 + count / 2) / count;
    const std::int64_t t = a + a * a / 65536 * a / (3 * 65536);
    const std::int64_t t2 = t * t / 65536;
    cos_q14 = ((65536 - t2) << 14) / (65536 + t2);
    sin_q14 = ((2 * t) << 14) / (65536 + t2);
  }
};

//! v2 codes the residual of a point predicted along an edge in that edge's
//! frame (along it, across it): a simplified contour's edges vary in length
//! far more than in direction, so the across part stays small. The map is an
//! exactly invertible integer rotation (quarter turns, then three lifting
//! shears with Q16 factors), so both sides agree bit for bit; a zero edge is
//! the identity.
class EdgeFrame {
 public:
  EdgeFrame(std::int64_t tx, std::int64_t ty) {
    if (tx == 0 && ty == 0) return;
    // Quarter turns until the edge is within 45 degrees of +x.
    while (!(tx > 0 && std::abs(ty) <= tx)) {
      const std::int64_t x = tx;
      tx = ty;
      ty = -x;
      ++quarter_turns_;
    }
    // Exact in binary64 (|t| < 2^26), and sqrt and / are correctly rounded,
    // so these factors are the same on every IEEE-754 platform.
    const double x = static_cast<double>(tx), y = static_cast<double>(ty);
    const double length = std::sqrt(x * x + y * y);
    tan_half_q16_ = static_cast<std::int64_t>(std::nearbyint(y / (length + x) * 65536.0));
    sin_q16_ = static_cast<std::int64_t>(std::nearbyint(y / length * 65536.0));
  }
  //! (dx, dy) -> (along, across).
  std::array<std::int64_t, 2> to_frame(std::array<std::int64_t, 2> d) const {
    for (int k = 0; k < quarter_turns_; ++k) d = {d[1], -d[0]};
    d[0] += shear(tan_half_q16_, d[1]);
    d[1] -= shear(sin_q16_, d[0]);
    d[0] += shear(tan_half_q16_, d[1]);
    return d;
  }
  //! (along, across) -> (dx, dy), the inverse of to_frame.
  std::array<std::int64_t, 2> from_frame(std::array<std::int64_t, 2> r) const {
    r[0] -= shear(tan_half_q16_, r[1]);
    r[1] += shear(sin_q16_, r[0]);
    r[0] -= shear(tan_half_q16_, r[1]);
    for (int k = 0; k < quarter_turns_; ++k) r = {-r[1], r[0]};
    return r;
  }

 private:
  static std::int64_t shear(std::int64_t factor_q16, std::int64_t v) {
    const std::int64_t p = factor_q16 * v;
    return (p >= 0 ? p + 32768 : p - 32768) / 65536;
  }
  int quarter_turns_ = 0;
  std::int64_t tan_half_q16_ = 0, sin_q16_ = 0;
};

//! The prediction of point i >= 1 and the frame its residual is coded in.
struct PointPrediction {
  std::array<std::int64_t, 2> point;
  EdgeFrame frame;
};
//! The prediction of point i >= 1 from points 0..i-1 by `predictor`.
PointPrediction predict_point(const std::int32_t* xy, std::size_t i, int predictor,
                              const PolygonTurn& turn);

//! About the bits a residual costs (the binarization's length and mantissa).
inline int residual_cost(std::int64_t r) {
  return 1 + 2 * std::bit_width(static_cast<std::uint64_t>(r < 0 ? -r : r));
}

//! A predicted grid value on the grid of 2^shift steps (rounded to nearest).
inline std::int64_t shifted_prediction(std::int64_t predicted, int shift) {
  return shift == 0 ? predicted : (predicted + (std::int64_t{1} << (shift - 1))) >> shift;
}

// Version 2's reference prediction: a contour predicted from an earlier one
// of about the same shape, walking that contour's vertices. A tube's
// contours one level apart repeat most of each other's vertices (the mesh is
// often a prism or a gently changing sweep there), which no predictor along
// the loop itself can see.
inline constexpr int kReferenceDisplaced =
    1;                                        // add the latest point's displacement from its vertex
inline constexpr int kReferenceBackward = 2;  // walk the reference against its orientation
inline constexpr int kReferenceTangent = 4;   // residuals along and across the reference
inline constexpr int kReferenceModes = 8;
// The encoder compares a contour with at most this many earlier contours,
// the ones whose bounding boxes are nearest to its own.
inline constexpr std::size_t kReferenceCandidates = 8;
// And tries advances of at most this many reference vertices per point.
inline constexpr std::size_t kMaxTriedAdvance = 16;

//! A walk along a reference contour (grid values `reference`, full grid)
//! predicting the points of a contour with grid shift `shift`.
struct ReferenceWalk {
  const std::vector<std::int32_t>& reference;
  int shift;
  int mode;
  std::size_t size() const { return reference.size() / 2; }
  std::int64_t vertex(std::size_t j, int axis) const {
    return shifted_prediction(reference[2 * j + axis], shift);
  }
  std::size_t advance(std::size_t j, std::size_t by) const {
    const std::size_t m = size();
    return (mode & kReferenceBackward) ? (j + m - by % m) % m : (j + by) % m;
  }
  //! The frame a residual from vertex j is coded in: in tangent mode the
  //! reference's tangent there (the chord of its neighbours), as a point of a
  //! smooth contour one level on tends to slide along it; else x and y, which
  //! suit axis-aligned (CAD) contours better.
  EdgeFrame tangent_frame(std::size_t j) const {
    if (!(mode & kReferenceTangent)) return EdgeFrame(0, 0);
    const std::size_t m = size(), next = (j + 1) % m, previous = (j + m - 1) % m;
    return EdgeFrame(vertex(next, 0) - vertex(previous, 0), vertex(next, 1) - vertex(previous, 1));
  }
  //! The coded residual of point (x, y) predicted from vertex j plus `offset`.
  std::array<std::int64_t, 2> residual(std::int64_t x, std::int64_t y, std::size_t j,
                                       const std::array<std::int64_t, 2>& offset) const {
    return tangent_frame(j).to_frame({x - vertex(j, 0) - offset[0], y - vertex(j, 1) - offset[1]});
  }
};

//! The encoder's choice for one contour: which earlier contour (`back`
//! contours before it; 0 = none), the walk's mode, its first vertex and the
//! advance before each further point.
struct ReferencePlan {
  std::size_t back = 0;
  int mode = 0;
  std::size_t start = 0;
  std::vector<std::size_t> advances;
  int cost = 0;
};

//! About the bits the residuals of `predictor` cost, to choose the cheapest.
int predictor_cost(const std::vector<std::int32_t>& xy, int predictor);

//! The best reference plan for contour `k` among the earlier contours with
//! the nearest bounding boxes (plan.back == 0 when none is given).
ReferencePlan plan_reference(const std::vector<QuantizedContour>& contours, std::size_t k,
                             const std::vector<std::int32_t>& w, int shift);

//! The largest s <= max_shift such that every grid value of the contour is a
//! multiple of 2^s (the encoder may snap a level onto a coarser grid).
int common_shift(const std::vector<std::int32_t>& xy, int max_shift);

}  // namespace ergc::container::point_prediction
