/* ----------------------------------------------------------------------
   sandpile-top: LAMMPS plugin for the sandpile of C. Urabe,
   J. Phys. Soc. Jpn. 74, 2475 (2005).

   fix sandpile/continue: the end of a run's state that LAMMPS computes
   again at the next setup (forces, torques, contact histories) kept and
   put back, so that a run split by write_restart / read_restart, or by
   two run commands, goes on as the unsplit run. See the header.
------------------------------------------------------------------------- */

#include "fix_sandpile_continue.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"
#include "update.h"
#include "utils.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

// FixNeighHistory::dnum (values per contact) is protected; a pointer to it, formed through a
// derived class, reads it in every LAMMPS version (get_dnum() exists only in newer ones)
struct HistoryValues : FixNeighHistory {
  static int FixNeighHistory::*dnum_member() { return &HistoryValues::dnum; }
};

enum { KEPT = 0, X = 1, V = 4, OMEGA = 7, F = 10, TORQUE = 13 };

} // namespace

/* ---------------------------------------------------------------------- */

FixSandpileContinue::FixSandpileContinue(LAMMPS *_lmp, int narg, char **arg)
    : Fix(_lmp, narg, arg), state(nullptr), rebuild_every(0), restoring(0)
{
  if (narg == 5 && strcmp(arg[3], "rebuild") == 0) {
    rebuild_every = utils::inumeric(FLERR, arg[4], false, lmp);
    if (rebuild_every <= 0)
      error->all(FLERR, "fix sandpile/continue: rebuild {}: must be a number of steps > 0", arg[4]);
    force_reneighbor = 1;
    next_reneighbor = -1;
  } else if (narg != 3)
    error->all(FLERR, "fix sandpile/continue: use fix ID group sandpile/continue [rebuild N]");
  restart_peratom = 1;
  create_attribute = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) state[i][KEPT] = 0.0;
}

/* ---------------------------------------------------------------------- */

FixSandpileContinue::~FixSandpileContinue()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state);
}

/* ---------------------------------------------------------------------- */

int FixSandpileContinue::setmask()
{
  // PRE_FORCE for setup_pre_force(), which LAMMPS calls only for such fixes
  return rebuild_every > 0 ? (PRE_FORCE | PRE_EXCHANGE) : PRE_FORCE;
}

/* ----------------------------------------------------------------------
   rebuild N: the next forced rebuild, at the next multiple of N steps
------------------------------------------------------------------------- */

void FixSandpileContinue::pre_exchange()
{
  if (rebuild_every <= 0 || next_reneighbor != update->ntimestep) return;
  next_reneighbor += rebuild_every;
}

/* ----------------------------------------------------------------------
   the forces it puts back are the sum of every contribution: no fix after
   it may add a force at the setup
------------------------------------------------------------------------- */

void FixSandpileContinue::init()
{
  if (rebuild_every > 0)
    next_reneighbor = (update->ntimestep / rebuild_every) * rebuild_every + rebuild_every;
  int me = modify->find_fix(id);
  for (int i = me + 1; i < modify->nfix; i++)
    if (modify->fmask[i] & POST_FORCE)
      error->all(FLERR,
                 "fix sandpile/continue: fix {} ({}) adds forces and comes after it; define fix "
                 "sandpile/continue after every fix that adds forces",
                 modify->fix[i]->id, modify->fix[i]->style);
}

/* ----------------------------------------------------------------------
   the pair style's contact histories (fix NEIGH_HISTORY), nullptr if none
------------------------------------------------------------------------- */

FixNeighHistory *FixSandpileContinue::pair_history()
{
  for (int i = 0; i < modify->nfix; i++)
    if (strncmp(modify->fix[i]->style, "NEIGH_HISTORY", 13) == 0)
      return static_cast<FixNeighHistory *>(modify->fix[i]);
  return nullptr;
}

/* ----------------------------------------------------------------------
   before the setup's force computation: put the state back only if every
   disc (of every rank) has it and is where and as fast as it was
------------------------------------------------------------------------- */

void FixSandpileContinue::setup_pre_force(int)
{
  restoring = 0;
  int nlocal = atom->nlocal;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  int kept = 0, same = 1;
  for (int i = 0; i < nlocal; i++) {
    if (state[i][KEPT] != 1.0) {
      same = 0;
      continue;
    }
    kept = 1;
    for (int d = 0; d < 3; d++)
      if (state[i][X + d] != x[i][d] || state[i][V + d] != v[i][d] ||
          state[i][OMEGA + d] != omega[i][d])
        same = 0;
  }
  int kept_any = 0, same_all = 0;
  MPI_Allreduce(&kept, &kept_any, 1, MPI_INT, MPI_MAX, world);
  MPI_Allreduce(&same, &same_all, 1, MPI_INT, MPI_MIN, world);
  if (!kept_any) return;
  if (!same_all) {
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "fix sandpile/continue: the discs are not where or as fast as at the end of "
                     "the run they continue (or some have no kept state): the forces of step {} "
                     "are computed again\n",
                     update->ntimestep);
    for (int i = 0; i < nlocal; i++) state[i][KEPT] = 0.0;
    return;
  }
  restoring = 1;
  save_history();
}

