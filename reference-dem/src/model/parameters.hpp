// Every parameter of a reference-DEM run in one struct. The physics helpers of the contact
// (restitution <-> damping, collision time -> time step) are in contact/spring_dashpot.hpp.
//
// Units (SPEC section 1): largest diameter d = 1, mass of a disc of diameter d m = 1, g = 1.
// A disc of diameter D has mass D^2 (rho0 = 4/pi) and moment of inertia I = m r^2 / 2.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sandpile::dem {

// The paper's floor: 80 fixed discs, the default of Parameters::floor_discs. LAMMPS's input
// (inputs/sandpile.in, variable floor) and the workflow (workflow/scripts/naming.py, FLOOR:
// a setup on this floor has no _w<floor> in its name) keep the same default.
inline constexpr int paper_floor_discs = 80;

// Any invalid configuration value: the message names the key and the problem.
class ConfigError : public std::runtime_error {
public:
  using runtime_error::runtime_error;
};

enum class Mode {
  paper,  // SPEC section 2: m_r-scaled spring-dashpot, AB2 (first step Euler), torque arm r_i
  lammps, // pair_style granular hooke/mass_velocity/linear_history/limit_damping, fix nve/sphere
};

enum class CoulombRule {
  freeze,        // paper, read literally: du_t/dt = -slip * Theta(mu|Fn| - |Ft|)
  truncate,      // Cundall-Strack: |Ft| is cut back to mu|Fn| (what LAMMPS does)
  freeze_growth, // the literal Theta applied to the growth of |u_t| only: a spring at or above
                 // the limit is held, but relaxes as soon as the slip reverses
};

enum class DiameterDistribution {
  classes,    // K classes at the bin centres of [d_min, d_max], equal probability
  continuous, // uniform in [d_min, d_max]
};

enum class DiscOrder {
  insertion, // the mobile discs stay in the order they were inserted
  spatial,   // renumbered in rows of unit cells at every list build (state/population.hpp)
};

enum class RebuildRule {
  global, // the two largest displacements since the build against the skin
  local,  // each disc that moved more than skin/2 against the discs near it (verlet_list.hpp)
};

struct Parameters {
  // --- model ---------------------------------------------------------------------------
  Mode mode = Mode::paper;
  CoulombRule coulomb = CoulombRule::truncate; // paper mode only; lammps mode always truncates
  double k_n = 1.0e4; // normal spring per unit reduced mass (k_n m_r is the spring constant)
  double k_t = 2.0e3; // tangential spring per unit reduced mass
  double eta = 1.0e2; // normal damping per unit reduced mass
  double mu = 0.5;    // Coulomb friction coefficient
  double gravity = 1.0;
  double gravity_angle = 0.0; // direction of g, radians from -y towards +x (0: straight down)
  double dt = 1.0e-3;

  // --- experiment ----------------------------------------------------------------------
  // diameter 1, mass 1, centres y = 0, x = -39.5 ... 39.5 for the paper's 80
  int floor_discs = paper_floor_discs;
  double feed_interval = 2.0;   // T; 0 switches feeding off
  double drop_height = 20.0;    // H: release at y_top + H
  double release_x = 0.0;       // x0
  double release_jitter = 0.01; // release x = x0 + uniform in [-jitter, jitter]
  DiameterDistribution diameters = DiameterDistribution::classes;
  int classes = 10;
  double d_min = 0.8;
  double d_max = 1.0;
  double removal_y = -2.0;       // discs with y below this are removed and counted
  double strip_half_width = 1.0; // K_l: x < -w, K_r: x > w
  double duration = 100.0;       // simulated time of this run
  double transient = 0.0;        // no samples are recorded for t <= transient
  double top_interval = 1.0;     // x_top sampling interval
  double energy_interval = 0.1;  // K_l, K_r sampling interval
  std::uint64_t seed = 1;

  // --- numerics (do not change the physics) ----------------------------------------------
  double skin = 0.3; // Verlet-list skin
  // The order of the discs in memory. It decides the order in which a disc's contact forces are
  // summed, so the two orders' trajectories part in the last bits and then as any chaotic
  // system's do; their statistics are the same (docs/performance-log.md).
  DiscOrder disc_order = DiscOrder::insertion;
  // When the pair list is rebuilt (neighbor/verlet_list.hpp); like the order, it decides the
  // order of the sums from the rebuild on, not the physics.
  RebuildRule rebuild_rule = RebuildRule::local;

  // --- files and run control -------------------------------------------------------------
  std::string output = "sandpile";  // series go to <output>.top.txt, <output>.energy.txt, .h5
  std::string formats = "txt,h5";   // any of txt, h5
  std::string initial;              // start from this state (text state file or checkpoint)
  std::string save_state;           // write the final pile here (a saved pile, for --initial)
  std::string write_final;          // write the final disc state as text here
  std::string write_lammps_data;    // write the final state as a LAMMPS data file here
  std::string checkpoint;           // checkpoint file (written every checkpoint_interval)
  double checkpoint_interval = 0.0; // simulated time between checkpoints; 0 = off
  std::string restart;              // resume from this checkpoint (or a carried one)
  std::string carry;          // with every checkpoint, a compact copy to move the run elsewhere
  std::string dump;           // LAMMPS-style snapshot file (empty: none)
  double dump_interval = 0.0; // simulated time between snapshots; 0 = off
  int progress = -1;          // -1 auto (stderr is a terminal), 0 off, 1 on

  // Throws ConfigError naming the first inconsistent value.
  void validate() const;

  // Number of steps in an interval that must be a whole number of steps; throws ConfigError
  // naming `key` if it is not (relative tolerance 1e-9).
  long steps_in(double interval, const char *key) const;

  // Set one value from text, by key (the same keys as the command line and config files,
  // e.g. "feed_interval" or its alias "T"). Throws ConfigError on an unknown key or a value
  // that does not parse.
  void set(const std::string &key, const std::string &value);
  // All keys with their current values as text, in a fixed order (written into series files
  // and checkpoints).
  std::vector<std::pair<std::string, std::string>> to_pairs() const;
  // The keys that change the trajectory (a checkpoint must match these on restart).
  static bool is_physics_key(const std::string &key);
  // What the command line and --help need to know of a key: its name, its short alias (may
  // be empty), the placeholder of its value in --help ("NUM", "N", "FILE", "MODE") and
  // its meaning, in the fixed order of to_pairs.
  struct KeyInfo {
    std::string name, alias, value, help;
  };
  static std::vector<KeyInfo> key_infos();

  std::string contact_law_name() const;
  std::string integrator_name() const;
};

const char *to_string(Mode m);
const char *to_string(CoulombRule c);
const char *to_string(DiameterDistribution d);
const char *to_string(DiscOrder o);
const char *to_string(RebuildRule r);

// The disc's mass and moment of inertia: sandpile/disc.hpp.
inline double reduced_mass(double m_i, double m_j)
{
  return m_i * m_j / (m_i + m_j);
}

} // namespace sandpile::dem
