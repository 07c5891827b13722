/* ----------------------------------------------------------------------
   sandpile-top: LAMMPS plugin for the sandpile of C. Urabe,
   J. Phys. Soc. Jpn. 74, 2475 (2005).

   Command sandpile/number: each NAME VALUE pair must hold a number.
------------------------------------------------------------------------- */

#include "sandpile_number.h"

#include "error.h"

#include <cctype>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

bool SandpileNumber::is_number(const std::string &word)
{
  std::size_t i = 0;
  const std::size_t n = word.size();
  auto digit = [&](std::size_t k) {
    return k < n && std::isdigit(static_cast<unsigned char>(word[k]));
  };
  if (i < n && word[i] == '-') ++i;
  std::size_t digits = 0;
  while (digit(i)) ++i, ++digits;
  if (i < n && word[i] == '.') {
    ++i;
    while (digit(i)) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (word[i] == 'e' || word[i] == 'E')) {
    ++i;
    if (i < n && (word[i] == '+' || word[i] == '-')) ++i;
    if (!digit(i)) return false;
    while (digit(i)) ++i;
  }
  return i == n;
}

/* ---------------------------------------------------------------------- */

void SandpileNumber::command(int narg, char **arg)
{
  if (narg < 2 || narg % 2 != 0)
    error->all(FLERR, "Illegal sandpile/number command: expected NAME VALUE pairs, got {} words",
               narg);
  for (int i = 0; i < narg; i += 2) {
    if (!is_number(arg[i + 1])) error->all(FLERR, "-var {} {}: not a number", arg[i], arg[i + 1]);
  }
}
