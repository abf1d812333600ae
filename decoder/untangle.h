// The last step of blending (DESIGN "Reconstruction"): local edits that take
// out the crossings no patch choice and no smoothing avoided. A patch whose
// triangles have only contour corners cannot be smoothed apart; flipping or
// splitting the edges between those corners can, without touching a contour
// or the topology.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_set>
#include <utility>
#include <vector>

#include "ergc/mesh.h"

namespace ergc::decoder {

//! The key of the undirected edge a-b, as `held` below holds them.
inline std::uint64_t edge_key(VertexIndex a, VertexIndex b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

struct UntangleStats {
  std::size_t flips = 0;   //!< edges turned to the other diagonal of their quad
  std::size_t splits = 0;  //!< edges split at a new free vertex
  std::size_t moves = 0;   //!< free vertices moved to (toward) their neighbours' mean
  std::size_t crossing_before = 0, crossing_after = 0;  //!< crossing triangles in the mesh
};

//! Removes crossings of the closed, consistently oriented `mesh` (the rules
//! of decoder/patch_crossing.h) by edits that keep it closed, manifold and
//! oriented, with the same Euler characteristic: moving a vertex whose
//! `movable` entry is non-zero to (or halfway to) its neighbours' mean,
//! flipping an edge, splitting one at a new vertex. Each edit is kept only
//! when fewer triangles near it cross afterwards (the halves of a split
//! triangle counting half); a flip also only when it does not turn the
//! surface over. Edges whose edge_key is in `held` are never
//! flipped or split, so contours stay edges. Split vertices are appended to
//! `mesh` and `movable` (as movable). Only pairs with a triangle whose
//! `may_cross` entry is true (one per triangle) are searched at first: the
//! caller knows that the others do not cross. The crossing triangles are
//! grouped into tangles (crossing one another or sharing a corner), which
//! are untangled one by one, fewest triangles first, in rounds of edits; a
//! tangle's edits are kept only when they take out all of its crossings and
//! leave no new one near it, else it stays as it came (the original crossed
//! itself there, say). At most `budget` edits are tried. A tangle that holds one of the
//! `unavoidable` points (where contours cross, so every surface through
//! them crosses itself) is left as it came without trying any: it could
//! only spend the budget that tangles after it need. `all_or_nothing`: the
//! caller only asks whether every crossing can go (a candidate patch), so
//! the first tangle left as it came ends the run. (Giving a tangle up after
//! rounds that take none of its crossings out saves more, 18–21 % of bull's
//! decode, but gave up tangles that later rounds undo: bull at 32 slices
//! then kept a crossing.)
//! `count_after`: find crossing_after (a sweep of the whole mesh); without
//! it, it is left at crossing_before.
UntangleStats untangle_crossings(Mesh& mesh, std::vector<std::uint8_t>& movable,
                                 const std::unordered_set<std::uint64_t>& held,
                                 const std::vector<bool>& may_cross, std::size_t budget,
                                 std::span<const Vec3> unavoidable = {},
                                 bool all_or_nothing = false, bool count_after = true);

}  // namespace ergc::decoder
