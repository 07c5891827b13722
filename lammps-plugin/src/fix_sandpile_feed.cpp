/* ----------------------------------------------------------------------
   sandpile-top: LAMMPS plugin for the sandpile of C. Urabe,
   J. Phys. Soc. Jpn. 74, 2475 (2005).

   fix sandpile/feed: the paper's feeding. Every T time units one disc,
   at rest, with a diameter drawn uniformly from [lo, hi] or from a set
   of diameter classes (one atom type per class), is released at
   x = x0 + uniform[-dx, dx] and y = y_top + H, where y_top is the top
   of the *pile* as defined by compute sandpile/top (discs touching
   another disc), not the highest atom. Discs of the group that fall
   below a drain level are removed and counted.

   One style, one file, as LAMMPS keeps its fixes (fix_deposit.cpp has
   906 lines, fix_pour.cpp 1105): options(), the schedule, insert_disc()
   and its steps, the drain, restart and the output vector.
------------------------------------------------------------------------- */

#include "fix_sandpile_feed.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "compute.h"
#include "compute_sandpile_top.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "math_const.h"
#include "modify.h"
#include "pair.h"
#include "random_park.h"
#include "sandpile_lammps_api.h"
#include "sandpile_utils.h"
#include "update.h"

#include <sandpile/disc.hpp>
#include <sandpile/pile_rule.hpp>

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::MY_PI;

// entries of the global output vector, in order (1-based in input scripts)
enum {
  OUT_INSERTED,
  OUT_REMOVED,
  OUT_OVERLAPS,
  OUT_NEXT_STEP,
  OUT_LAST_X,
  OUT_LAST_Y,
  OUT_LAST_DIAMETER,
  OUT_LAST_YTOP,
  OUT_MASS_INSERTED,
  OUT_MASS_REMOVED,
  OUT_SIZE
};

// the restart record: -RESTART_VERSION, the state, the settings it was
// written with. Version 1 (13 values: the state up to interval_steps, no
// settings, no atom-ID counter) begins with the generator state, > 0.
static constexpr int RESTART_VERSION = 2;

/* ----------------------------------------------------------------------
   fix ID group sandpile/feed T H seed keyword value ...
------------------------------------------------------------------------- */

FixSandpileFeed::FixSandpileFeed(LAMMPS *_lmp, int narg, char **arg)
    : Fix(_lmp, narg, arg), random(nullptr), top(nullptr)
{
  if (narg < 6)
    error->all(FLERR, "Illegal fix sandpile/feed command: expected "
                      "'fix ID group sandpile/feed T H seed top compute-ID [keyword value ...]'");
  SandpileUtils::check_disc_system(lmp, "fix sandpile/feed");
  if (domain->triclinic) error->all(FLERR, "fix sandpile/feed: does not support triclinic boxes");

  restart_global = 1;
  time_depend = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = OUT_SIZE;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  nevery = 1;

  feed_interval = utils::numeric(FLERR, arg[3], false, lmp);
  if (feed_interval <= 0.0)
    error->all(FLERR, "fix sandpile/feed: feed interval T = {} must be > 0", arg[3]);
  release_height = utils::numeric(FLERR, arg[4], false, lmp);
  if (release_height <= 0.0)
    error->all(FLERR, "fix sandpile/feed: release height H = {} must be > 0", arg[4]);
  seed = utils::inumeric(FLERR, arg[5], false, lmp);
  if (seed <= 0)
    error->all(FLERR, "fix sandpile/feed: seed = {} must be a positive integer", arg[5]);

  options(narg - 6, &arg[6]);

  // one generator with the same seed on every rank: every rank draws the
  // same numbers in the same order, so the sequence of discs (diameter,
  // release x) depends only on the seed, never on the number of ranks

  random = new RanPark(lmp, seed);

  // the first disc is released T after the start of the first run with
  // this fix, then every T: after a run of n T there are exactly n discs

  next_insert = -1;
  last_step = -1;
  maxtag_all = 0;
  ninserted = nremoved = noverlap = 0;
  mass_inserted = mass_removed = 0.0;
  last_x = last_y = last_diameter = last_ytop = 0.0;

  interval_steps = 0;
  restart_interval_steps = 0;
  y_top = 0.0;
  y_top_step = -1;
  drain_pending = 0;

  force_reneighbor = 1;
  next_reneighbor = -1;
}

