// The steppers' part of a checkpoint's state block, one layout for both modes: the discs waiting
// for their Euler start and whether every disc starts (paper mode), whether LAMMPS's setup()
// force evaluation is done (LAMMPS-equivalent mode). Each mode writes the other mode's flags as
// they stand after any step of it (empty, 0, 0) and ignores them on reading.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "archive/binary.hpp"

namespace sandpile::dem {

struct StepperFlags {
  std::vector<std::size_t> fresh; // paper mode: discs whose next step is an Euler start
  bool all_fresh = false;         // paper mode: every disc starts
  bool setup_done = false;        // LAMMPS-equivalent mode: the setup() evaluation is done

  void write(BinaryWriter &w) const
  {
    w.put(fresh);
    w.put<std::uint8_t>(all_fresh);
    w.put<std::uint8_t>(setup_done);
  }
  // For a run of `discs` discs.
  void read(BinaryReader &r, std::size_t discs)
  {
    r.get(fresh);
    for (std::size_t f : fresh)
      if (f >= discs) r.fail("fresh disc index out of range");
    all_fresh = r.get<std::uint8_t>() != 0;
    setup_done = r.get<std::uint8_t>() != 0;
  }
};

} // namespace sandpile::dem
