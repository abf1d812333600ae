// Merging vertices that sit at exactly the same position, for formats that
// store every triangle with its own corners (STL) or split vertices by
// attribute (glTF).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ergc/mesh.h"

namespace ergc::formats {

//! Assigns one index per distinct position, comparing the three coordinates
//! bit for bit (so 0.0 and -0.0 differ, as they do in the file). Positions must
//! be finite. Amortised O(1) per vertex: an open-addressing hash table.
class VertexWelder {
 public:
  //! `expected_vertices` sizes the table; it grows when exceeded.
  explicit VertexWelder(std::size_t expected_vertices = 0);

  //! Makes room for `vertices` distinct positions without rehashing.
  void reserve(std::size_t vertices);

  //! The index of `p` in positions(), adding it when new.
  VertexIndex add(const Vec3& p);

  //! Distinct positions in order of first appearance.
  std::vector<Vec3>& positions() { return positions_; }
  //! How many add() calls found an existing position.
  std::size_t welded() const { return welded_; }

 private:
  void rehash(std::size_t slot_count);

  std::vector<Vec3> positions_;
  // kEmpty, or (upper 32 bits of the hash << 32) | index into positions_: the
  // stored hash bits spare most probes a random read of positions_.
  std::vector<std::uint64_t> slots_;
  std::size_t mask_ = 0;
  std::size_t welded_ = 0;
};

}  // namespace ergc::formats
