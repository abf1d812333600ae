// std::bit_cast for the libc++ of Debian's emscripten (3.1.6), which predates
// it; force-included in every web translation unit (web/CMakeLists.txt) so
// the native sources build unchanged. Gone once emscripten's libc++ has it.
#pragma once

#include <bit>

#if !defined(__cpp_lib_bit_cast)
#include <type_traits>

namespace std {  // NOLINT: the standard's own name, where the library lacks it

template <class To, class From>
requires(sizeof(To) == sizeof(From) && is_trivially_copyable_v<To> &&
         is_trivially_copyable_v<From>) constexpr To bit_cast(const From& from) noexcept {
  return __builtin_bit_cast(To, from);
}

}  // namespace std
#endif
