// The bounds of the .erg container (docs/FORMAT.md, "Untrusted input"): the
// quantization bits a file may name and how many items a byte of a stream
// can hold, so that a reader refuses an absurd count before it allocates.
#pragma once

#include <cstdint>

namespace ergc::container {

inline constexpr int kMinBits = 4;
inline constexpr int kMaxBits = 24;
// Every point costs at least two binary decisions of >= 0.0227 bits each, so
// no valid stream holds more than ~176 points per byte; counts above this
// bound are corrupt and are refused before anything is allocated.
inline constexpr std::uint64_t kMaxPointsPerByte = 180;
inline constexpr std::uint64_t kMaxItemsPerByte = 64;  // nodes, arcs, contours per byte
// Version 2's implied arcs cost nothing of their own: each is bounded by a
// node's contour entry instead, which costs at least one binary decision.
inline constexpr std::uint64_t kMaxImpliedArcsPerByte = 400;
inline constexpr std::uint64_t kMaxCount = std::uint64_t{1} << 30;

}  // namespace ergc::container