/* ---------------------------------------------------------------------- */

FixSandpileFeed::~FixSandpileFeed()
{
  delete random;
}

/* ----------------------------------------------------------------------
   the keywords after T H seed. Defaults: the paper's feed (diameters
   uniform in [0.8, 1.0], rho0 = 4/pi so that a disc of diameter D has
   mass D^2), the floor's centre x0 = 0 with a +-0.01 offset, drain 2
   below the floor centres, looked for every 100 steps.
------------------------------------------------------------------------- */

void FixSandpileFeed::options(int narg, char **arg)
{
  uniform_flag = 1;
  dlo = 0.8;
  dhi = 1.0;
  first_type = 2;
  density = sandpile::model_areal_density;
  x_release = 0.0;
  x_offset = 0.01;
  drain_level = -2.0;
  drain_every = 100;
  overlap_error = 0;

  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "top") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "fix sandpile/feed: keyword top needs a compute ID");
      id_top = arg[iarg + 1];
      iarg += 2;
    } else if (strcmp(arg[iarg], "diameter") == 0) {
      if (iarg + 2 > narg)
        error->all(
            FLERR,
            "fix sandpile/feed: keyword diameter needs 'uniform lo hi' or 'classes N d1 ... dN'");
      if (strcmp(arg[iarg + 1], "uniform") == 0) {
        if (iarg + 4 > narg)
          error->all(FLERR, "fix sandpile/feed: diameter uniform needs two values lo hi");
        uniform_flag = 1;
        dlo = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        dhi = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
        if (dlo <= 0.0 || dhi < dlo)
          error->all(FLERR, "fix sandpile/feed: diameter uniform {} {}: need 0 < lo <= hi",
                     arg[iarg + 2], arg[iarg + 3]);
        iarg += 4;
      } else if (strcmp(arg[iarg + 1], "classes") == 0) {
        if (iarg + 3 > narg)
          error->all(FLERR, "fix sandpile/feed: diameter classes needs N and N diameters");
        int nclass = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
        if (nclass < 1)
          error->all(FLERR, "fix sandpile/feed: diameter classes N = {} must be >= 1",
                     arg[iarg + 2]);
        if (iarg + 3 + nclass > narg)
          error->all(FLERR, "fix sandpile/feed: diameter classes {} needs {} diameters, got {}",
                     nclass, nclass, narg - iarg - 3);
        uniform_flag = 0;
        class_diameter.clear();
        for (int c = 0; c < nclass; c++) {
          double d = utils::numeric(FLERR, arg[iarg + 3 + c], false, lmp);
          if (d <= 0.0)
            error->all(FLERR, "fix sandpile/feed: diameter of class {} = {} must be > 0", c + 1,
                       arg[iarg + 3 + c]);
          class_diameter.push_back(d);
        }
        iarg += 3 + nclass;
      } else
        error->all(FLERR, "fix sandpile/feed: unknown diameter mode {} (use uniform or classes)",
                   arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "type") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "fix sandpile/feed: keyword type needs a value");
      first_type = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "density") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "fix sandpile/feed: keyword density needs a value");
      density = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (density <= 0.0)
        error->all(FLERR, "fix sandpile/feed: density = {} must be > 0", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "x0") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "fix sandpile/feed: keyword x0 needs a value");
      x_release = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "offset") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "fix sandpile/feed: keyword offset needs a value");
      x_offset = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (x_offset < 0.0)
        error->all(FLERR, "fix sandpile/feed: offset = {} must be >= 0", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "drain") == 0) {
      if (iarg + 3 > narg)
        error->all(FLERR, "fix sandpile/feed: keyword drain needs two values: ylevel Nevery");
      drain_level = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      drain_every = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (drain_every < 1)
        error->all(FLERR, "fix sandpile/feed: drain Nevery = {} must be >= 1", arg[iarg + 2]);
      iarg += 3;
    } else if (strcmp(arg[iarg], "overlap") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR, "fix sandpile/feed: keyword overlap needs a value (warn or error)");
      if (strcmp(arg[iarg + 1], "warn") == 0)
        overlap_error = 0;
      else if (strcmp(arg[iarg + 1], "error") == 0)
        overlap_error = 1;
      else
        error->all(FLERR, "fix sandpile/feed: overlap {} is not warn or error", arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "fix sandpile/feed: unknown keyword {}", arg[iarg]);
  }

  if (id_top.empty())
    error->all(FLERR,
               "fix sandpile/feed: keyword 'top compute-ID' (a compute sandpile/top) is required");
  int last_type = first_type + feed_type_count() - 1;
  if (first_type < 1 || last_type > atom->ntypes)
    error->all(FLERR, "fix sandpile/feed: atom types {}..{} of the fed discs are not in 1..{}",
               first_type, last_type, atom->ntypes);
}

