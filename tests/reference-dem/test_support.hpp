// Small set-ups shared by the reference-DEM tests.
#pragma once

#include <string>

#include "engine/simulation.hpp"
#include "model/parameters.hpp"

namespace sandpile::dem::test {

// No floor, no feeding, no gravity, no output files.
inline Parameters bare_parameters(Mode mode)
{
  Parameters p;
  p.mode = mode;
  p.floor_discs = 0;
  p.feed_interval = 0.0;
  p.gravity = 0.0;
  p.duration = 1.0;
  p.output = "unused";
  return p;
}

inline std::string temp_path(const std::string &name)
{
  return std::string(::testing::TempDir()) + "/" + name;
}

// A small fed pile on a 6-disc floor writing series under temp_path(name); callers set
// the duration, transient, seed and Coulomb rule.
inline Parameters small_fed_pile(Mode mode, const std::string &name)
{
  Parameters p;
  p.mode = mode;
  p.floor_discs = 6;
  // T = 3: the previous disc has fallen g T^2 / 2 = 4.5 when the next one is released, more
  // than the top of this small pile drops between two releases (the height of 4 to 5 discs):
  // no release overlaps another disc.
  p.feed_interval = 3.0;
  p.drop_height = 5.0;
  p.output = temp_path(name);
  return p;
}

} // namespace sandpile::dem::test
