/* ----------------------------------------------------------------------
   sandpile-top: LAMMPS plugin for the sandpile of C. Urabe,
   J. Phys. Soc. Jpn. 74, 2475 (2005).
------------------------------------------------------------------------- */

#include "sandpile_utils.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "lammps.h"

#include <mpi.h>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void SandpileUtils::check_disc_system(LAMMPS *lmp, const std::string &style)
{
  if (lmp->domain->dimension != 2)
    lmp->error->all(FLERR, "{}: the sandpile is two-dimensional; use dimension 2", style);
  Atom *atom = lmp->atom;
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    lmp->error->all(FLERR, "{}: requires atom_style sphere (radius, rmass, omega)", style);
  if (!atom->tag_enable)
    lmp->error->all(FLERR, "{}: requires atom IDs (atom_modify id yes)", style);
}

/* ---------------------------------------------------------------------- */

std::vector<double> SandpileUtils::largest_radius_per_type(LAMMPS *lmp)
{
  Atom *atom = lmp->atom;
  int ntypes = atom->ntypes;
  std::vector<double> rlocal(ntypes + 1, 0.0), rmax(ntypes + 1, 0.0);
  double *radius = atom->radius;
  int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++)
    if (radius[i] > rlocal[type[i]]) rlocal[type[i]] = radius[i];
  MPI_Allreduce(rlocal.data(), rmax.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, lmp->world);
  return rmax;
}
