#include "decoder/loop_cuts.h"

#include <algorithm>
#include <cmath>

namespace ergc::decoder {

double nearest_distance(const Point2& x, const std::vector<Point2>& to) {
  double nearest = HUGE_VAL;
  for (const Point2& y : to) nearest = std::min(nearest, squared_distance(x, y));
  return std::sqrt(nearest);
}

PointsByU::PointsByU(const std::vector<Point2>& points) : sorted_(points) {
  std::sort(sorted_.begin(), sorted_.end());
}

double PointsByU::nearest_squared(const Point2& x) const {
  double nearest = HUGE_VAL;
  // Outward from x's place in the order, each way until the first
  // coordinate alone is as far as the nearest point found: the rest are
  // farther still (rounding keeps du * du + dv * dv >= du * du).
  const auto start = std::lower_bound(sorted_.begin(), sorted_.end(), x);
  for (auto it = start; it != sorted_.end(); ++it) {
    const double du = (*it)[0] - x[0];
    if (du * du >= nearest) break;
    nearest = std::min(nearest, squared_distance(x, *it));
  }
  for (auto it = start; it != sorted_.begin();) {
    --it;
    const double du = (*it)[0] - x[0];
    if (du * du >= nearest) break;
    nearest = std::min(nearest, squared_distance(x, *it));
  }
  return nearest;
}

double nearest_sum(const std::vector<Point2>& from, const std::vector<Point2>& to) {
  return nearest_sum(from, PointsByU(to));
}

double nearest_sum(const std::vector<Point2>& from, const PointsByU& to) {
  double sum = 0;
  for (const Point2& x : from) sum += std::sqrt(to.nearest_squared(x));
  return sum;
}

Point2 midway(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  Point2 best{0, 0};
  double nearest = HUGE_VAL;
  for (const Point2& x : a) {
    for (const Point2& y : b) {
      const double d = squared_distance(x, y);
      if (d < nearest) nearest = d, best = {0.5 * (x[0] + y[0]), 0.5 * (x[1] + y[1])};
    }
  }
  return best;
}

std::vector<std::pair<std::size_t, std::size_t>> cut_candidates(const std::vector<Point2>& loop,
                                                                const std::vector<Point2>& a,
                                                                const std::vector<Point2>& b) {
  constexpr std::size_t kCandidates = 8;
  const std::size_t n = loop.size();
  std::vector<double> to_a(n + 1, 0), to_b(n + 1, 0);  // prefix sums of the distances
  const PointsByU index_a(a), index_b(b);
  for (std::size_t i = 0; i < n; ++i) {
    to_a[i + 1] = to_a[i] + std::sqrt(index_a.nearest_squared(loop[i]));
    to_b[i + 1] = to_b[i] + std::sqrt(index_b.nearest_squared(loop[i]));
  }
  struct Cut {
    double cost;
    std::size_t p, q;
  };
  std::vector<Cut> best_per_start;
  for (std::size_t i = 0; i < n; ++i) {
    Cut best{HUGE_VAL, i, i};
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j + 1 == n) continue;
      const double in_a = to_a[j + 1] - to_a[i], out_a = to_a[n] - to_a[j] + to_a[i + 1];
      const double in_b = to_b[j + 1] - to_b[i], out_b = to_b[n] - to_b[j] + to_b[i + 1];
      const double cost = std::min(in_a + out_b, in_b + out_a);
      if (cost < best.cost) best = {cost, i, j};
    }
    if (best.p != best.q) best_per_start.push_back(best);
  }
  // Stable: equal costs (a symmetric CAD loop has many) keep the loop's
  // order, which std::sort leaves to the standard library (libc++ in the
  // WebAssembly build orders ties otherwise than libstdc++).
  std::stable_sort(best_per_start.begin(), best_per_start.end(),
                   [](const Cut& x, const Cut& y) { return x.cost < y.cost; });
  const auto apart = [n](std::size_t x, std::size_t y) {
    const std::size_t d = x > y ? x - y : y - x;
    return std::min(d, n - d) > n / 16;
  };
  std::vector<std::pair<std::size_t, std::size_t>> cuts;
  for (const Cut& c : best_per_start) {
    if (cuts.size() == kCandidates) break;
    const bool distinct = std::all_of(cuts.begin(), cuts.end(), [&](const auto& k) {
      return apart(c.p, k.first) || apart(c.q, k.second);
    });
    if (distinct) cuts.push_back({c.p, c.q});
  }
  return cuts;
}

std::pair<std::size_t, std::size_t> closest_approach(const std::vector<Point2>& uv,
                                                     const Point2& pinch) {
  const std::size_t n = uv.size();
  std::vector<double> distance(n);
  for (std::size_t i = 0; i < n; ++i) distance[i] = std::sqrt(squared_distance(uv[i], pinch));
  std::pair<std::size_t, std::size_t> best{0, 0};
  double best_length = HUGE_VAL;
  for (std::size_t i = 0; i < n; ++i) {
    const double ix = uv[i][0] - pinch[0], iy = uv[i][1] - pinch[1], di = distance[i];
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j + 1 == n) continue;
      const double jx = uv[j][0] - pinch[0], jy = uv[j][1] - pinch[1], dj = distance[j];
      if (di + dj >= best_length || (ix * jx + iy * jy > 0 && di > 0 && dj > 0)) continue;
      best_length = di + dj, best = {i, j};
    }
  }
  return best;
}

std::uint32_t axis_grouping(const std::vector<Point2>& c) {
  Point2 dir{1, 0};
  double widest = -1;
  for (std::size_t i = 0; i < c.size(); ++i) {
    for (std::size_t j = i + 1; j < c.size(); ++j) {
      const double d = plane_length(c[j][0] - c[i][0], c[j][1] - c[i][1]);
      if (d > widest) widest = d, dir = {c[j][0] - c[i][0], c[j][1] - c[i][1]};
    }
  }
  const auto along = [&](const Point2& q) { return q[0] * dir[0] + q[1] * dir[1]; };
  std::vector<std::size_t> order(c.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),  // stable, as above
                   [&](std::size_t x, std::size_t y) { return along(c[x]) < along(c[y]); });
  std::size_t cut = 1;
  double gap = -1;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const double g = along(c[order[k]]) - along(c[order[k - 1]]);
    if (g > gap) gap = g, cut = k;
  }
  std::uint32_t mask = 0;
  for (std::size_t k = cut; k < order.size(); ++k) mask |= 1u << order[k];
  return mask;
}

}  // namespace ergc::decoder
