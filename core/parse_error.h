// Messages for bad input, in the one shape every reader uses:
// "FILE: what (where)", where `where` is a line, a byte offset or an element.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "ergc/status.h"

namespace ergc {

//! "name: what".
inline Status parse_error(std::string_view name, std::string_view what) {
  std::string message;
  message.reserve(name.size() + what.size() + 2);
  message.append(name).append(": ").append(what);
  return bad_input(std::move(message));
}

//! "name: what (line N)".
inline Status parse_error_at_line(std::string_view name, std::string_view what, std::size_t line) {
  return parse_error(name, std::string(what) + " (line " + std::to_string(line) + ")");
}

//! "name: what (byte N)".
inline Status parse_error_at_byte(std::string_view name, std::string_view what, std::size_t byte) {
  return parse_error(name, std::string(what) + " (byte " + std::to_string(byte) + ")");
}

//! A token quoted for a message, shortened and with control bytes escaped so
//! that garbage input still yields a one-line message.
inline std::string quoted(std::string_view token) {
  constexpr std::size_t kMaxShown = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (token.size() > kMaxShown) out += "...";
  out += "'";
  return out;
}

}  // namespace ergc