/* ---------------------------------------------------------------------- */

int FixSandpileFeed::setmask()
{
  int mask = 0;
  mask |= PRE_EXCHANGE;
  mask |= END_OF_STEP;
  return mask;
}

/* ----------------------------------------------------------------------
   re-checked at every run: time step, compute and its group, pair cutoff
------------------------------------------------------------------------- */

void FixSandpileFeed::init()
{
  // the feed interval in steps: T must be a whole number of time steps

  double steps = feed_interval / update->dt;
  interval_steps = static_cast<int>(std::lround(steps));
  if (interval_steps < 1 || std::fabs(steps - interval_steps) > 1.0e-6 * steps)
    error->all(
        FLERR,
        "fix sandpile/feed: feed interval T = {} is not a whole number of time steps (dt = {})",
        feed_interval, update->dt);
  if (restart_interval_steps > 0 && interval_steps != restart_interval_steps && comm->me == 0)
    error->warning(FLERR,
                   "fix sandpile/feed: the feed interval is now {} steps (T = {}, dt = {}), the "
                   "restart file's was {} steps",
                   interval_steps, feed_interval, update->dt, restart_interval_steps);
  restart_interval_steps = 0;

  Compute *compute = SandpileLammpsApi::compute_by_id(modify, id_top);
  if (!compute)
    error->all(FLERR, "fix sandpile/feed: compute ID {} (keyword top) does not exist", id_top);
  top = dynamic_cast<ComputeSandpileTop *>(compute);
  if (!top || strcmp(compute->style, "sandpile/top") != 0)
    error->all(FLERR, "fix sandpile/feed: compute {} (keyword top) has style {}, not sandpile/top",
               id_top, compute->style);

  // the fed discs join the fix group; the pile is made of the compute
  // group: with two groups the fed discs would never be in the pile

  if (top->igroup != igroup)
    error->all(FLERR,
               "fix sandpile/feed: group {} of the fix differs from group {} of compute {} "
               "(keyword top); the fed discs must be the discs the compute looks at",
               group->names[igroup], group->names[top->igroup], id_top);

  int nfeed = feed_type_count();
  for (int t = first_type; t < first_type + nfeed; t++)
    if (t > atom->ntypes)
      error->all(FLERR,
                 "fix sandpile/feed: atom type {} of the fed discs exceeds the {} atom types", t,
                 atom->ntypes);

  check_cutoff();
}

/* ----------------------------------------------------------------------
   the pair cutoff must cover the contact of the largest fed disc with the
   largest disc of every type. pair_style granular derives its cutoff from
   the radii present at init and from fixes whose style matches ^pour or
   ^deposit; it does not know about this fix, so a class type that is not
   present yet would get a cutoff too short for contacts. Stop instead.
------------------------------------------------------------------------- */

void FixSandpileFeed::check_cutoff()
{
  if (!force->pair)
    error->all(FLERR, "fix sandpile/feed: requires a pair style (pair_style granular)");
  double **cutsq = force->pair->cutsq;
  if (!cutsq)
    error->all(FLERR, "fix sandpile/feed: pair style {} has no per-type cutoffs",
               force->pair_style);

  // largest radius of each type: present atoms and the discs this fix feeds

  int ntypes = atom->ntypes;
  std::vector<double> rmax = SandpileUtils::largest_radius_per_type(lmp);
  int nfeed = feed_type_count();
  for (int c = 0; c < nfeed; c++) {
    double r = uniform_flag ? 0.5 * dhi : 0.5 * class_diameter[c];
    rmax[first_type + c] = MAX(rmax[first_type + c], r);
  }

  for (int c = 0; c < nfeed; c++) {
    int t = first_type + c;
    for (int j = 1; j <= ntypes; j++) {
      if (rmax[j] <= 0.0) continue;
      double contact = rmax[t] + rmax[j];
      double cut = std::sqrt(cutsq[t][j]);
      if (cut < contact)
        error->all(
            FLERR,
            "fix sandpile/feed: pair cutoff {} for atom types {} {} is shorter than the contact "
            "distance {} of their largest discs; set it explicitly (pair_coeff {} {} ... cutoff "
            "{})",
            cut, t, j, contact, MIN(t, j), MAX(t, j), contact);
    }
  }
}

