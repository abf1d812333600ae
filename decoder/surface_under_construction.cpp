#include "decoder/surface_under_construction.h"

#include <algorithm>
#include <cassert>
#include <utility>

#include "decoder/untangle.h"

namespace ergc::decoder {

VertexIndex SurfaceUnderConstruction::add_vertex(const Vec3& position, bool movable, bool hub) {
  mesh_.positions.push_back(position);
  movable_.push_back(movable ? 1 : 0);
  hub_.push_back(hub ? 1 : 0);
  return static_cast<VertexIndex>(mesh_.positions.size() - 1);
}

void SurfaceUnderConstruction::rollback(VertexIndex vertex_count) {
  assert(vertex_count >= used_vertices_ && "a committed triangle uses a rolled back vertex");
  mesh_.positions.resize(vertex_count);
  movable_.resize(vertex_count);
  hub_.resize(vertex_count);
}

void SurfaceUnderConstruction::commit(std::span<const Triangle> triangles, bool checked) {
  const std::size_t first = mesh_.triangles.size();
  pieces_.push_back({first, triangles.size(), bounding_box(mesh_.positions, triangles), checked});
  mesh_.triangles.insert(mesh_.triangles.end(), triangles.begin(), triangles.end());
  for (const Triangle& t : triangles) {
    for (int i = 0; i < 3; ++i) {
      edges_.insert(edge_key(t[i], t[(i + 1) % 3]));
      used_vertices_ = std::max(used_vertices_, t[i] + 1);
    }
  }
}

bool SurfaceUnderConstruction::has_edge(VertexIndex a, VertexIndex b) const {
  return edges_.count(edge_key(a, b)) != 0;
}

std::vector<Triangle> SurfaceUnderConstruction::triangles_near(const BoundingBox& box) const {
  std::vector<Triangle> near;
  const std::span<const Triangle> all(mesh_.triangles);
  // Pieces are skipped by their boxes first.
  for (const Piece& piece : pieces_) {
    if (!piece.box.overlaps(box)) continue;
    for (std::size_t t = piece.first; t < piece.first + piece.count; ++t) {
      if (bounding_box(mesh_.positions, all.subspan(t, 1)).overlaps(box)) near.push_back(all[t]);
    }
  }
  return near;
}

BuiltSurface SurfaceUnderConstruction::finish() && {
  BuiltSurface built;
  built.unchecked.assign(mesh_.triangles.size(), false);
  for (const Piece& piece : pieces_) {
    if (piece.checked) continue;
    std::fill_n(built.unchecked.begin() + static_cast<std::ptrdiff_t>(piece.first), piece.count,
                true);
  }
  built.mesh = std::move(mesh_);
  built.movable = std::move(movable_);
  built.hub = std::move(hub_);
  *this = SurfaceUnderConstruction();
  return built;
}

}  // namespace ergc::decoder
