// Transparent huge pages for the large buffers a mesh load fills. On virtual
// machines each first touch of a 4 KiB page is costly (about 2.5 us measured
// on the project's microVMs: 160 ms to fill 64 MiB, 4 ms with huge pages), and
// a million-triangle load touches tens of MiB of fresh memory.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ergc {

//! Advises the kernel to back the 2 MiB-aligned part of [data, data + bytes)
//! with huge pages. Only an advice: a no-op for buffers without a whole aligned 2 MiB page, without
//! THP support, or on failure. Call it before the memory is first written.
void advise_huge_pages(const void* data, std::size_t bytes);

//! reserve(n), then advise_huge_pages on the (still untouched) new storage.
template <typename T>
void reserve_huge(std::vector<T>& values, std::size_t n) {
  if (n <= values.capacity()) return;
  values.reserve(n);
  advise_huge_pages(values.data(), values.capacity() * sizeof(T));
}

//! resize(n) through reserve_huge, so the zero-fill already uses huge pages.
template <typename T>
void resize_huge(std::vector<T>& values, std::size_t n) {
  reserve_huge(values, n);
  values.resize(n);
}

inline void resize_huge(std::string& bytes, std::size_t n) {
  if (n > bytes.capacity()) {
    bytes.reserve(n);
    advise_huge_pages(bytes.data(), bytes.capacity());
  }
  bytes.resize(n);
}

}  // namespace ergc