/* ----------------------------------------------------------------------
   start of a run: put the schedule in place, and measure the top now if
   the first insertion of the run comes at the next step (end_of_step()
   does it in every other case)
------------------------------------------------------------------------- */

void FixSandpileFeed::setup(int /*vflag*/)
{
  anchor_schedule();
  if (next_insert == update->ntimestep + 1) measure_top();
  check_drain();
  schedule();
}

/* ----------------------------------------------------------------------
   the next insertion step at the start of a run. A new feed releases its
   first disc T after the start of its first run. A feed that ran before
   keeps its phase: if the step moved while the fix did not run (minimize
   counts its iterations as steps; reset_timestep refuses a time-dependent
   fix), the schedule moves with it, so the next disc comes as many steps
   after the start of this run as it was due after the end of the last one.
------------------------------------------------------------------------- */

void FixSandpileFeed::anchor_schedule()
{
  bigint now = update->ntimestep;
  if (next_insert < 0)
    next_insert = now + interval_steps;
  else if (last_step >= 0 && now != last_step) {
    bigint moved = next_insert + (now - last_step);
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "fix sandpile/feed: the step moved from {} to {} while this fix did not run; "
                     "the next insertion moves from step {} to {}\n",
                     last_step, now, next_insert, moved);
    next_insert = moved;
  }
  last_step = now;
  if (next_insert <= now)
    error->all(FLERR,
               "fix sandpile/feed: next insertion step {} is not after the current step {}; "
               "the restart file's state does not fit this step",
               next_insert, now);
}

/* ----------------------------------------------------------------------
   the top is measured at the end of the step before an insertion: then
   owned and ghost positions agree, so the contact test of the compute is
   exact. The release happens one step (dt) later.
------------------------------------------------------------------------- */

void FixSandpileFeed::end_of_step()
{
  last_step = update->ntimestep;
  if (update->ntimestep == next_insert - 1) measure_top();
  check_drain();
  schedule();
}

/* ----------------------------------------------------------------------
   at the end of the step before a drain step: is there anything to drain?
   Only then is a reneighboring forced for it (a forced reneighboring costs
   a neighbor list build; the pile mostly has nothing below the floor).
------------------------------------------------------------------------- */

void FixSandpileFeed::check_drain()
{
  drain_pending = 0;
  if ((update->ntimestep + 1) % drain_every != 0) return;
  double **x = atom->x;
  int *mask = atom->mask;
  int below = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && x[i][1] < drain_level) {
      below = 1;
      break;
    }
  MPI_Allreduce(&below, &drain_pending, 1, MPI_INT, MPI_MAX, world);
}

/* ----------------------------------------------------------------------
   invoke the compute the way fix ave/time does: clear the invocation
   flags, compute once, and tell the computes that need it when we come
   back
------------------------------------------------------------------------- */

void FixSandpileFeed::measure_top()
{
  modify->clearstep_compute();
  y_top = top->measure_y_top();
  y_top_step = update->ntimestep;
  modify->addstep_compute(next_insert + interval_steps - 1);
}

/* ----------------------------------------------------------------------
   insertion and drain both change the atom arrays: they happen here, on
   steps for which next_reneighbor forces a reneighboring
------------------------------------------------------------------------- */

void FixSandpileFeed::pre_exchange()
{
  if (next_reneighbor != update->ntimestep) return;

  // first clear the ghosts and the atom map, as Comm::exchange() will (and
  // fix deposit, fix evaporate do): a new disc is written over the first
  // ghost, and the map must not map old ghosts, of removed discs too

  if (atom->map_style != Atom::MAP_NONE) atom->map_clear();
  atom->nghost = 0;
  atom->avec->clear_bonus();

  if (drain_pending) drain();
  drain_pending = 0;
  if (update->ntimestep == next_insert) {
    // setup() or end_of_step() of the step before measured the top
    if (y_top_step != next_insert - 1)
      error->all(FLERR,
                 "fix sandpile/feed: the top was measured at step {}, not at step {} before the "
                 "insertion (a bug of the fix)",
                 y_top_step, next_insert - 1);
    insert_disc();
    next_insert += interval_steps;
  }

  // the map of the owned atoms, for other fixes before the exchange

  if (atom->map_style != Atom::MAP_NONE) {
    atom->map_init();
    atom->map_set();
  }
  schedule();
}

