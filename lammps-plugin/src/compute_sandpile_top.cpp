/* ----------------------------------------------------------------------
   sandpile-top: LAMMPS plugin for the sandpile of C. Urabe,
   J. Phys. Soc. Jpn. 74, 2475 (2005).

   compute sandpile/top: global vector
     1 x_top, 2 y_top   centre of the highest pile disc (ties: smallest ID)
     3 K_l, 4 K_r       kinetic energy (translation + rotation, I = m r^2/2)
                        of the pile discs with x < x0 - w and x > x0 + w
                        (keywords strip w, default 1, and x0, the centre
                        line, default 0)
     5 n_pile           number of pile discs
     6 top_id           atom ID of the top disc
   A disc of the compute group is in the pile if it touches another disc
   of any group (floor included): |x_i - x_j| < r_i + r_j, strictly. A
   disc in free flight touches nothing and is not in the pile. An empty
   pile gives 0 for every entry. The entries' indices are public in the
   header (ComputeSandpileTop::X_TOP ...). The per-disc rules (contact,
   kinetic energy, top tie-break, strip test) are libsandpile's
   sandpile/pile_rule.hpp, the ones the reference DEM and the analysis
   use; the loops over the neighbor lists and the MPI reductions are here.
------------------------------------------------------------------------- */

#include "compute_sandpile_top.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"
#include "sandpile_lammps_api.h"
#include "sandpile_utils.h"
#include "update.h"

#include <sandpile/pile_rule.hpp>

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

static constexpr double BIG = 1.0e300;

/* ---------------------------------------------------------------------- */

ComputeSandpileTop::ComputeSandpileTop(LAMMPS *_lmp, int narg, char **arg)
    : Compute(_lmp, narg, arg), list(nullptr), in_contact(nullptr), maxlocal(0), pair_list_ok(0),
      setup_pending(1), first_init(1)
{
  SandpileUtils::check_disc_system(lmp, "compute sandpile/top");

  strip_half_width = 1.0;
  centre_x = 0.0;

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "strip") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "compute sandpile/top: keyword strip needs a value");
      strip_half_width = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (strip_half_width < 0.0)
        error->all(FLERR, "compute sandpile/top: strip half-width = {} must be >= 0",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "x0") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "compute sandpile/top: keyword x0 needs a value");
      centre_x = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!std::isfinite(centre_x))
        error->all(FLERR, "compute sandpile/top: x0 = {} must be a finite number", arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "compute sandpile/top: unknown keyword {}", arg[iarg]);
  }

  vector_flag = 1;
  size_vector = VECTOR_LENGTH;
  extvector = 0;
  vector = new double[VECTOR_LENGTH];
  for (int k = 0; k < VECTOR_LENGTH; k++) vector[k] = 0.0;
}

/* ---------------------------------------------------------------------- */

ComputeSandpileTop::~ComputeSandpileTop()
{
  delete[] vector;
  memory->destroy(in_contact);
}

/* ---------------------------------------------------------------------- */

void ComputeSandpileTop::init()
{
  if (!force->pair)
    error->all(
        FLERR,
        "compute sandpile/top: requires a pair style (its cutoff bounds the contact search)");
  check_cutoff();

  // the granular pair styles' half list covers every contact (radius sums +
  // skin); it can stand in for a list of our own when newton_pair is off

  pair_list_ok =
      (strcmp(force->pair_style, "granular") == 0 || utils::strmatch(force->pair_style, "^gran/"))
          ? 1
          : 0;
  if (comm->me == 0 && first_init)
    utils::logmesg(lmp, "compute sandpile/top: contacts from {}\n",
                   (pair_list_ok && !force->newton_pair)
                       ? "the pair style's neighbor list (newton_pair off)"
                       : "an occasional full neighbor list");
  first_init = 0;

  // an occasional full list: every owned disc sees all its neighbours,
  // owned and ghost, so membership is decided without reverse communication

#if SANDPILE_LAMMPS_VERSION >= 20220324
  neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
#else
  int irequest = neighbor->request(this, instance_me);
  neighbor->requests[irequest]->pair = 0;
  neighbor->requests[irequest]->compute = 1;
  neighbor->requests[irequest]->half = 0;
  neighbor->requests[irequest]->full = 1;
  neighbor->requests[irequest]->occasional = 1;
#endif
}

/* ----------------------------------------------------------------------
   the list holds pairs closer than the pair cutoff + skin: that must cover
   r_i + r_j for the discs present (fix sandpile/feed checks its own discs)
------------------------------------------------------------------------- */

void ComputeSandpileTop::check_cutoff()
{
  double **cutsq = force->pair->cutsq;
  if (!cutsq) return;
  int ntypes = atom->ntypes;
  std::vector<double> rmax = SandpileUtils::largest_radius_per_type(lmp);
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      if (rmax[i] <= 0.0 || rmax[j] <= 0.0) continue;
      double reach = std::sqrt(cutsq[i][j]) + neighbor->skin;
      if (reach < rmax[i] + rmax[j])
        error->all(
            FLERR,
            "compute sandpile/top: pair cutoff + skin {} for atom types {} {} is shorter than "
            "the contact distance {} of their largest discs",
            reach, i, j, rmax[i] + rmax[j]);
    }
}

/* ---------------------------------------------------------------------- */

void ComputeSandpileTop::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ----------------------------------------------------------------------
   a run was set up: the atoms were exchanged and re-sorted and the
   perpetual lists rebuilt, so the occasional list is out of date even if
   it was built on this very step (see mark_contacts())
------------------------------------------------------------------------- */

void ComputeSandpileTop::setup()
{
  setup_pending = 1;
}

