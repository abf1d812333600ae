// Tiling between two parallel contours (paper section 6; DESIGN
// "Reconstruction"): the band of triangles that joins two closed vertex rings.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "ergc/mesh.h"

namespace ergc::decoder {

//! The criterion the dynamic program minimises. Area is the default; the
//! others give different tilings for the decoder to fall back on when the
//! default one folds through itself or a neighbour.
enum class BandCriterion {
  kArea,       //!< total triangle area, spanning-edge length breaking ties
  kLength,     //!< total length of the spanning edges
  kParameter,  //!< mismatch of the two rings' arc-length parameters along each spanning edge
};

//! Appends to `out` the triangles of a band joining ring `a` to ring `b`
//! (vertex indices into `positions`, each ring at least 3 distinct vertices,
//! both running in the same rotational sense). The band lies on the left of
//! `a` and on the right of `b`: its triangles use a's edges as given and b's
//! reversed, so it glues consistently to patches on the other sides.
//!
//! The starting points are aligned first (b's vertex nearest a[0] is paired
//! with it); then the optimal tiling for that pairing is found by dynamic
//! programming over the m x n grid of the toroidal graph (Fuchs, Kedem and
//! Uselton 1977, with the pairing of the first vertices fixed), minimizing the
//! total area of the triangles (their criterion; the total length of the
//! spanning edges twists the band when one ring is a shrunken copy of the
//! other close below it, e.g. near an apex), or `criterion`. O(m n) time,
//! m + n triangles; every spanning edge joins a distinct vertex pair, so the
//! band is a manifold annulus. With `geometry` (which must fit a and b) the
//! lengths and areas are read from it rather than computed: the same band.
class BandGeometry;
void tile_band(const std::vector<Vec3>& positions, std::span<const VertexIndex> a,
               std::span<const VertexIndex> b, std::vector<Triangle>& out,
               BandCriterion criterion = BandCriterion::kArea,
               const BandGeometry* geometry = nullptr);

//! What tile_band's program computes of two rings' geometry: per pair of a
//! point of `a` and a point of `b`, the spanning edge's length and the areas
//! of the two triangles that add it. Found once, it serves every tiling of
//! the same rings from another alignment or by another criterion (a band
//! that crosses is retiled up to a dozen ways), with the same values.
class BandGeometry {
 public:
  //! Rings as tile_band takes them; `positions` must outlive this object.
  BandGeometry(const std::vector<Vec3>& positions, std::span<const VertexIndex> a,
               std::span<const VertexIndex> b);
  //! Whether tile_band may read this for rings `a` (a rotation of the `a`
  //! given) and `b` (the same `b`).
  bool fits(std::span<const VertexIndex> a, std::span<const VertexIndex> b) const;

 private:
  friend void tile_band(const std::vector<Vec3>&, std::span<const VertexIndex>,
                        std::span<const VertexIndex>, std::vector<Triangle>&, BandCriterion,
                        const BandGeometry*);
  std::vector<VertexIndex> a_, b_;
  //! Per pair (x of a, y of b), at x * b.size() + y: |a_x b_y|, the area of
  //! (a_x, a_x-1, b_y) and of (a_x, b_y-1, b_y), indices modulo the sizes.
  std::vector<double> length_, area_a_, area_b_;
};

//! A ring with its thin fingers closed: `ring` is what is left of the
//! ring, `ladder` the triangles across the fingers (on the ring's own points,
//! using its edges as given).
struct ZippedRing {
  std::vector<VertexIndex> ring;
  std::vector<Triangle> ladder;
};

//! Closes every thin finger of `ring`: a stretch that runs out and comes
//! back within `width` of itself, at least four widths long end to end, its
//! tip where the ring turns back. A band could only fan the finger's second
//! side to one point of the other ring, across the first; a ladder of
//! triangles between its two sides closes it instead. Nullopt when the ring
//! has no such finger or closing them would leave fewer than 3 points.
std::optional<ZippedRing> zip_fingers(const std::vector<Vec3>& positions,
                                      std::span<const VertexIndex> ring, double width);

}  // namespace ergc::decoder