/* ---------------------------------------------------------------------- */

void FixSandpileFeed::schedule()
{
  next_reneighbor = drain_pending ? MIN(next_insert, update->ntimestep + 1) : next_insert;
}

/* ----------------------------------------------------------------------
   insert one disc: the random numbers are drawn on every rank, the disc is
   created on the one rank whose subdomain holds the release point
------------------------------------------------------------------------- */

void FixSandpileFeed::insert_disc()
{
  Disc disc = draw_disc();
  place_in_box(disc);
  check_overlap(disc);
  bool mine = owns_release_point(disc);

  find_maxid();
  if (maxtag_all >= MAXTAGINT)
    error->all(FLERR, "fix sandpile/feed: new atom ID exceeds the largest allowed ID");
  maxtag_all++;
  if (mine) create_disc(disc, maxtag_all);
  atom->natoms += 1;

  ninserted++;
  mass_inserted += disc.mass;
  last_x = disc.x[0];
  last_y = disc.x[1];
  last_diameter = disc.diameter;
  last_ytop = y_top;
}

/* ----------------------------------------------------------------------
   the next disc from the random stream, released y_top + H high
------------------------------------------------------------------------- */

FixSandpileFeed::Disc FixSandpileFeed::draw_disc()
{
  // two numbers per disc whatever the mode, so the stream stays aligned:
  // u1 picks the diameter (or its class, each with probability 1/N),
  // u2 the release offset

  double u1 = random->uniform();
  double u2 = random->uniform();

  Disc disc;
  if (uniform_flag) {
    disc.type = first_type;
    disc.diameter = dlo + u1 * (dhi - dlo);
  } else {
    int nclass = static_cast<int>(class_diameter.size());
    int c = MIN(static_cast<int>(u1 * nclass), nclass - 1);
    disc.type = first_type + c;
    disc.diameter = class_diameter[c];
  }
  disc.radius = 0.5 * disc.diameter;

  // 2D: area density, m = rho0 pi r^2 (rho0 = 4/pi gives m = D^2);
  // a disc's moment of inertia m r^2 / 2 is what fix nve/sphere disc uses

  disc.mass = sandpile::disc_mass(disc.radius, density);

  // release point: a disc released exactly at x = 0 onto a disc exactly at
  // x = 0 feels only vertical forces and the column never falls, hence the
  // small offset uniform in [-dx, dx]

  disc.x[0] = x_release + x_offset * (2.0 * u2 - 1.0);
  disc.x[1] = y_top + release_height;
  disc.x[2] = 0.0;
  disc.image = ((imageint)IMGMAX << IMG2BITS) | ((imageint)IMGMAX << IMGBITS) | IMGMAX;
  return disc;
}

/* ----------------------------------------------------------------------
   a release point outside the box is fine along shrink-wrapped
   boundaries (the box grows at the next reneighboring), wrapped along
   periodic ones, and an error along fixed ones
------------------------------------------------------------------------- */

void FixSandpileFeed::place_in_box(Disc &disc)
{
  double *boxlo = domain->boxlo;
  double *boxhi = domain->boxhi;
  domain->remap(disc.x, disc.image);
  for (int d = 0; d < 2; d++) {
    if (domain->periodicity[d]) continue;
    bool outside = disc.x[d] < boxlo[d] || disc.x[d] >= boxhi[d];
    bool shrink = domain->boundary[d][0] >= 2 && domain->boundary[d][1] >= 2;
    if (outside && !shrink)
      error->all(FLERR,
                 "fix sandpile/feed: release point ({}, {}) is outside the box along {} and that "
                 "boundary is fixed; use a shrink-wrapped boundary (m) or a larger box",
                 disc.x[0], disc.x[1], d == 0 ? "x" : "y");
  }
}

/* ----------------------------------------------------------------------
   overlap with an existing disc (of any group): never silent. Each atom
   is owned by one rank, so the owned atoms of all ranks cover all discs.
------------------------------------------------------------------------- */

