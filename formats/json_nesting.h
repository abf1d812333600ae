// A bound on how deeply a JSON text nests, checked before any parser sees it:
// JSON parsers (tinygltf's among them) recurse once per level, so a small file
// of nested brackets would otherwise overflow the stack.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "ergc/status.h"

namespace ergc::formats {

//! glTF's own schema nests about eight levels; extras may add some. Deep
//! enough for any real file, shallow enough for any thread's stack.
inline constexpr std::size_t kMaxJsonNesting = 256;

//! Ok when no array or object in `json` is nested more than `max_depth`
//! levels deep, counting brackets outside string literals (escapes honoured);
//! kBadInput "NAME: JSON nesting deeper than N levels (byte B)" otherwise,
//! at the first bracket past the bound, with `base` added to the offset (the
//! JSON chunk's position inside a GLB). Linear, allocates nothing; does not
//! otherwise validate the text.
Status check_json_nesting(std::string_view json, const std::string& name,
                          std::size_t max_depth = kMaxJsonNesting, std::size_t base = 0);

}  // namespace ergc::formats