/* ----------------------------------------------------------------------
   after every force of the setup: the forces, torques and contact
   histories of the step the run continues
------------------------------------------------------------------------- */

void FixSandpileContinue::setup(int)
{
  if (!restoring) return;
  restoring = 0;
  restore_history();
  int nlocal = atom->nlocal;
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < nlocal; i++) {
    for (int d = 0; d < 3; d++) {
      f[i][d] = state[i][F + d];
      if (torque) torque[i][d] = state[i][TORQUE + d];
    }
    state[i][KEPT] = 0.0;
  }
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "fix sandpile/continue: the run goes on with the forces, torques and contact "
                   "histories of step {}\n",
                   update->ntimestep);
}

/* ----------------------------------------------------------------------
   the contact histories of the pair style's list (set at the setup from
   the per-atom copies LAMMPS keeps between runs and in restart files),
   which the setup's force computation may change: pair granular truncates
   a sliding contact's history again at the Coulomb limit of the setup's
   forces
------------------------------------------------------------------------- */

void FixSandpileContinue::save_history()
{
  history.clear();
  FixNeighHistory *fix_history = pair_history();
  NeighList *list = force->pair ? force->pair->list : nullptr;
  if (!fix_history || !list || !fix_history->firstvalue) return;
  const int dnum = fix_history->*HistoryValues::dnum_member();
  for (int ii = 0; ii < list->inum; ii++) {
    int i = list->ilist[ii];
    const double *values = fix_history->firstvalue[i];
    history.insert(history.end(), values,
                   values + static_cast<std::size_t>(list->numneigh[i]) * dnum);
  }
}

void FixSandpileContinue::restore_history()
{
  FixNeighHistory *fix_history = pair_history();
  NeighList *list = force->pair ? force->pair->list : nullptr;
  if (!fix_history || !list || !fix_history->firstvalue || history.empty()) return;
  const int dnum = fix_history->*HistoryValues::dnum_member();
  std::size_t at = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    int i = list->ilist[ii];
    std::size_t n = static_cast<std::size_t>(list->numneigh[i]) * dnum;
    if (at + n > history.size())
      error->one(FLERR, "fix sandpile/continue: the contact list changed during the setup");
    std::memcpy(fix_history->firstvalue[i], &history[at], n * sizeof(double));
    at += n;
  }
  history.clear();
}

/* ----------------------------------------------------------------------
   the end of a run (not of a minimization): the state to put back
------------------------------------------------------------------------- */

void FixSandpileContinue::post_run()
{
  int nlocal = atom->nlocal;
  const bool run = update->whichflag == 1;
  double **x = atom->x, **v = atom->v, **omega = atom->omega, **f = atom->f,
         **torque = atom->torque;
  for (int i = 0; i < nlocal; i++) {
    state[i][KEPT] = run ? 1.0 : 0.0;
    if (!run) continue;
    for (int d = 0; d < 3; d++) {
      state[i][X + d] = x[i][d];
      state[i][V + d] = v[i][d];
      state[i][OMEGA + d] = omega ? omega[i][d] : 0.0;
      state[i][F + d] = f[i][d];
      state[i][TORQUE + d] = torque ? torque[i][d] : 0.0;
    }
  }
}

/* ---------------------------------------------------------------------- */

double FixSandpileContinue::memory_usage()
{
  return static_cast<double>(atom->nmax) * NVALUES * sizeof(double) +
         static_cast<double>(history.capacity()) * sizeof(double);
}

void FixSandpileContinue::grow_arrays(int nmax)
{
  memory->grow(state, nmax, NVALUES, "sandpile/continue:state");
}

void FixSandpileContinue::copy_arrays(int i, int j, int)
{
  std::memcpy(state[j], state[i], NVALUES * sizeof(double));
}

void FixSandpileContinue::set_arrays(int i)
{
  std::memset(state[i], 0, NVALUES * sizeof(double));
}

int FixSandpileContinue::pack_exchange(int i, double *buf)
{
  std::memcpy(buf, state[i], NVALUES * sizeof(double));
  return NVALUES;
}

int FixSandpileContinue::unpack_exchange(int nlocal, double *buf)
{
  std::memcpy(state[nlocal], buf, NVALUES * sizeof(double));
  return NVALUES;
}

/* ----------------------------------------------------------------------
   restart files: the count, then the values
------------------------------------------------------------------------- */

int FixSandpileContinue::pack_restart(int i, double *buf)
{
  buf[0] = NVALUES + 1;
  std::memcpy(&buf[1], state[i], NVALUES * sizeof(double));
  return NVALUES + 1;
}

void FixSandpileContinue::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  if (static_cast<int>(extra[nlocal][m - 1]) != NVALUES + 1)
    error->one(FLERR,
               "fix sandpile/continue: the restart file's per-atom state has {} values, "
               "not {}",
               static_cast<int>(extra[nlocal][m - 1]) - 1, NVALUES);
  std::memcpy(state[nlocal], &extra[nlocal][m], NVALUES * sizeof(double));
}

int FixSandpileContinue::size_restart(int)
{
  return NVALUES + 1;
}

int FixSandpileContinue::maxsize_restart()
{
  return NVALUES + 1;
}