void FixSandpileFeed::check_overlap(const Disc &disc)
{
  double **x = atom->x;
  double *rad = atom->radius;
  int nlocal = atom->nlocal;
  int overlap = 0;
  for (int i = 0; i < nlocal; i++)
    if (sandpile::touches(disc.x[0], disc.x[1], disc.radius, x[i][0], x[i][1], rad[i])) overlap = 1;
  int overlap_all;
  MPI_Allreduce(&overlap, &overlap_all, 1, MPI_INT, MPI_MAX, world);
  if (!overlap_all) return;

  noverlap++;
  if (overlap_error)
    error->all(FLERR,
               "fix sandpile/feed: the disc released at step {} at ({}, {}) overlaps an existing "
               "disc (y_top = {}, H = {})",
               update->ntimestep, disc.x[0], disc.x[1], y_top, release_height);
  else if (comm->me == 0)
    error->warning(FLERR,
                   "fix sandpile/feed: the disc released at step {} at ({}, {}) overlaps an "
                   "existing disc (y_top = {}, H = {}); inserted anyway",
                   update->ntimestep, disc.x[0], disc.x[1], y_top, release_height);
}

/* ----------------------------------------------------------------------
   the owner: the rank whose subdomain [sublo, subhi) holds the point; the
   ranks at the box faces also own what lies beyond them (shrink-wrapped)
------------------------------------------------------------------------- */

bool FixSandpileFeed::owns_release_point(const Disc &disc)
{
  double *boxlo = domain->boxlo;
  double *boxhi = domain->boxhi;
  double *sublo = domain->sublo;
  double *subhi = domain->subhi;
  int mine = 1;
  for (int d = 0; d < 2; d++) {
    bool above_lo = disc.x[d] >= sublo[d] || sublo[d] == boxlo[d];
    bool below_hi = disc.x[d] < subhi[d] || (subhi[d] == boxhi[d] && disc.x[d] >= boxhi[d]);
    if (!above_lo || !below_hi) mine = 0;
  }
  int owners;
  MPI_Allreduce(&mine, &owners, 1, MPI_INT, MPI_SUM, world);
  if (owners != 1)
    error->all(FLERR, "fix sandpile/feed: release point ({}, {}) is owned by {} ranks, not one",
               disc.x[0], disc.x[1], owners);
  return mine != 0;
}

/* ----------------------------------------------------------------------
   maxtag_all = the largest atom ID present or ever given to a fed disc.
   A disc that drained takes its ID with it: counting on from the largest
   ID present (as fix deposit does by default) would give it again, and
   top_id or a dump sorted by ID would confuse two discs. The running
   maximum is part of the restart state.
------------------------------------------------------------------------- */

