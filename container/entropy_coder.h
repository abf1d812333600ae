// The adaptive binary range coder of the .erg container (docs/FORMAT.md,
// "Entropy coding"): LZMA's coder (11-bit probabilities, shift 5) and an
// adaptive Exp-Golomb binarization of signed integers with context buckets.
// The decoder is safe for untrusted input: reading past the end yields zero
// bytes and, beyond the bytes a trimmed stream may omit, sets overrun(),
// which callers turn into an error.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace ergc::container {

using Probability = std::uint16_t;
inline constexpr Probability kProbabilityHalf = 1024;

//! How a stream ends. Format version 1's streams hold every byte the coder
//! flushed; version 2's encoder ends on the value with the most trailing
//! zero bits and drops up to kTrimmedZeroBytes trailing zero bytes, which
//! the decoder reads back as zeros (a few bytes a stream, for sketches of a
//! few hundred bytes).
enum class StreamEnd { kComplete, kTrimmed };
inline constexpr std::size_t kTrimmedZeroBytes = 4;

class RangeEncoder {
 public:
  void encode_bit(Probability& p, int bit);
  //! `count` raw bits of `value`, most significant first, each with probability 1/2.
  void encode_direct(std::uint32_t value, int count);
  //! Flushes the coder, trimmed (StreamEnd::kTrimmed); the encoder must not
  //! be used afterwards.
  std::string finish();

 private:
  void shift_low();
  std::uint64_t low_ = 0;
  std::uint32_t range_ = 0xFFFFFFFFu;
  std::uint8_t cache_ = 0;
  std::uint64_t cache_size_ = 1;
  std::string out_;
};

class RangeDecoder {
 public:
  explicit RangeDecoder(std::string_view bytes, StreamEnd end = StreamEnd::kTrimmed);
  int decode_bit(Probability& p);
  std::uint32_t decode_direct(int count);
  //! True once the decoder needed bytes beyond its input (corrupt or truncated).
  bool overrun() const { return overrun_; }
  //! Bytes consumed so far.
  std::size_t position() const { return position_; }

 private:
  std::uint8_t next_byte();
  std::string_view bytes_;
  std::size_t implicit_zeros_ = 0;
  std::size_t position_ = 0;
  std::uint32_t range_ = 0xFFFFFFFFu;
  std::uint32_t code_ = 0;
  bool overrun_ = false;
};

//! Adaptive model of signed integers |v| < 2^kMaxBits: a zero flag, a sign,
//! the bit length in unary, then the mantissa bits, each bit with its own
//! probability, per context bucket (0..kBuckets-1).
class IntegerModel {
 public:
  static constexpr int kBuckets = 8;
  static constexpr int kMaxBits = 30;

  IntegerModel();
  void encode(RangeEncoder& rc, std::int64_t value, int bucket = 0);
  //! Returns false for a stream that cannot come from encode (too long a length).
  bool decode(RangeDecoder& rc, std::int64_t* value, int bucket = 0);
  void encode_unsigned(RangeEncoder& rc, std::uint64_t value, int bucket = 0);
  bool decode_unsigned(RangeDecoder& rc, std::uint64_t* value, int bucket = 0);

  //! The bucket conventionally used for a value following `previous`: its bit length, capped.
  static int bucket_after(std::int64_t previous);

 private:
  void encode_magnitude(RangeEncoder& rc, std::uint64_t magnitude, int bucket);
  bool decode_magnitude(RangeDecoder& rc, std::uint64_t* magnitude, int bucket);
  std::array<Probability, kBuckets> zero_;
  std::array<Probability, kBuckets> sign_;
  std::array<std::array<Probability, kMaxBits + 1>, kBuckets> length_;
  std::array<std::array<Probability, kMaxBits + 1>, kMaxBits + 1> mantissa_;
};

//! A value of log2(N) bits, most significant first, each bit with the
//! adaptive probability of the bits before it (LZMA's bit tree; probs[0] is
//! unused). Suits small symbols with skewed frequencies (node types,
//! predictors), which a binarization by bit length would spread thin.
template <std::size_t N>
void encode_bit_tree(RangeEncoder& rc, std::array<Probability, N>& probs, unsigned value) {
  static_assert(N >= 2 && std::has_single_bit(N));
  constexpr int kBits = std::bit_width(N) - 1;
  unsigned node = 1;
  for (int i = kBits - 1; i >= 0; --i) {
    const int bit = (value >> i) & 1u;
    rc.encode_bit(probs[node], bit);
    node = (node << 1) | static_cast<unsigned>(bit);
  }
}

//! The value encode_bit_tree coded (always < N, for any input).
template <std::size_t N>
unsigned decode_bit_tree(RangeDecoder& rc, std::array<Probability, N>& probs) {
  static_assert(N >= 2 && std::has_single_bit(N));
  constexpr int kBits = std::bit_width(N) - 1;
  unsigned node = 1;
  for (int i = 0; i < kBits; ++i) {
    node = (node << 1) | static_cast<unsigned>(rc.decode_bit(probs[node]));
  }
  return node - (1u << kBits);
}

}  // namespace ergc::container
