#include "container/point_prediction.h"

#include <limits>
#include <utility>

namespace ergc::container::point_prediction {
namespace {

std::int64_t round_q14(std::int64_t v) { return (v >= 0 ? v + 8192 : v - 8192) / 16384; }

//! The prediction of coordinate `axis` of point i >= 1 from points 0..i-1.
std::int64_t predict(const std::int32_t* xy, std::size_t i, int axis, int predictor,
                     const PolygonTurn& turn) {
  const std::int64_t p = xy[2 * (i - 1) + axis];
  if (predictor == kPreviousPoint || i < 2) return p;
  const std::int64_t ex = xy[2 * (i - 1)] - xy[2 * (i - 2)];
  const std::int64_t ey = xy[2 * (i - 1) + 1] - xy[2 * (i - 2) + 1];
  if (predictor == kLinear) return p + (axis == 0 ? ex : ey);
  const std::int64_t s = predictor == kTurnLeft ? turn.sin_q14 : -turn.sin_q14;
  return p + round_q14(axis == 0 ? turn.cos_q14 * ex - s * ey : s * ex + turn.cos_q14 * ey);
}

//! The cheapest greedy walk of `walk` predicting the shifted points `w`.
ReferencePlan plan_walk(const ReferenceWalk& walk, const std::vector<std::int32_t>& w) {
  ReferencePlan plan;
  plan.mode = walk.mode;
  const std::size_t m = walk.size(), n = w.size() / 2;
  int best = std::numeric_limits<int>::max();
  for (std::size_t j = 0; j < m; ++j) {
    const auto r = walk.residual(w[0], w[1], j, {0, 0});
    const int cost =
        residual_cost(static_cast<std::int64_t>(j)) + residual_cost(r[0]) + residual_cost(r[1]);
    if (cost < best) {
      best = cost;
      plan.start = j;
    }
  }
  plan.cost = best;
  std::size_t j = plan.start;
  std::array<std::int64_t, 2> displacement{w[0] - walk.vertex(j, 0), w[1] - walk.vertex(j, 1)};
  for (std::size_t i = 1; i < n; ++i) {
    const std::array<std::int64_t, 2> offset =
        (walk.mode & kReferenceDisplaced) ? displacement : std::array<std::int64_t, 2>{0, 0};
    std::size_t best_advance = 0;
    best = std::numeric_limits<int>::max();
    for (std::size_t by = 0; by < std::min(m, kMaxTriedAdvance + 1); ++by) {
      const std::size_t k = walk.advance(j, by);
      const auto r = walk.residual(w[2 * i], w[2 * i + 1], k, offset);
      const int cost = residual_cost(static_cast<std::int64_t>(by) - 1) + residual_cost(r[0]) +
                       residual_cost(r[1]);
      if (cost < best) {
        best = cost;
        best_advance = by;
      }
    }
    plan.cost += best;
    plan.advances.push_back(best_advance);
    j = walk.advance(j, best_advance);
    displacement = {w[2 * i] - walk.vertex(j, 0), w[2 * i + 1] - walk.vertex(j, 1)};
  }
  return plan;
}

}  // namespace

PointPrediction predict_point(const std::int32_t* xy, std::size_t i, int predictor,
                              const PolygonTurn& turn) {
  const std::array<std::int64_t, 2> point{predict(xy, i, 0, predictor, turn),
                                          predict(xy, i, 1, predictor, turn)};
  return {point, EdgeFrame(point[0] - xy[2 * (i - 1)], point[1] - xy[2 * (i - 1) + 1])};
}

//! About the bits the residuals of `predictor` cost, to choose the cheapest.
int predictor_cost(const std::vector<std::int32_t>& xy, int predictor) {
  int cost = 0;
  const std::size_t n = xy.size() / 2;
  const PolygonTurn turn(n);
  for (std::size_t i = 1; i < n; ++i) {
    const PointPrediction predicted = predict_point(xy.data(), i, predictor, turn);
    const auto r = predicted.frame.to_frame(
        {xy[2 * i] - predicted.point[0], xy[2 * i + 1] - predicted.point[1]});
    cost += residual_cost(r[0]) + residual_cost(r[1]);
  }
  return cost;
}

//! The best reference plan for contour `k` among the earlier contours with
//! the nearest bounding boxes (plan.back == 0 when none is given).
ReferencePlan plan_reference(const std::vector<QuantizedContour>& contours, std::size_t k,
                             const std::vector<std::int32_t>& w, int shift) {
  const auto box_of = [](const std::vector<std::int32_t>& xy) {
    std::array<std::int32_t, 4> box{xy[0], xy[1], xy[0], xy[1]};
    for (std::size_t i = 0; i < xy.size(); i += 2) {
      box = {std::min(box[0], xy[i]), std::min(box[1], xy[i + 1]), std::max(box[2], xy[i]),
             std::max(box[3], xy[i + 1])};
    }
    return box;
  };
  const auto box = box_of(contours[k].xy);
  std::vector<std::pair<std::int64_t, std::size_t>> nearest;  // (box distance, back)
  for (std::size_t back = 1; back <= k; ++back) {
    const auto other = box_of(contours[k - back].xy);
    std::int64_t distance = 0;
    for (int i = 0; i < 4; ++i) distance += std::abs(std::int64_t{box[i]} - other[i]);
    nearest.push_back({distance, back});
  }
  const std::size_t kept = std::min(nearest.size(), kReferenceCandidates);
  std::partial_sort(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(kept),
                    nearest.end());
  ReferencePlan best;
  best.cost = std::numeric_limits<int>::max();
  for (std::size_t i = 0; i < kept; ++i) {
    const std::size_t back = nearest[i].second;
    for (int mode = 0; mode < kReferenceModes; ++mode) {
      ReferencePlan plan = plan_walk({contours[k - back].xy, shift, mode}, w);
      plan.back = back;
      plan.cost += residual_cost(static_cast<std::int64_t>(back)) + 2;
      if (plan.cost < best.cost) best = std::move(plan);
    }
  }
  return best;
}

//! The largest s <= max_shift such that every grid value of the contour is a
//! multiple of 2^s (the encoder may snap a level onto a coarser grid).
int common_shift(const std::vector<std::int32_t>& xy, int max_shift) {
  int s = max_shift;
  for (std::int32_t v : xy) {
    s = std::min(s, std::countr_zero(static_cast<std::uint32_t>(v) | (1u << max_shift)));
  }
  return s;
}

}  // namespace ergc::container::point_prediction
