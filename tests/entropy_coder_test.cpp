// The .erg container's range coder and its binarizations
// (container/entropy_coder.h): exact round trips, compression of skewed
// data, trimmed stream ends, and overrun detection on short input.
#include "container/entropy_coder.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

namespace ergc::container {
namespace {

TEST(EntropyCoder, RoundTripsSignedIntegersInEveryBucket) {
  RangeEncoder rc;
  IntegerModel model;
  std::mt19937 random(7);
  std::vector<std::int64_t> values;
  for (int i = 0; i < 5000; ++i) {
    const int bits = static_cast<int>(random() % 29);
    std::int64_t v = static_cast<std::int64_t>(random() & ((1u << bits) - 1));
    if (random() & 1) v = -v;
    values.push_back(v);
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    model.encode(rc, values[i], i ? IntegerModel::bucket_after(values[i - 1]) : 0);
  }
  const std::string bytes = rc.finish();
  RangeDecoder dec(bytes);
  IntegerModel model2;
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::int64_t v = 0;
    ASSERT_TRUE(model2.decode(dec, &v, i ? IntegerModel::bucket_after(values[i - 1]) : 0));
    ASSERT_EQ(v, values[i]) << i;
  }
  EXPECT_FALSE(dec.overrun());
}

TEST(EntropyCoder, RoundTripsUnsignedIntegersUpToTheLargestLength) {
  RangeEncoder rc;
  IntegerModel model;
  std::vector<std::uint64_t> values = {0, 1, 2, 3, 255, 256, (1u << 29) - 1, (1u << 29)};
  for (std::uint64_t v : values) model.encode_unsigned(rc, v, 3);
  const std::string bytes = rc.finish();
  RangeDecoder dec(bytes);
  IntegerModel model2;
  for (std::uint64_t expected : values) {
    std::uint64_t v = 0;
    ASSERT_TRUE(model2.decode_unsigned(dec, &v, 3));
    EXPECT_EQ(v, expected);
  }
  EXPECT_FALSE(dec.overrun());
}

TEST(EntropyCoder, BucketAfterIsTheBitLengthCapped) {
  EXPECT_EQ(IntegerModel::bucket_after(0), 0);
  EXPECT_EQ(IntegerModel::bucket_after(1), 1);
  EXPECT_EQ(IntegerModel::bucket_after(-1), 1);
  EXPECT_EQ(IntegerModel::bucket_after(5), 3);
  EXPECT_EQ(IntegerModel::bucket_after(-64), 7);
  EXPECT_EQ(IntegerModel::bucket_after(std::int64_t{1} << 40), IntegerModel::kBuckets - 1);
  EXPECT_EQ(IntegerModel::bucket_after(std::numeric_limits<std::int64_t>::min()),
            IntegerModel::kBuckets - 1);
}

TEST(EntropyCoder, SkewedDataCompresses) {
  RangeEncoder rc;
  IntegerModel model;
  for (int i = 0; i < 10000; ++i) model.encode(rc, i % 17 == 0 ? 1 : 0);
  EXPECT_LT(rc.finish().size(), 550u);  // entropy ~0.33 bits per value, not 1+
}

TEST(EntropyCoder, BitTreesAndDirectBitsRoundTrip) {
  RangeEncoder rc;
  std::array<Probability, 8> tree8{};
  std::array<Probability, 4> tree4{};
  tree8.fill(kProbabilityHalf);
  tree4.fill(kProbabilityHalf);
  std::mt19937 random(3);
  std::vector<unsigned> values;
  for (int i = 0; i < 3000; ++i) values.push_back(static_cast<unsigned>(random()));
  for (unsigned v : values) {
    encode_bit_tree(rc, tree8, v & 7u);
    encode_bit_tree(rc, tree4, (v >> 3) & 3u);
    rc.encode_direct(v >> 8, 13);
  }
  const std::string bytes = rc.finish();
  RangeDecoder dec(bytes);
  tree8.fill(kProbabilityHalf);
  tree4.fill(kProbabilityHalf);
  for (unsigned v : values) {
    ASSERT_EQ(decode_bit_tree(dec, tree8), v & 7u);
    ASSERT_EQ(decode_bit_tree(dec, tree4), (v >> 3) & 3u);
    ASSERT_EQ(dec.decode_direct(13), (v >> 8) & 0x1fffu);
  }
  EXPECT_FALSE(dec.overrun());
}

// A bit tree adapts: a symbol that always repeats costs almost nothing.
TEST(EntropyCoder, BitTreeOfARepeatedSymbolCostsLittle) {
  RangeEncoder rc;
  std::array<Probability, 8> tree{};
  tree.fill(kProbabilityHalf);
  for (int i = 0; i < 8000; ++i) encode_bit_tree(rc, tree, 5);
  EXPECT_LT(rc.finish().size(), 100u);  // not 3000 bytes of 3 bits each
}

// Version 2 streams end on the value with the most trailing zero bits and
// drop up to four trailing zero bytes; the decoder reads them back as zeros,
// and no further.
TEST(EntropyCoder, TrimmedStreamsDecodeAndStillDetectOverruns) {
  bool any_trimmed = false;
  for (int length : {1, 2, 3, 7, 50}) {
    RangeEncoder rc;
    IntegerModel model;
    for (int i = 0; i < length; ++i) model.encode(rc, (i * 37) % 11 - 5);
    const std::string bytes = rc.finish();
    RangeDecoder dec(bytes, StreamEnd::kTrimmed);
    IntegerModel model2;
    for (int i = 0; i < length; ++i) {
      std::int64_t v = 0;
      ASSERT_TRUE(model2.decode(dec, &v));
      EXPECT_EQ(v, (i * 37) % 11 - 5);
    }
    EXPECT_FALSE(dec.overrun());
    // A stream read as complete (version 1) may not lack those bytes.
    RangeDecoder strict(bytes, StreamEnd::kComplete);
    IntegerModel model3;
    std::int64_t v = 0;
    for (int i = 0; i < length; ++i) model3.decode(strict, &v);
    const bool trimmed = dec.position() > bytes.size();
    EXPECT_LE(dec.position(), bytes.size() + kTrimmedZeroBytes);
    EXPECT_EQ(strict.overrun(), trimmed);
    any_trimmed = any_trimmed || trimmed;
  }
  EXPECT_TRUE(any_trimmed);
}

// Whatever the bytes, decoding past them is reported, never read.
TEST(EntropyCoder, ShortInputOverrunsAndDecodingStaysBounded) {
  for (StreamEnd end : {StreamEnd::kComplete, StreamEnd::kTrimmed}) {
    RangeDecoder empty(std::string_view(), end);
    EXPECT_EQ(empty.overrun(), end == StreamEnd::kComplete);
    IntegerModel model;
    std::int64_t v = 0;
    for (int i = 0; i < 10000 && !empty.overrun(); ++i) model.decode(empty, &v);
    EXPECT_TRUE(empty.overrun());
    EXPECT_LE(empty.position(), kTrimmedZeroBytes);
  }
  // A truncated stream: decode reports failure once the bytes run out.
  RangeEncoder rc;
  IntegerModel model;
  for (int i = 0; i < 400; ++i) model.encode(rc, i * 1000 - 7);
  const std::string bytes = rc.finish();
  RangeDecoder cut(std::string_view(bytes).substr(0, bytes.size() / 2), StreamEnd::kComplete);
  IntegerModel model2;
  bool failed = false;
  for (int i = 0; i < 400 && !failed; ++i) {
    std::int64_t v = 0;
    failed = !model2.decode(cut, &v);
  }
  EXPECT_TRUE(failed);
  EXPECT_TRUE(cut.overrun());
}

}  // namespace
}  // namespace ergc::container