/* ----------------------------------------------------------------------
   in_contact[i] = 1 for every owned disc i that touches another disc,
   |x_i - x_j| < r_i + r_j. Two sources of neighbors:
   - the granular pair style's own half list, when newton_pair is off: it
     holds every pair closer than r_i + r_j + skin, and with newton off a
     pair with a ghost is stored on both ranks, so each rank sees all the
     contacts of its owned discs. No list build at all.
   - otherwise an occasional full list: every owned disc sees all its
     owned and ghost neighbors. LAMMPS builds it only if it is not current;
     after a setup it is forced (SandpileLammpsApi::build_occasional()).
   Both are valid whenever the neighbor lists are current, i.e. not
   between the position update and the reneighboring of a step: the
   compute is invoked at the end of a step or at the setup of a run.
------------------------------------------------------------------------- */

void ComputeSandpileTop::mark_contacts()
{
  int nlocal = atom->nlocal;
  if (atom->nmax > maxlocal) {
    maxlocal = atom->nmax;
    memory->destroy(in_contact);
    memory->create(in_contact, maxlocal, "sandpile/top:in_contact");
  }
  for (int i = 0; i < nlocal; i++) in_contact[i] = 0;

  double **x = atom->x;
  double *radius = atom->radius;

  NeighList *contacts;
  bool half;
  if (pair_list_usable()) {
    contacts = force->pair->list;
    half = true;
  } else {
    SandpileLammpsApi::build_occasional(neighbor, list, setup_pending != 0);
    setup_pending = 0;
    contacts = list;
    half = false;
  }

  int inum = contacts->inum;
  int *ilist = contacts->ilist;
  int *numneigh = contacts->numneigh;
  int **firstneigh = contacts->firstneigh;
  for (int ii = 0; ii < inum; ii++) {
    int i = ilist[ii];
    if (i >= nlocal) continue;
    int *jlist = firstneigh[i];
    int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj] & NEIGHMASK;
      if (sandpile::touches(x[i][0], x[i][1], radius[i], x[j][0], x[j][1], radius[j])) {
        in_contact[i] = 1;
        if (!half) break;
        if (j < nlocal) in_contact[j] = 1;
      }
    }
  }
}

/* ---------------------------------------------------------------------- */

bool ComputeSandpileTop::pair_list_usable() const
{
  if (!pair_list_ok || force->newton_pair) return false;
  Pair *pair = force->pair;
  return pair && pair->list && pair->list->inum == atom->nlocal;
}

/* ---------------------------------------------------------------------- */

void ComputeSandpileTop::compute_vector()
{
  invoked_vector = update->ntimestep;

  mark_contacts();

  double **x = atom->x;
  double **v = atom->v;
  double **omega = atom->omega;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  int nlocal = atom->nlocal;

  // sums over my pile discs: n_pile, K_l, K_r; and my highest pile disc

  double sums[3] = {0.0, 0.0, 0.0};
  double ybest = -BIG, xbest = 0.0;
  tagint tagbest = MAXTAGINT;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !in_contact[i]) continue;

    // kinetic energy of a disc: m v^2 / 2 + I w^2 / 2 with I = m r^2 / 2
    // (2D: v in the xy plane, w about z)

    double kinetic =
        sandpile::disc_kinetic_energy(rmass[i], radius[i], v[i][0], v[i][1], omega[i][2]);

    sums[0] += 1.0;
    if (sandpile::left_of_strip(x[i][0] - centre_x, strip_half_width))
      sums[1] += kinetic;
    else if (sandpile::right_of_strip(x[i][0] - centre_x, strip_half_width))
      sums[2] += kinetic;

    if (sandpile::is_higher_top(x[i][1], tag[i], ybest, tagbest)) {
      ybest = x[i][1];
      xbest = x[i][0];
      tagbest = tag[i];
    }
  }

  // across ranks: sums; the highest y; among the ranks holding it the
  // smallest ID; x of that disc from its owner

  double sums_all[3];
  MPI_Allreduce(sums, sums_all, 3, MPI_DOUBLE, MPI_SUM, world);
  double ytop;
  MPI_Allreduce(&ybest, &ytop, 1, MPI_DOUBLE, MPI_MAX, world);
  tagint tagmine = (ybest == ytop) ? tagbest : MAXTAGINT;
  tagint tagtop;
  MPI_Allreduce(&tagmine, &tagtop, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  double xmine = (ybest == ytop && tagbest == tagtop) ? xbest : -BIG;
  double xtop;
  MPI_Allreduce(&xmine, &xtop, 1, MPI_DOUBLE, MPI_MAX, world);

  if (sums_all[0] == 0.0) {
    for (int k = 0; k < VECTOR_LENGTH; k++) vector[k] = 0.0;
    return;
  }
  vector[X_TOP] = xtop;
  vector[Y_TOP] = ytop;
  vector[K_LEFT] = sums_all[1];
  vector[K_RIGHT] = sums_all[2];
  vector[N_PILE] = sums_all[0];
  vector[TOP_ID] = static_cast<double>(tagtop);
}

/* ----------------------------------------------------------------------
   for fix sandpile/feed: the vector computed at this step, marked as
   invoked the way LAMMPS's own callers do (fix ave/time), and its y_top
------------------------------------------------------------------------- */

double ComputeSandpileTop::measure_y_top()
{
  compute_vector();
  invoked_flag |= Compute::INVOKED_VECTOR;
  return vector[Y_TOP];
}

/* ---------------------------------------------------------------------- */

double ComputeSandpileTop::memory_usage()
{
  return static_cast<double>(maxlocal) * sizeof(int);
}
