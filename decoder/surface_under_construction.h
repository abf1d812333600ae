// The surface the decoder builds piece by piece (DESIGN "Reconstruction"):
// the rings' vertices, then the bands, then one patch per node. A node's
// candidate patches add vertices, are checked against what is committed,
// and are then committed or rolled back.
#pragma once

#include <cstdint>
#include <span>
#include <unordered_set>
#include <vector>

#include "ergc/mesh.h"

namespace ergc::decoder {

//! A finished surface with what blending (decoder/blending.h) needs to know
//! of its vertices and triangles.
struct BuiltSurface {
  Mesh mesh;
  std::vector<std::uint8_t> movable;  //!< per vertex: not a contour's, so blending may move it
  std::vector<std::uint8_t> hub;      //!< per vertex: a hub's, far from where it belongs
  //! Per triangle: its piece was committed without a check that it crosses
  //! nothing built near it.
  std::vector<bool> unchecked;
};

//! Vertices, committed pieces (a band, a node patch) with their bounding
//! boxes, and the undirected edges those pieces use.
class SurfaceUnderConstruction {
 public:
  //! Appends a vertex and returns its index. `movable`: blending may move it
  //! (it is no contour's); `hub`: it starts far from where it belongs and is
  //! smoothed first (decoder/fallback_patches.h).
  VertexIndex add_vertex(const Vec3& position, bool movable, bool hub = false);

  //! Drops the vertices from `vertex_count` on: a candidate patch's, which
  //! no committed triangle may use.
  void rollback(VertexIndex vertex_count);

  VertexIndex vertex_count() const { return static_cast<VertexIndex>(mesh_.positions.size()); }
  const std::vector<Vec3>& positions() const { return mesh_.positions; }
  bool movable(VertexIndex v) const { return movable_[v] != 0; }
  bool hub(VertexIndex v) const { return hub_[v] != 0; }

  //! Appends `triangles` (on existing vertices) as one piece and records
  //! their edges. `checked`: they were found to cross nothing built near them.
  void commit(std::span<const Triangle> triangles, bool checked = false);

  //! The bounding box of the piece committed last (one must have been).
  const BoundingBox& last_piece_box() const { return pieces_.back().box; }
  //! Marks the piece committed last as checked (see commit).
  void mark_last_piece_checked() { pieces_.back().checked = true; }

  //! Whether a committed triangle has the edge a-b, either way round.
  bool has_edge(VertexIndex a, VertexIndex b) const;

  //! The committed triangles whose boxes meet `box`, in the order they were
  //! committed: the surface a new piece there could pass through.
  std::vector<Triangle> triangles_near(const BoundingBox& box) const;

  //! The surface as built, for blending; this object is left empty.
  BuiltSurface finish() &&;

 private:
  struct Piece {
    std::size_t first = 0, count = 0;  //!< its range of mesh_.triangles
    BoundingBox box;
    bool checked = false;
  };

  Mesh mesh_;
  std::vector<std::uint8_t> movable_, hub_;
  std::vector<Piece> pieces_;
  std::unordered_set<std::uint64_t> edges_;  //!< edge_key of every committed edge
  VertexIndex used_vertices_ = 0;            //!< one past the highest committed triangle corner
};

}  // namespace ergc::decoder
