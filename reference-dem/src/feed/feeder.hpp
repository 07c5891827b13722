// Feeding (SPEC section 2): every T one disc is released at rest at x = x0 + U(-j, j),
// y = y_top + H. Diameters: K classes at the bin centres d_min + (c + 1/2)(d_max - d_min)/K,
// equal probability (LAMMPS type 2 + c), or uniform in [d_min, d_max] (type 2).
// Random numbers per fed disc, in this order: one for the diameter, one for the x offset.
#pragma once

#include <cstdint>

#include "archive/binary.hpp"
#include "feed/random.hpp"
#include "model/parameters.hpp"

namespace sandpile::dem {

struct FedDisc {
  double x, y, diameter;
  int type;
};

class Feeder {
public:
  explicit Feeder(const Parameters &p) : params_(p), random_(p.seed) {}

  FedDisc next(double y_top);

  double class_diameter(int c) const;
  Random &random() { return random_; }
  const Random &random() const { return random_; }

  // The checkpoint's run block holds the random generator's 4 words.
  void write_run(BinaryWriter &w) const
  {
    for (std::uint64_t s : random_.state) w.put(s);
  }
  void read_run(BinaryReader &r)
  {
    for (std::uint64_t &s : random_.state) s = r.get<std::uint64_t>();
  }

private:
  Parameters params_;
  Random random_;
};

} // namespace sandpile::dem
