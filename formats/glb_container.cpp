#include "formats/glb_container.h"

#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <system_error>

namespace ergc::formats {
namespace {

void append_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

}  // namespace

std::string glb_container(std::string json, std::string bin) {
  while (json.size() % 4 != 0) json.push_back(' ');
  while (bin.size() % 4 != 0) bin.push_back('\0');
  std::string glb;
  glb.reserve(12 + 8 + json.size() + 8 + bin.size());
  glb += "glTF";
  append_u32(glb, 2);
  append_u32(glb, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  append_u32(glb, static_cast<std::uint32_t>(json.size()));
  append_u32(glb, 0x4E4F534A);  // JSON
  glb += json;
  append_u32(glb, static_cast<std::uint32_t>(bin.size()));
  append_u32(glb, 0x004E4942);  // BIN
  glb += bin;
  return glb;
}

double shortest_float_for_json(float value) {
  char text[32];
  const std::to_chars_result written = std::to_chars(text, text + sizeof text - 1, value);
  if (written.ec != std::errc()) return value;
  *written.ptr = '\0';
  return std::strtod(text, nullptr);
}

std::array<double, 3> shortest_floats_for_json(const float (&xyz)[3]) {
  return {shortest_float_for_json(xyz[0]), shortest_float_for_json(xyz[1]),
          shortest_float_for_json(xyz[2])};
}

}  // namespace ergc::formats
