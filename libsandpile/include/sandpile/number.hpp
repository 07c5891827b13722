// The one way the project writes a number as text: the shortest decimal that reads back to
// the same double (std::to_chars without a precision), e.g. 0.001, 2, 0.1, 1e-300,
// 0.30000000000000004. Parameters in series files and checkpoints, the values in error
// messages and the series' data rows all use it, so a value printed anywhere can be pasted back
// as an option and gives the same double. (Plot scripts and picture labels round on purpose.)
#pragma once

#include <charconv>
#include <string>
#include <system_error>

namespace sandpile {

// Writes v into [first, last) and returns the end; 32 characters always suffice.
inline char *write_number(char *first, char *last, double v)
{
  const auto res = std::to_chars(first, last, v);
  return res.ec == std::errc() ? res.ptr : first;
}

inline std::string format_number(double v)
{
  char buf[32];
  return std::string(buf, write_number(buf, buf + sizeof buf, v));
}

} // namespace sandpile
