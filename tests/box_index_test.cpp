// The grid of boxes untangling asks which triangles meet (decoder/box_index.h).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "decoder/box_index.h"

namespace ergc {
namespace {

// The index answers as testing every box would, after boxes move, are
// added and are dropped, for small and huge queries, with a few boxes too
// big for its grid.
TEST(BoxIndex, MeetsWhatTestingEveryBoxMeets) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> at(0, 10), size(0, 0.5);
  const auto random_box = [&](double scale) {
    const Vec3 lo{at(random), at(random), at(random)};
    return BoundingBox{lo, lo + Vec3{size(random), size(random), size(random)} * scale};
  };
  std::vector<BoundingBox> boxes;
  for (int i = 0; i < 2000; ++i) boxes.push_back(random_box(i % 100 == 0 ? 20 : 1));
  decoder::BoxIndex index;
  index.build(boxes);
  const auto expect_exact = [&] {
    for (int q = 0; q < 200; ++q) {
      const BoundingBox query = random_box(q % 50 == 0 ? 40 : 2);
      std::vector<std::size_t> all;
      for (std::size_t i = 0; i < boxes.size(); ++i)
        if (boxes[i].overlaps(query)) all.push_back(i);
      ASSERT_EQ(index.meeting(query, boxes), all);
    }
  };
  expect_exact();
  for (std::size_t i = 0; i < boxes.size(); i += 7) {
    boxes[i] = random_box(1);
    index.changed(i);
  }
  for (int i = 0; i < 50; ++i) {
    boxes.push_back(random_box(1));
    index.changed(boxes.size() - 1);
  }
  expect_exact();
  boxes.resize(1500);
  expect_exact();
}

}  // namespace
}  // namespace ergc
