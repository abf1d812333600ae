#include "decoder/box_index.h"

#include <algorithm>
#include <cmath>

namespace ergc::decoder {
namespace {

// A box over more cells than this is kept loose rather than in each.
constexpr std::uint64_t kMaxCellsPerBox = 64;
// Cells per axis at most, so a key packs three coordinates in 21 bits each.
constexpr std::int64_t kMaxCellsPerAxis = 1 << 20;

}  // namespace

std::uint64_t BoxIndex::Range::cells() const {
  std::uint64_t n = 1;
  for (int a = 0; a < 3; ++a) n *= static_cast<std::uint64_t>(hi[a] - lo[a] + 1);
  return n;
}

std::uint64_t BoxIndex::key(std::int64_t x, std::int64_t y, std::int64_t z) {
  return static_cast<std::uint64_t>(x) << 42 | static_cast<std::uint64_t>(y) << 21 |
         static_cast<std::uint64_t>(z);
}

BoxIndex::Range BoxIndex::cells_of(const BoundingBox& box) const {
  Range r{};
  for (int a = 0; a < 3; ++a) {
    const auto at = [&](double x) {
      const double c = std::floor((x - origin_[a]) / cell_);
      return static_cast<std::int64_t>(std::clamp(c, 0.0, static_cast<double>(last_)));
    };
    r.lo[a] = at(box.min[a]);
    r.hi[a] = at(box.max[a]);
  }
  return r;
}

void BoxIndex::build(const std::vector<BoundingBox>& boxes) {
  BoundingBox all;
  double sides = 0;
  for (const BoundingBox& b : boxes) {
    all.cover(b);
    sides += std::max({b.max.x - b.min.x, b.max.y - b.min.y, b.max.z - b.min.z});
  }
  built_ = boxes.size();
  is_loose_.assign(boxes.size(), false);
  if (boxes.empty()) return;
  origin_ = all.min;
  const double largest =
      std::max({all.max.x - all.min.x, all.max.y - all.min.y, all.max.z - all.min.z});
  cell_ = std::max({sides / static_cast<double>(boxes.size()),
                    largest / static_cast<double>(kMaxCellsPerAxis - 1), 1e-300});
  last_ = std::min<std::int64_t>(kMaxCellsPerAxis - 1,
                                 static_cast<std::int64_t>(std::ceil(largest / cell_)));
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Range r = cells_of(boxes[i]);
    if (r.cells() > kMaxCellsPerBox) {
      changed(i);
      continue;
    }
    for (std::int64_t x = r.lo[0]; x <= r.hi[0]; ++x)
      for (std::int64_t y = r.lo[1]; y <= r.hi[1]; ++y)
        for (std::int64_t z = r.lo[2]; z <= r.hi[2]; ++z)
          cells_[key(x, y, z)].push_back(static_cast<std::uint32_t>(i));
  }
}

void BoxIndex::changed(std::size_t i) {
  if (i >= is_loose_.size()) is_loose_.resize(i + 1, false);
  if (is_loose_[i]) return;
  is_loose_[i] = true;
  loose_.push_back(static_cast<std::uint32_t>(i));
}

std::vector<std::size_t> BoxIndex::meeting(const BoundingBox& query,
                                           const std::vector<BoundingBox>& boxes) const {
  std::vector<std::size_t> out;
  const Range r = cells_of(query);
  if (r.cells() > built_) {
    // A query over more cells than there are boxes: testing each is cheaper.
    for (std::size_t i = 0; i < boxes.size(); ++i)
      if (boxes[i].overlaps(query)) out.push_back(i);
    return out;
  }
  for (std::int64_t x = r.lo[0]; x <= r.hi[0]; ++x)
    for (std::int64_t y = r.lo[1]; y <= r.hi[1]; ++y)
      for (std::int64_t z = r.lo[2]; z <= r.hi[2]; ++z) {
        const auto it = cells_.find(key(x, y, z));
        if (it != cells_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
      }
  out.insert(out.end(), loose_.begin(), loose_.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  // Entries of boxes that changed since, or of indices dropped, are stale.
  out.erase(
      std::remove_if(out.begin(), out.end(),
                     [&](std::size_t i) { return i >= boxes.size() || !boxes[i].overlaps(query); }),
      out.end());
  return out;
}

}  // namespace ergc::decoder