void FixSandpileFeed::find_maxid()
{
  tagint *tag = atom->tag;
  int nlocal = atom->nlocal;
  tagint max = 0;
  for (int i = 0; i < nlocal; i++) max = MAX(max, tag[i]);
  tagint max_all;
  MPI_Allreduce(&max, &max_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  maxtag_all = MAX(maxtag_all, max_all);
}

/* ----------------------------------------------------------------------
   the disc as a new owned atom of this rank, at rest
------------------------------------------------------------------------- */

void FixSandpileFeed::create_disc(const Disc &disc, tagint tag)
{
  double coord[3] = {disc.x[0], disc.x[1], disc.x[2]};
  atom->avec->create_atom(disc.type, coord);
  int n = atom->nlocal - 1;
  atom->tag[n] = tag;
  atom->mask[n] = 1 | groupbit;
  atom->image[n] = disc.image;
  atom->radius[n] = disc.radius;
  atom->rmass[n] = disc.mass;
  for (int d = 0; d < 3; d++) {
    atom->v[n][d] = 0.0;
    atom->omega[n][d] = 0.0;
  }
  modify->create_attribute(n);
}

/* ----------------------------------------------------------------------
   remove the discs of the group below the drain level (they ran off the
   floor edges); inserted = present + removed holds at every step
------------------------------------------------------------------------- */

void FixSandpileFeed::drain()
{
  double **x = atom->x;
  int *mask = atom->mask;
  double *rmass = atom->rmass;
  AtomVec *avec = atom->avec;

  // delete in reverse order so no disc marked for removal is copied over
  // one not yet looked at

  bigint nlocal_removed = 0;
  double mass_local = 0.0;
  for (int i = atom->nlocal - 1; i >= 0; i--) {
    if ((mask[i] & groupbit) && x[i][1] < drain_level) {
      mass_local += rmass[i];
      avec->copy(atom->nlocal - 1, i, 1);
      atom->nlocal--;
      nlocal_removed++;
    }
  }

  bigint nremoved_now;
  double mass_now;
  MPI_Allreduce(&nlocal_removed, &nremoved_now, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&mass_local, &mass_now, 1, MPI_DOUBLE, MPI_SUM, world);
  atom->natoms -= nremoved_now;
  nremoved += nremoved_now;
  mass_removed += mass_now;
}

/* ---------------------------------------------------------------------- */

double FixSandpileFeed::compute_scalar()
{
  return static_cast<double>(ninserted);
}

/* ----------------------------------------------------------------------
   1 inserted, 2 removed, 3 overlaps at release, 4 next insertion step,
   5-6 last release point x y, 7 its diameter, 8 the y_top it used,
   9 mass inserted, 10 mass removed
------------------------------------------------------------------------- */

double FixSandpileFeed::compute_vector(int n)
{
  switch (n) {
  case OUT_INSERTED:
    return static_cast<double>(ninserted);
  case OUT_REMOVED:
    return static_cast<double>(nremoved);
  case OUT_OVERLAPS:
    return static_cast<double>(noverlap);
  case OUT_NEXT_STEP:
    return static_cast<double>(next_insert);
  case OUT_LAST_X:
    return last_x;
  case OUT_LAST_Y:
    return last_y;
  case OUT_LAST_DIAMETER:
    return last_diameter;
  case OUT_LAST_YTOP:
    return last_ytop;
  case OUT_MASS_INSERTED:
    return mass_inserted;
  case OUT_MASS_REMOVED:
    return mass_removed;
  default:
    return 0.0;
  }
}

/* ----------------------------------------------------------------------
   restart state: generator state, schedule, atom-ID counter, counters,
   and the settings. A run split by write_restart/read_restart inserts the
   same discs (IDs included) at the same steps as the unsplit run.
------------------------------------------------------------------------- */

void FixSandpileFeed::write_restart(FILE *fp)
{
  std::vector<double> list;
  list.push_back(-RESTART_VERSION);
  list.push_back(random->state());
  list.push_back(ubuf(next_insert).d);
  list.push_back(ubuf(ninserted).d);
  list.push_back(ubuf(nremoved).d);
  list.push_back(ubuf(noverlap).d);
  list.push_back(mass_inserted);
  list.push_back(mass_removed);
  list.push_back(last_x);
  list.push_back(last_y);
  list.push_back(last_diameter);
  list.push_back(last_ytop);
  list.push_back(ubuf(update->ntimestep).d);
  list.push_back(ubuf(interval_steps).d);
  list.push_back(ubuf(last_step).d);
  list.push_back(ubuf(maxtag_all).d);
  std::vector<double> now = settings();
  list.insert(list.end(), now.begin(), now.end());

  if (comm->me == 0) {
    int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

/* ----------------------------------------------------------------------
   the state of a fix with this ID in the restart file (called right after
   the constructor, so the command's settings are known). Version 1 has no
   version entry, no atom-ID counter (IDs then continue from the largest
   present) and no settings to compare.
------------------------------------------------------------------------- */

void FixSandpileFeed::restart(char *buf)
{
  auto list = reinterpret_cast<double *>(buf);
  int version = list[0] > 0.0 ? 1 : static_cast<int>(-list[0]);
  if (version != 1 && version != RESTART_VERSION)
    error->all(FLERR,
               "fix sandpile/feed: the restart file holds version {} of the state of fix {}; this "
               "plugin reads versions 1 to {}",
               version, id, RESTART_VERSION);

  int n = version == 1 ? 0 : 1;
  int random_state = static_cast<int>(list[n++]);
  next_insert = (bigint)ubuf(list[n++]).i;
  ninserted = (bigint)ubuf(list[n++]).i;
  nremoved = (bigint)ubuf(list[n++]).i;
  noverlap = (bigint)ubuf(list[n++]).i;
  mass_inserted = list[n++];
  mass_removed = list[n++];
  last_x = list[n++];
  last_y = list[n++];
  last_diameter = list[n++];
  last_ytop = list[n++];
  bigint ntimestep_restart = (bigint)ubuf(list[n++]).i;
  restart_interval_steps = static_cast<int>(ubuf(list[n++]).i);
  if (version == 1) {
    last_step = ntimestep_restart;
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "fix sandpile/feed: the restart file holds the version-1 state of fix {} (no "
                     "settings to compare, atom IDs continue from the largest present)\n",
                     id);
  } else {
    last_step = (bigint)ubuf(list[n++]).i;
    maxtag_all = (tagint)ubuf(list[n++]).i;
    compare_settings(&list[n]);
  }

  if (ntimestep_restart != update->ntimestep)
    error->all(FLERR,
               "fix sandpile/feed: restart file is from step {}, the current step is {}; "
               "do not reset the time step when restarting this fix",
               ntimestep_restart, update->ntimestep);
  random->reset(random_state);
}

/* ----------------------------------------------------------------------
   the settings of the command, as restart files hold them: seed, T, H,
   diameter mode, lo, hi, N, N class diameters, type, density, x0,
   offset, drain ylevel, drain Nevery, overlap
------------------------------------------------------------------------- */

std::vector<double> FixSandpileFeed::settings() const
{
  std::vector<double> s = {static_cast<double>(seed),
                           feed_interval,
                           release_height,
                           static_cast<double>(uniform_flag),
                           dlo,
                           dhi,
                           static_cast<double>(class_diameter.size())};
  s.insert(s.end(), class_diameter.begin(), class_diameter.end());
  s.push_back(first_type);
  s.push_back(density);
  s.push_back(x_release);
  s.push_back(x_offset);
  s.push_back(drain_level);
  s.push_back(drain_every);
  s.push_back(overlap_error);
  return s;
}

/* ----------------------------------------------------------------------
   the settings as the command's keywords and values, one text per
   keyword (T, H, seed named as in the documentation)
------------------------------------------------------------------------- */

static std::vector<std::string> settings_text(const double *s)
{
  std::vector<std::string> text;
  int n = 0;
  text.push_back(fmt::format("seed {}", static_cast<int>(s[n++])));
  text.push_back(fmt::format("T {}", s[n++]));
  text.push_back(fmt::format("H {}", s[n++]));
  int uniform = static_cast<int>(s[n++]);
  double lo = s[n++], hi = s[n++];
  int nclass = static_cast<int>(s[n++]);
  std::string diameter = uniform ? fmt::format("diameter uniform {} {}", lo, hi)
                                 : fmt::format("diameter classes {}", nclass);
  for (int c = 0; c < nclass; c++, n++)
    if (!uniform) diameter += fmt::format(" {}", s[n]);
  text.push_back(diameter);
  text.push_back(fmt::format("type {}", static_cast<int>(s[n++])));
  text.push_back(fmt::format("density {}", s[n++]));
  text.push_back(fmt::format("x0 {}", s[n++]));
  text.push_back(fmt::format("offset {}", s[n++]));
  double ylevel = s[n++];
  text.push_back(fmt::format("drain {} {}", ylevel, static_cast<int>(s[n++])));
  text.push_back(fmt::format("overlap {}", s[n++] != 0.0 ? "error" : "warn"));
  return text;
}

/* ----------------------------------------------------------------------
   the same fix ID continues the restart file's feed with the command's
   settings: say which differ from those the file was written with
------------------------------------------------------------------------- */

void FixSandpileFeed::compare_settings(const double *restart_settings)
{
  std::vector<std::string> before = settings_text(restart_settings);
  std::vector<std::string> now = settings_text(settings().data());
  std::string changed;
  for (std::size_t k = 0; k < now.size(); k++) {
    if (before[k] == now[k]) continue;
    std::string keyword = now[k].substr(0, now[k].find(' '));
    if (!changed.empty()) changed += ", ";
    changed += fmt::format("{} (now {})", before[k], now[k].substr(keyword.size() + 1));
  }
  if (!changed.empty() && comm->me == 0)
    error->warning(FLERR,
                   "fix sandpile/feed: fix {} continues the state of the restart file, which was "
                   "written with other settings: {}; the restart file's random stream and next "
                   "insertion step go on with this command's settings (define the fix with "
                   "another ID to start a fresh feed)",
                   id, changed);
}

/* ---------------------------------------------------------------------- */

double FixSandpileFeed::memory_usage()
{
  return static_cast<double>(class_diameter.capacity()) * sizeof(double);
}

/* ---------------------------------------------------------------------- */

int FixSandpileFeed::feed_type_count() const
{
  return uniform_flag ? 1 : static_cast<int>(class_diameter.size());
}
