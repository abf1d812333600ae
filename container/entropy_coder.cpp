#include "container/entropy_coder.h"

#include <bit>

namespace ergc::container {
namespace {

constexpr int kProbabilityBits = 11;
constexpr int kMoveBits = 4;
constexpr std::uint32_t kTop = 1u << 24;

}  // namespace

void RangeEncoder::shift_low() {
  if (static_cast<std::uint32_t>(low_) < 0xFF000000u || (low_ >> 32) != 0) {
    const std::uint8_t carry = static_cast<std::uint8_t>(low_ >> 32);
    std::uint8_t temp = cache_;
    do {
      out_.push_back(static_cast<char>(static_cast<std::uint8_t>(temp + carry)));
      temp = 0xFF;
    } while (--cache_size_ != 0);
    cache_ = static_cast<std::uint8_t>(low_ >> 24);
  }
  ++cache_size_;
  low_ = (low_ & 0x00FFFFFFu) << 8;
}

void RangeEncoder::encode_bit(Probability& p, int bit) {
  const std::uint32_t bound = (range_ >> kProbabilityBits) * p;
  if (bit == 0) {
    range_ = bound;
    p = static_cast<Probability>(p + (((1u << kProbabilityBits) - p) >> kMoveBits));
  } else {
    low_ += bound;
    range_ -= bound;
    p = static_cast<Probability>(p - (p >> kMoveBits));
  }
  while (range_ < kTop) {
    range_ <<= 8;
    shift_low();
  }
}

void RangeEncoder::encode_direct(std::uint32_t value, int count) {
  for (int i = count - 1; i >= 0; --i) {
    range_ >>= 1;
    if ((value >> i) & 1u) low_ += range_;
    while (range_ < kTop) {
      range_ <<= 8;
      shift_low();
    }
  }
}

std::string RangeEncoder::finish() {
  // Any value in [low, low + range) decodes the same: take the one with the
  // most trailing zero bits, so that the flushed bytes end in zeros.
  for (int zero_bits = 32; zero_bits > 0; --zero_bits) {
    const std::uint64_t mask = (std::uint64_t{1} << zero_bits) - 1;
    const std::uint64_t value = (low_ + mask) & ~mask;
    if (value < low_ + range_) {
      low_ = value;
      break;
    }
  }
  for (int i = 0; i < 5; ++i) shift_low();
  std::size_t trimmed = 0;
  while (trimmed < kTrimmedZeroBytes && out_.size() > 1 && out_.back() == 0) {
    out_.pop_back();
    ++trimmed;
  }
  // The first byte of an LZMA range coder stream is always zero: drop it.
  return out_.substr(1);
}

RangeDecoder::RangeDecoder(std::string_view bytes, StreamEnd end)
    : bytes_(bytes), implicit_zeros_(end == StreamEnd::kTrimmed ? kTrimmedZeroBytes : 0) {
  for (int i = 0; i < 4; ++i) code_ = (code_ << 8) | next_byte();
}

std::uint8_t RangeDecoder::next_byte() {
  if (position_ >= bytes_.size()) {
    if (position_ >= bytes_.size() + implicit_zeros_) {
      overrun_ = true;
    } else {
      ++position_;
    }
    return 0;
  }
  return static_cast<std::uint8_t>(bytes_[position_++]);
}

int RangeDecoder::decode_bit(Probability& p) {
  const std::uint32_t bound = (range_ >> kProbabilityBits) * p;
  int bit;
  if (code_ < bound) {
    range_ = bound;
    p = static_cast<Probability>(p + (((1u << kProbabilityBits) - p) >> kMoveBits));
    bit = 0;
  } else {
    code_ -= bound;
    range_ -= bound;
    p = static_cast<Probability>(p - (p >> kMoveBits));
    bit = 1;
  }
  while (range_ < kTop) {
    range_ <<= 8;
    code_ = (code_ << 8) | next_byte();
  }
  return bit;
}

std::uint32_t RangeDecoder::decode_direct(int count) {
  std::uint32_t value = 0;
  for (int i = 0; i < count; ++i) {
    range_ >>= 1;
    std::uint32_t bit = 0;
    if (code_ >= range_) {
      code_ -= range_;
      bit = 1;
    }
    value = (value << 1) | bit;
    while (range_ < kTop) {
      range_ <<= 8;
      code_ = (code_ << 8) | next_byte();
    }
  }
  return value;
}

IntegerModel::IntegerModel() {
  zero_.fill(kProbabilityHalf);
  sign_.fill(kProbabilityHalf);
  for (auto& row : length_) row.fill(kProbabilityHalf);
  for (auto& row : mantissa_) row.fill(kProbabilityHalf);
}

int IntegerModel::bucket_after(std::int64_t previous) {
  const std::uint64_t magnitude = previous < 0 ? 0 - static_cast<std::uint64_t>(previous)
                                               : static_cast<std::uint64_t>(previous);
  const int length = std::bit_width(magnitude);
  return length < kBuckets ? length : kBuckets - 1;
}

void IntegerModel::encode_magnitude(RangeEncoder& rc, std::uint64_t magnitude, int bucket) {
  // magnitude >= 1: its bit length n in unary (n - 1 ones, then a zero unless
  // n is the maximum), then its n - 1 low bits, most significant first.
  const int n = std::bit_width(magnitude);
  for (int i = 1; i < n; ++i) rc.encode_bit(length_[bucket][i], 1);
  if (n < kMaxBits) rc.encode_bit(length_[bucket][n], 0);
  for (int i = n - 2; i >= 0; --i) {
    const int bit = static_cast<int>((magnitude >> i) & 1u);
    if (n - 2 - i < 2) {
      rc.encode_bit(mantissa_[n][n - 2 - i], bit);
    } else {
      rc.encode_direct(static_cast<std::uint32_t>(bit), 1);
    }
  }
}

bool IntegerModel::decode_magnitude(RangeDecoder& rc, std::uint64_t* magnitude, int bucket) {
  int n = 1;
  while (n < kMaxBits && rc.decode_bit(length_[bucket][n]) == 1) ++n;
  std::uint64_t value = 1;
  for (int i = n - 2; i >= 0; --i) {
    int bit;
    if (n - 2 - i < 2) {
      bit = rc.decode_bit(mantissa_[n][n - 2 - i]);
    } else {
      bit = static_cast<int>(rc.decode_direct(1));
    }
    value = (value << 1) | static_cast<std::uint64_t>(bit);
  }
  *magnitude = value;
  return !rc.overrun();
}

void IntegerModel::encode(RangeEncoder& rc, std::int64_t value, int bucket) {
  rc.encode_bit(zero_[bucket], value != 0);
  if (value == 0) return;
  rc.encode_bit(sign_[bucket], value < 0);
  encode_magnitude(rc, value < 0 ? 0 - static_cast<std::uint64_t>(value) : value, bucket);
}

bool IntegerModel::decode(RangeDecoder& rc, std::int64_t* value, int bucket) {
  if (rc.decode_bit(zero_[bucket]) == 0) {
    *value = 0;
    return !rc.overrun();
  }
  const bool negative = rc.decode_bit(sign_[bucket]) == 1;
  std::uint64_t magnitude = 0;
  if (!decode_magnitude(rc, &magnitude, bucket)) return false;
  *value = negative ? -static_cast<std::int64_t>(magnitude) : static_cast<std::int64_t>(magnitude);
  return true;
}

void IntegerModel::encode_unsigned(RangeEncoder& rc, std::uint64_t value, int bucket) {
  rc.encode_bit(zero_[bucket], value != 0);
  if (value != 0) encode_magnitude(rc, value, bucket);
}

bool IntegerModel::decode_unsigned(RangeDecoder& rc, std::uint64_t* value, int bucket) {
  if (rc.decode_bit(zero_[bucket]) == 0) {
    *value = 0;
    return !rc.overrun();
  }
  return decode_magnitude(rc, value, bucket);
}

}  // namespace ergc::container
