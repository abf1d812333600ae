// Reading the two chunks of a GLB's bytes in tests: the JSON chunk parsed,
// the binary chunk as bytes (the layout the GLB writers produce: JSON first).
#pragma once

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

namespace ergc::test {

inline std::uint32_t le_u32(const std::string& bytes, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

inline nlohmann::json json_of(const std::string& glb) {
  return nlohmann::json::parse(glb.substr(20, le_u32(glb, 12)));
}

inline std::string bin_of(const std::string& glb) {
  const std::size_t json_end = 20 + le_u32(glb, 12);
  return glb.substr(json_end + 8, le_u32(glb, json_end));
}

}  // namespace ergc::test
