// Choosing a band's tiling (DESIGN "Reconstruction"): the band between two
// rings is tiled the default way (decoder/tiling.h) unless that crosses
// itself or the surface built near it; then by another criterion or
// alignment, or with the rings' thin fingers closed.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "decoder/patch_crossing.h"
#include "decoder/surface_under_construction.h"
#include "ergc/decode.h"
#include "ergc/mesh.h"

namespace ergc::decoder {

//! Other tilings tried for one band, or for all bands of all candidate
//! patches of one node together: where crossings cannot be avoided (an
//! original that crosses itself), trying every one for every candidate
//! would dominate decoding. (32 left fixed_top crossing at 128 slices.)
inline constexpr std::size_t kRetileBudget = 96;

//! Tiles bands between rings of `surface` (vertex index rings, as
//! tile_band takes them) with the crossing tests of decoder/patch_crossing.h.
class BandChoice {
 public:
  //! `up`: the height direction. `contour_crossings`: where contours of
  //! one level cross (decoder/rings.h). Both referenced objects must outlive
  //! this one. `stats` counts retiled_bands and closed_fingers.
  BandChoice(const SurfaceUnderConstruction& surface, const Vec3& up,
             std::span<const Vec3> contour_crossings, DecodeStats& stats);

  //! Grants kRetileBudget other tilings to the bands tiled from now on, until
  //! the next renewal: one arc's band, or all bands of one node's patches.
  void renew_budget() { retile_budget_ = kRetileBudget; }

  //! Appends to `out` the band tile_band builds between rings a and b: the
  //! default tiling unless it crosses itself, `also_around` or the surface
  //! built near it, then the first of the other criteria and alignments
  //! (and last the default with the thin fingers closed, zipped_band) that
  //! does not, while the budget lasts. When none avoids them all (the
  //! surface around crosses this arc where the original crosses itself)
  //! the default stays, unless it crosses itself and another tiling does
  //! not: that crossing is the tiling's own. True when the band appended
  //! crosses none of those.
  bool tile_untangled(const std::vector<VertexIndex>& a, const std::vector<VertexIndex>& b,
                      std::span<const Triangle> also_around, std::vector<Triangle>& out);

  //! The default band between rings a and b after closing the thin fingers
  //! of either (zip_fingers): those narrower than twice the rings' distance
  //! apart (of their median heights), which a band between them can only fan (a rung
  //! also spans the sides' offset along the finger). Nullopt when neither
  //! ring has one, or when a rung is an edge the surface (or `beside`,
  //! built with the band) already has.
  std::optional<std::vector<Triangle>> zipped_band(const std::vector<VertexIndex>& a,
                                                   const std::vector<VertexIndex>& b,
                                                   std::span<const Triangle> beside) const;

  //! How far from every point where contours cross the band's crossings
  //! reach: the largest distance from one of its crossing points to the
  //! nearest of those (0 for a clean band; infinite for one that crosses
  //! when no contours do).
  double reach_of_crossings(const std::vector<Triangle>& band) const;

 private:
  struct Retiled {
    std::vector<Triangle> band;
    bool clean = false;
    bool closed_fingers = false;  //!< the default tiling after zip_fingers
  };
  // The first other tiling that crosses neither itself nor `around`
  // (`prepared` over the same triangles) (clean),
  // else with `self_clean_will_do` the first that does not cross itself.
  std::optional<Retiled> untangled_band(const std::vector<VertexIndex>& a,
                                        const std::vector<VertexIndex>& b,
                                        const std::vector<Triangle>& around,
                                        SurfaceAround& prepared, bool self_clean_will_do);
  double median_height(const std::vector<VertexIndex>& ring) const;

  const SurfaceUnderConstruction& surface_;
  Vec3 up_;
  std::span<const Vec3> contour_crossings_;
  DecodeStats& stats_;
  std::size_t retile_budget_ = 0;  //!< other tilings the current band or node may still try
};

}  // namespace ergc::decoder
