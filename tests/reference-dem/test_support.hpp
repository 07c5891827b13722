// Small set-ups shared by the reference-DEM tests.
#pragma once

#include <string>

#include "core/parameters.hpp"
#include "core/simulation.hpp"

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

} // namespace sandpile::dem::test
