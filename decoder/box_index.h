// Which triangles' boxes meet a query box, without testing every triangle:
// untangling asks this for each triangle it repairs and each tangle it
// counts, while editing only a few of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "ergc/mesh.h"

namespace ergc::decoder {

//! A uniform grid over boxes as they were given to build(), about one mean
//! box side per cell, plus the boxes that changed since (changed()), which
//! are tested one by one: the index stays exact as long as every box whose
//! value changes, or that is added, is reported.
class BoxIndex {
 public:
  void build(const std::vector<BoundingBox>& boxes);
  //! Box `i` changed or was added (i may be past the boxes built on).
  void changed(std::size_t i);
  //! The indices i < boxes.size() whose boxes[i] meets `query`, ascending.
  std::vector<std::size_t> meeting(const BoundingBox& query,
                                   const std::vector<BoundingBox>& boxes) const;

 private:
  struct Range {
    std::int64_t lo[3], hi[3];
    std::uint64_t cells() const;
  };
  Range cells_of(const BoundingBox& box) const;
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z);

  Vec3 origin_;
  double cell_ = 1;
  std::int64_t last_ = 0;  //!< the highest cell coordinate on each axis
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> loose_;  //!< changed, added, or too big for the grid
  std::vector<bool> is_loose_;
  std::size_t built_ = 0;
};

}  // namespace ergc::decoder
