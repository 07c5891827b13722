/* -*- c++ -*- ----------------------------------------------------------
   sandpile-top: LAMMPS plugin for the sandpile of C. Urabe,
   J. Phys. Soc. Jpn. 74, 2475 (2005).

   fix sandpile/feed: every T time units one disc, at rest, released at
   x = x0 (+ a small random offset) and y = y_top + H above the top of
   the pile (compute sandpile/top); discs below a drain level are removed.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_SANDPILE_FEED_H
#define LMP_FIX_SANDPILE_FEED_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixSandpileFeed : public Fix {
public:
  FixSandpileFeed(class LAMMPS *, int, char **);
  ~FixSandpileFeed() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void pre_exchange() override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

private:
  // parameters (constructor)
  double feed_interval;               // T, time units between insertions
  double release_height;              // H, release height above the top of the pile
  int seed;                           // seed of the Park-Miller generator
  std::string id_top;                 // ID of the compute sandpile/top that defines y_top
  int uniform_flag;                   // 1: diameter uniform in [dlo, dhi]; 0: diameter classes
  double dlo, dhi;                    // uniform diameter range
  std::vector<double> class_diameter; // diameter of each class (classes mode)
  int first_type;                     // atom type of the uniform discs / of class 1
  double density;                     // area mass density rho0: m = rho0 pi r^2
  double x_release;                   // x0
  double x_offset;                    // release x = x0 + uniform[-x_offset, x_offset]
  double drain_level;                 // discs of the group below this y are removed
  int drain_every;                    // drain check every this many steps
  int overlap_error;                  // 1: overlap at the release point is an error, 0: a warning

  // state (goes into restart files)
  class RanPark *random;
  bigint next_insert; // step of the next insertion (-1: before the first run)
  bigint last_step;   // step at the end of the last run of this fix (-1: none yet)
  tagint maxtag_all;  // largest atom ID present or given to a fed disc so far
  bigint ninserted, nremoved, noverlap;
  double mass_inserted, mass_removed;
  double last_x, last_y, last_diameter, last_ytop;

  // per run
  int interval_steps;         // T / dt
  int restart_interval_steps; // T / dt of the feed in the restart file (0: none to compare)
  class ComputeSandpileTop *top;
  double y_top;      // top of the pile measured at the end of step next_insert-1
  bigint y_top_step; // step at which y_top was measured (-1: never)
  int drain_pending; // 1: discs below the drain level, remove them at the next step

  // one fed disc, from the random numbers to the atom
  struct Disc {
    int type;
    double diameter, radius, mass;
    double x[3];
    imageint image;
  };

  void options(int, char **);
  void check_cutoff();
  int feed_type_count() const;

  void anchor_schedule();
  void schedule();
  void measure_top();
  void check_drain();

  // insert_disc() does these, in this order
  void insert_disc();
  Disc draw_disc();
  void place_in_box(Disc &);
  void check_overlap(const Disc &);
  bool owns_release_point(const Disc &);
  void find_maxid();
  void create_disc(const Disc &, tagint);

  void drain();

  std::vector<double> settings() const;
  void compare_settings(const double *);
};

} // namespace LAMMPS_NS

#endif
