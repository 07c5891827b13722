// Fast decimal-to-double for the dump reader: Clinger's fast path. A number with at most 19
// significant digits whose mantissa m fits in 2^53 and whose decimal exponent e has |e| <= 22
// is converted as m * 10^e (or m / 10^-e) in one correctly rounded double operation, which is
// exactly the value std::from_chars returns; every other input (long mantissas, large
// exponents, inf/nan, malformed text) goes to std::from_chars. LAMMPS writes %g-style numbers
// with 6-10 significant digits, so nearly every field takes the fast path.
#pragma once

#include <charconv>
#include <cstdint>
#include <system_error>

namespace sandpile {

// Parses [first, last) completely; returns false if it is not a number (as from_chars would
// fail or stop early). `value` is set on success.
inline bool parse_decimal(const char *first, const char *last, double &value)
{
  static const double powers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                  1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                  1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const char *p = first;
  bool negative = false;
  if (p < last && *p == '-') {
    negative = true;
    ++p;
  }
  std::uint64_t mantissa = 0;
  int digits = 0, exponent = 0;
  bool any = false;
  while (p < last && *p >= '0' && *p <= '9') {
    if (digits < 19) {
      mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
      if (mantissa) ++digits;
    } else {
      ++exponent;
    }
    any = true;
    ++p;
  }
  if (p < last && *p == '.') {
    ++p;
    while (p < last && *p >= '0' && *p <= '9') {
      if (digits < 19) {
        mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
        if (mantissa) ++digits;
        --exponent;
      }
      any = true;
      ++p;
    }
  }
  bool fast = any && digits < 19;
  if (fast && p < last && (*p == 'e' || *p == 'E')) {
    ++p;
    bool eneg = false;
    if (p < last && (*p == '-' || *p == '+')) eneg = *p++ == '-';
    int e = 0;
    const char *estart = p;
    while (p < last && *p >= '0' && *p <= '9' && e < 10000) e = e * 10 + (*p++ - '0');
    if (p == estart) fast = false;
    exponent += eneg ? -e : e;
  }
  if (fast && p == last && mantissa < (std::uint64_t(1) << 53) && exponent >= -22 &&
      exponent <= 22) {
    double v = static_cast<double>(mantissa);
    v = exponent < 0 ? v / powers[-exponent] : v * powers[exponent];
    value = negative ? -v : v;
    return true;
  }
  const auto res = std::from_chars(first, last, value);
  return res.ec == std::errc() && res.ptr == last;
}

} // namespace sandpile
