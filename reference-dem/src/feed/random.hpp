// xoshiro256** (Blackman & Vigna) seeded by splitmix64: fixed algorithm, so a seed gives the
// same sequence on every platform and library, and the whole state is four integers (easy to
// checkpoint).
#pragma once

#include <array>
#include <cstdint>

namespace sandpile::dem {

class Random {
public:
  explicit Random(std::uint64_t seed = 1) { reseed(seed); }

  void reseed(std::uint64_t seed)
  {
    std::uint64_t z = seed;
    for (auto &s : state) s = splitmix64(z);
  }

  std::uint64_t next()
  {
    const std::uint64_t result = rotl(state[1] * 5, 7) * 9;
    const std::uint64_t t = state[1] << 17;
    state[2] ^= state[0];
    state[3] ^= state[1];
    state[1] ^= state[2];
    state[0] ^= state[3];
    state[2] ^= t;
    state[3] = rotl(state[3], 45);
    return result;
  }

  // uniform in [0, 1), 53 random bits
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  std::array<std::uint64_t, 4> state{};

private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t &z)
  {
    std::uint64_t r = (z += 0x9e3779b97f4a7c15ULL);
    r = (r ^ (r >> 30)) * 0xbf58476d1ce4e5b9ULL;
    r = (r ^ (r >> 27)) * 0x94d049bb133111ebULL;
    return r ^ (r >> 31);
  }
};

} // namespace sandpile::dem
