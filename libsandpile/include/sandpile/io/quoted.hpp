// Input quoted in an error message: bytes that are not printable ASCII written as \xNN, and at
// most `max_chars` of it, so that a message about a binary or garbled file stays one short
// readable line.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace sandpile {

inline std::string quoted_input(std::string_view text, std::size_t max_chars = 60)
{
  static const char hex[] = "0123456789abcdef";
  std::string out;
  std::size_t shown = 0;
  for (char ch : text) {
    if (shown == max_chars) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
    ++shown;
  }
  return out;
}

} // namespace sandpile
