#include "erg/levels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace ergc::erg {

std::vector<double> uniform_levels(double hmin, double hmax, int count) {
  std::vector<double> levels;
  levels.reserve(static_cast<std::size_t>(std::max(count, 0)));
  const double step = (hmax - hmin) / count;
  for (int k = 0; k < count; ++k) levels.push_back(hmin + (k + 0.5) * step);
  return levels;
}

// One pass over the vertices with a binary search each: no sort of all heights.
std::vector<double> place_levels(std::vector<double> levels, const std::vector<double>& heights,
                                 const std::vector<char>& referenced, double hmin, double hmax,
                                 int* nudged) {
  std::vector<double> usable;
  for (double level : levels) {
    if (level > hmin && level < hmax) usable.push_back(level);  // drops NaN too
  }
  std::sort(usable.begin(), usable.end());
  usable.erase(std::unique(usable.begin(), usable.end()), usable.end());
  const std::size_t n = usable.size();
  std::vector<double> below(n, -HUGE_VAL), above(n, HUGE_VAL);
  for (std::size_t v = 0; v < heights.size(); ++v) {
    if (!referenced[v]) continue;
    const double h = heights[v];
    // Levels k with usable[k] >= h start at i: h is a candidate "below" for
    // those and "above" for the level just under it.
    const std::size_t i = static_cast<std::size_t>(
        std::lower_bound(usable.begin(), usable.end(), h) - usable.begin());
    if (i < n) below[i] = std::max(below[i], h);
    if (i > 0) above[i - 1] = std::min(above[i - 1], h);
  }
  // below[k] only saw heights between usable[k-1] and usable[k]; carry the
  // maximum upwards (and the minimum downwards) across empty slabs.
  for (std::size_t k = 1; k < n; ++k) below[k] = std::max(below[k], below[k - 1]);
  for (std::size_t k = n; k-- > 1;) above[k - 1] = std::min(above[k - 1], above[k]);
  const double epsilon = 1e-9 * (hmax - hmin);
  int moved = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (usable[k] - below[k] <= epsilon || above[k] - usable[k] <= epsilon) {
      usable[k] = 0.5 * (below[k] + above[k]);
      ++moved;
    }
  }
  std::sort(usable.begin(), usable.end());
  usable.erase(std::unique(usable.begin(), usable.end()), usable.end());
  if (nudged) *nudged += moved;
  return usable;
}

bool split_level(std::vector<double>& region_heights, double& level) {
  std::sort(region_heights.begin(), region_heights.end());
  const std::size_t n = region_heights.size(), mid = n / 2;
  for (std::size_t offset = 0; offset < n; ++offset) {
    for (std::size_t i : {mid + offset, mid - offset}) {
      if (i >= 1 && i < n && region_heights[i - 1] < region_heights[i]) {
        level = 0.5 * (region_heights[i - 1] + region_heights[i]);
        return true;
      }
    }
  }
  return false;
}

Expected<InitialLevels> initial_levels(const GraphSettings& settings,
                                       const VertexHeights& heights) {
  const double hmin = heights.min, hmax = heights.max;
  InitialLevels levels;
  std::vector<double> requested = settings.levels;
  if (requested.empty()) {
    if (settings.slices < 1) return usage_error("the number of slices must be at least 1");
    requested = uniform_levels(hmin, hmax, settings.slices);
  }
  levels.requested = static_cast<int>(requested.size());
  levels.heights = place_levels(std::move(requested), heights.heights, heights.referenced, hmin,
                                hmax, &levels.nudged);
  if (!(hmax > hmin)) {
    return topology_error("the mesh is flat: every vertex lies at height " + std::to_string(hmin) +
                          " along the direction; choose another direction");
  }
  if (levels.heights.empty() && settings.levels.empty()) {
    // Uniform levels always lie inside the range unless the heights span so
    // few representable values that every level rounds onto a vertex height.
    char text[200];
    std::snprintf(text, sizeof text,
                  "the mesh is flat along the direction to within the precision of its "
                  "heights (they span only %.3g, at %.6g); choose another direction",
                  hmax - hmin, hmin);
    return topology_error(text);
  }
  if (levels.heights.empty()) {
    return usage_error("no level lies strictly inside the height range [" + std::to_string(hmin) +
                       ", " + std::to_string(hmax) + "]");
  }
  return levels;
}

}  // namespace ergc::erg
