#include "formats/vertex_welding.h"

#include <algorithm>
#include <bit>
#include <limits>

#include "core/huge_pages.h"

namespace ergc::formats {
namespace {

constexpr std::uint64_t kEmpty = std::numeric_limits<std::uint64_t>::max();

std::uint64_t hash_position(const Vec3& p) {
  // A multiply-xorshift mix of the coordinates' bits.
  std::uint64_t h = std::bit_cast<std::uint64_t>(p.x) * 0x9E3779B97F4A7C15ULL;
  h ^= std::bit_cast<std::uint64_t>(p.y) + 0x632BE59BD9B4E019ULL + (h << 6) + (h >> 2);
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= std::bit_cast<std::uint64_t>(p.z) + 0x94D049BB133111EBULL + (h << 6) + (h >> 2);
  h ^= h >> 31;
  h *= 0x94D049BB133111EBULL;
  h ^= h >> 29;
  return h;
}

bool same_bits(const Vec3& a, const Vec3& b) {
  return std::bit_cast<std::uint64_t>(a.x) == std::bit_cast<std::uint64_t>(b.x) &&
         std::bit_cast<std::uint64_t>(a.y) == std::bit_cast<std::uint64_t>(b.y) &&
         std::bit_cast<std::uint64_t>(a.z) == std::bit_cast<std::uint64_t>(b.z);
}

}  // namespace

VertexWelder::VertexWelder(std::size_t expected_vertices) {
  reserve_huge(positions_, expected_vertices);
  rehash(std::bit_ceil(std::max<std::size_t>(16, expected_vertices * 2)));
}

void VertexWelder::rehash(std::size_t slot_count) {
  slots_ = {};
  reserve_huge(slots_, slot_count);
  slots_.assign(slot_count, kEmpty);
  mask_ = slot_count - 1;
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    const std::uint64_t h = hash_position(positions_[i]);
    std::size_t slot = h & mask_;
    while (slots_[slot] != kEmpty) slot = (slot + 1) & mask_;
    slots_[slot] = (h & 0xffffffff00000000ULL) | i;
  }
}

void VertexWelder::reserve(std::size_t vertices) {
  reserve_huge(positions_, vertices);
  if (vertices * 2 > slots_.size()) rehash(std::bit_ceil(vertices * 2));
}

VertexIndex VertexWelder::add(const Vec3& p) {
  const std::uint64_t h = hash_position(p);
  const std::uint64_t tag = h & 0xffffffff00000000ULL;
  std::size_t slot = h & mask_;
  for (;;) {
    const std::uint64_t entry = slots_[slot];
    if (entry == kEmpty) break;
    if ((entry & 0xffffffff00000000ULL) == tag) {
      const auto index = static_cast<VertexIndex>(entry);
      if (same_bits(positions_[index], p)) {
        ++welded_;
        return index;
      }
    }
    slot = (slot + 1) & mask_;
  }
  const auto index = static_cast<VertexIndex>(positions_.size());
  positions_.push_back(p);
  slots_[slot] = tag | index;
  if (positions_.size() * 2 > slots_.size()) rehash(slots_.size() * 2);
  return index;
}

}  // namespace ergc::formats
