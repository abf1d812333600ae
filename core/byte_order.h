// Unaligned little- and big-endian loads and stores for the binary formats.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

namespace ergc {

static_assert(std::endian::native == std::endian::little,
              "ergc's binary readers assume a little-endian host");

template <typename T>
inline T load_le(const char* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

template <typename T>
inline T load_be(const char* p) {
  static_assert(sizeof(T) == 1 || sizeof(T) == 2 || sizeof(T) == 4 || sizeof(T) == 8);
  if constexpr (sizeof(T) == 1) {
    return load_le<T>(p);
  } else if constexpr (sizeof(T) == 2) {
    const std::uint16_t bits = __builtin_bswap16(load_le<std::uint16_t>(p));
    return std::bit_cast<T>(bits);
  } else if constexpr (sizeof(T) == 4) {
    const std::uint32_t bits = __builtin_bswap32(load_le<std::uint32_t>(p));
    return std::bit_cast<T>(bits);
  } else {
    const std::uint64_t bits = __builtin_bswap64(load_le<std::uint64_t>(p));
    return std::bit_cast<T>(bits);
  }
}

template <bool kBigEndian, typename T>
inline T load(const char* p) {
  if constexpr (kBigEndian) {
    return load_be<T>(p);
  } else {
    return load_le<T>(p);
  }
}

template <typename T>
inline void append_le(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace ergc
