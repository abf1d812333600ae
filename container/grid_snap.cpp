#include "container/grid_snap.h"

#include <cmath>

namespace ergc::container {

double level_step(const QuantizationGrid& grid) {
  return (grid.h_max - grid.h_min) / static_cast<double>(1 << kLevelBits);
}

std::vector<std::int64_t> quantized_levels(const std::vector<double>& levels,
                                           const QuantizationGrid& grid) {
  std::vector<std::int64_t> q;
  const double lstep = level_step(grid);
  if (!(lstep > 0)) return {};
  for (double h : levels) {
    const double t = std::nearbyint((h - grid.h_min) / lstep);
    if (!(t >= 0) || t > static_cast<double>(kTopLevel)) return {};
    const auto v = static_cast<std::int64_t>(t);
    if (!q.empty() && v <= q.back()) return {};
    q.push_back(v);
  }
  return q;
}

Sketch snap_to_grid(const Sketch& sketch, const QuantizationGrid& grid,
                    const std::vector<std::int64_t>& levels_on_grid,
                    std::vector<point_prediction::QuantizedContour>* quantized) {
  Sketch out = sketch;
  for (std::size_t i = 0; i < levels_on_grid.size(); ++i) {
    out.levels[i] = grid.h_min + static_cast<double>(levels_on_grid[i]) * level_step(grid);
  }
  quantized->clear();
  for (SketchContour& c : out.contours) {
    point_prediction::QuantizedContour q;
    q.level = c.level;
    for (auto& p : c.points) {
      const std::int64_t x = grid.quantize(p[0], grid.u_min);
      const std::int64_t y = grid.quantize(p[1], grid.v_min);
      q.xy.push_back(static_cast<std::int32_t>(x));
      q.xy.push_back(static_cast<std::int32_t>(y));
      p = {grid.dequantize(x, grid.u_min), grid.dequantize(y, grid.v_min)};
    }
    quantized->push_back(std::move(q));
  }
  for (SketchNode& n : out.nodes) {
    n.representative = {
        grid.dequantize(grid.quantize(n.representative.x, grid.box_min.x), grid.box_min.x),
        grid.dequantize(grid.quantize(n.representative.y, grid.box_min.y), grid.box_min.y),
        grid.dequantize(grid.quantize(n.representative.z, grid.box_min.z), grid.box_min.z)};
  }
  return out;
}

}  // namespace ergc::container
