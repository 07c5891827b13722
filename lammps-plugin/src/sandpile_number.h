/* -*- c++ -*- ----------------------------------------------------------
   sandpile-top: LAMMPS plugin for the sandpile of C. Urabe,
   J. Phys. Soc. Jpn. 74, 2475 (2005).

   Command sandpile/number: stop with an error naming an input variable
   whose value is not a number, before the input compares it with one.
   LAMMPS's `if` reads a word that starts with a letter as a string, and
   `if "abc < 0"` then compares memory that was never set (29 Sep 2021):
   an input that checks its -var values must know they are numbers first.
------------------------------------------------------------------------- */

#ifndef LMP_SANDPILE_NUMBER_H
#define LMP_SANDPILE_NUMBER_H

#include "command.h"

#include <string>

namespace LAMMPS_NS {

class SandpileNumber : public Command {
public:
  explicit SandpileNumber(class LAMMPS *host) : Command(host) {}
  // sandpile/number NAME VALUE [NAME VALUE ...]
  void command(int narg, char **arg) override;

  // true when `word` is a number as the if command reads one, whole: an optional '-',
  // digits with at most one '.' (at least one digit), an optional exponent e|E[+|-]digits
  static bool is_number(const std::string &word);
};

} // namespace LAMMPS_NS

#endif
