#include "decoder/smoothing.h"

#include <algorithm>

namespace ergc::decoder {

void smooth_free_vertices(Mesh& mesh, const std::vector<std::uint8_t>& movable, int iterations,
                          double lambda, double mu) {
  const std::size_t n = mesh.positions.size();
  if (iterations <= 0 || std::none_of(movable.begin(), movable.end(), [](auto m) { return m; })) {
    return;
  }
  // Neighbours of the movable vertices, as a compressed adjacency list.
  std::vector<std::uint32_t> start(n + 1, 0);
  for (const Triangle& t : mesh.triangles) {
    for (int i = 0; i < 3; ++i) {
      if (movable[t[i]]) start[t[i] + 1] += 2;
    }
  }
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<VertexIndex> neighbours(start[n]);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const Triangle& t : mesh.triangles) {
    for (int i = 0; i < 3; ++i) {
      if (!movable[t[i]]) continue;
      neighbours[fill[t[i]]++] = t[(i + 1) % 3];
      neighbours[fill[t[i]]++] = t[(i + 2) % 3];
    }
  }
  // Each edge is seen twice (once from each of its triangles): the mean is the same.
  std::vector<Vec3> next = mesh.positions;
  const auto pass = [&](double factor) {
    for (std::size_t v = 0; v < n; ++v) {
      if (!movable[v] || start[v] == start[v + 1]) continue;
      Vec3 sum{};
      for (std::uint32_t k = start[v]; k < start[v + 1]; ++k)
        sum = sum + mesh.positions[neighbours[k]];
      const Vec3 mean = sum * (1.0 / static_cast<double>(start[v + 1] - start[v]));
      next[v] = mesh.positions[v] + (mean - mesh.positions[v]) * factor;
    }
    mesh.positions.swap(next);
    for (std::size_t v = 0; v < n; ++v) next[v] = mesh.positions[v];
  };
  for (int it = 0; it < iterations; ++it) {
    pass(lambda);
    if (mu != 0.0) pass(mu);
  }
}

}  // namespace ergc::decoder
