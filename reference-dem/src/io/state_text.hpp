// Text state files: the mobile discs of one instant (the floor comes from floor_discs).
//   # sandpile-dem state
//   # time: 12.5
//   # id type x y vx vy omega diameter
//   81 2 0.0 3.0 0.0 0.0 0.0 0.81
// Comment lines start with '#'; columns are found by name on the last comment line. Values are
// written with 17 significant digits (exact round trip).
#pragma once

#include <string>
#include <vector>

namespace sandpile::dem {

struct StateDisc {
  long id;
  int type;
  double x, y, vx, vy, omega, diameter;
};

// Throws std::runtime_error naming the file, the line and the problem.
std::vector<StateDisc> read_state_text(const std::string &path);
void write_state_text_file(const std::string &path, const std::vector<StateDisc> &discs,
                           double time);

} // namespace sandpile::dem
