// The parameters of a run: names, defaults, checks and their text form.
#include "model/parameters.hpp"

#include <sandpile/number.hpp>

#include "model/spring_dashpot.hpp"

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace sandpile::dem {

namespace {

// Most steps an interval may hold: step counts are converted to and from doubles (times), which
// hold every integer only up to 2^53; a larger count would also overflow a long in steps_in.
constexpr double max_steps = 9007199254740992.0; // 2^53

double parse_double(const std::string &key, const std::string &text)
{
  double value = 0.0;
  const char *first = text.data();
  const char *last = first + text.size();
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || text.empty())
    throw ConfigError(key + ": '" + text + "' is not a number");
  if (!std::isfinite(value)) throw ConfigError(key + ": '" + text + "' is not finite");
  return value;
}

long long parse_integer(const std::string &key, const std::string &text)
{
  long long value = 0;
  const char *first = text.data();
  const char *last = first + text.size();
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || text.empty())
    throw ConfigError(key + ": '" + text + "' is not an integer");
  return value;
}

struct Key {
  const char *name;
  const char *alias; // may be empty
  bool physics;      // changes the trajectory
  const char *help;
  const char *value; // placeholder of the value in --help
  std::function<void(Parameters &, const std::string &, const std::string &)> set;
  std::function<std::string(const Parameters &)> get;
};

#define SPD_DOUBLE(field)                                                                          \
  "NUM",                                                                                           \
      [](Parameters &p, const std::string &k, const std::string &v) {                              \
        p.field = parse_double(k, v);                                                              \
      },                                                                                           \
      [](const Parameters &p) { return format_number(p.field); }
// The names of an enumeration's values, in the order error messages list them.
template <class E> struct Name {
  const char *text;
  E value;
};
constexpr Name<Mode> mode_names[] = {{"paper", Mode::paper}, {"lammps", Mode::lammps}};
constexpr Name<CoulombRule> coulomb_names[] = {{"freeze", CoulombRule::freeze},
                                               {"truncate", CoulombRule::truncate},
                                               {"freeze-growth", CoulombRule::freeze_growth}};
constexpr Name<DiameterDistribution> diameter_names[] = {
    {"classes", DiameterDistribution::classes}, {"continuous", DiameterDistribution::continuous}};
constexpr Name<DiscOrder> disc_order_names[] = {{"insertion", DiscOrder::insertion},
                                                {"spatial", DiscOrder::spatial}};
constexpr Name<RebuildRule> rebuild_rule_names[] = {{"local", RebuildRule::local},
                                                    {"global", RebuildRule::global}};

template <class E, std::size_t N>
E parse_name(const std::string &key, const std::string &text, const Name<E> (&names)[N])
{
  std::string all;
  for (const Name<E> &n : names) {
    if (text == n.text) return n.value;
    all += (all.empty() ? "" : ", ") + std::string(n.text);
  }
  throw ConfigError(key + ": '" + text + "' is not one of " + all);
}

template <class E, std::size_t N> const char *name_of(E value, const Name<E> (&names)[N])
{
  for (const Name<E> &n : names)
    if (n.value == value) return n.text;
  return "?";
}

#define SPD_CHOICE(field, names)                                                                   \
  [](Parameters &p, const std::string &k, const std::string &v) {                                  \
    p.field = parse_name(k, v, names);                                                             \
  },                                                                                               \
      [](const Parameters &p) { return std::string(name_of(p.field, names)); }
#define SPD_STRING(field, placeholder)                                                             \
  placeholder, [](Parameters &p, const std::string &, const std::string &v) { p.field = v; },      \
      [](const Parameters &p) { return p.field; }

const std::vector<Key> &keys()
{
  static const std::string floor_help =
      "number of fixed floor discs, diameter 1, centred on x = 0 (" +
      std::to_string(paper_floor_discs) + ")";
  static const std::vector<Key> table = {
      {"mode", "", true, "paper | lammps: contact law and integrator (default paper)", "MODE",
       SPD_CHOICE(mode, mode_names)},
      {"coulomb", "", true,
       "truncate | freeze | freeze-growth: paper mode's Coulomb rule (default truncate, "
       "Cundall-Strack; freeze is the paper's literal rule, which holds no pile together)",
       "RULE", SPD_CHOICE(coulomb, coulomb_names)},
      {"k_n", "", true, "normal spring constant per unit reduced mass (1e4)", SPD_DOUBLE(k_n)},
      {"k_t", "", true, "tangential spring constant per unit reduced mass (2e3)", SPD_DOUBLE(k_t)},
      {"eta", "", true, "normal damping per unit reduced mass (1e2)", SPD_DOUBLE(eta)},
      {"mu", "", true, "Coulomb friction coefficient (0.5)", SPD_DOUBLE(mu)},
      {"gravity", "", true, "gravitational acceleration along -y (1)", SPD_DOUBLE(gravity)},
      {"gravity_angle", "", true, "direction of g in radians from -y towards +x (0)",
       SPD_DOUBLE(gravity_angle)},
      {"dt", "", true, "time step (1e-3)", SPD_DOUBLE(dt)},
      {"floor_discs", "", true, floor_help.c_str(), "N",
       [](Parameters &p, const std::string &k, const std::string &v) {
         long long n = parse_integer(k, v);
         if (n < 0 || n > 1000000) throw ConfigError(k + ": " + v + " is out of range");
         p.floor_discs = static_cast<int>(n);
       },
       [](const Parameters &p) { return std::to_string(p.floor_discs); }},
      {"feed_interval", "T", true, "time between fed discs, T (2); 0 = no feeding",
       SPD_DOUBLE(feed_interval)},
      {"drop_height", "H", true, "release height above the top, H (20)", SPD_DOUBLE(drop_height)},
      {"release_x", "", true, "release x centre x0 (0)", SPD_DOUBLE(release_x)},
      {"release_jitter", "", true,
       "release x = x0 + uniform in [-jitter, jitter] (0.01; 0 allowed)",
       SPD_DOUBLE(release_jitter)},
      {"diameters", "", true, "classes | continuous: diameter distribution (classes)", "KIND",
       SPD_CHOICE(diameters, diameter_names)},
      {"classes", "", true, "number of diameter classes K (10)", "N",
       [](Parameters &p, const std::string &k, const std::string &v) {
         long long n = parse_integer(k, v);
         if (n < 1 || n > 1000) throw ConfigError(k + ": " + v + " is not in 1..1000");
         p.classes = static_cast<int>(n);
       },
       [](const Parameters &p) { return std::to_string(p.classes); }},
      {"d_min", "", true, "smallest fed diameter (0.8)", SPD_DOUBLE(d_min)},
      {"d_max", "", true, "largest fed diameter (1.0)", SPD_DOUBLE(d_max)},
      {"removal_y", "", true, "discs below this y are removed and counted (-2)",
       SPD_DOUBLE(removal_y)},
      {"strip_half_width", "", false, "K_l uses x < -w, K_r x > w (1)",
       SPD_DOUBLE(strip_half_width)},
      {"duration", "", false, "simulated time of the run (100)", SPD_DOUBLE(duration)},
      {"transient", "", false, "no samples for t <= transient (0)", SPD_DOUBLE(transient)},
      {"top_interval", "", false, "x_top sampling interval (1)", SPD_DOUBLE(top_interval)},
      {"energy_interval", "", false, "K_l, K_r sampling interval (0.1)",
       SPD_DOUBLE(energy_interval)},
      {"seed", "", true, "random seed (1)", "N",
       [](Parameters &p, const std::string &k, const std::string &v) {
         if (!v.empty() && v[0] == '-') throw ConfigError(k + ": '" + v + "' is negative");
         std::uint64_t s = 0;
         auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), s);
         if (ec != std::errc() || ptr != v.data() + v.size() || v.empty())
           throw ConfigError(k + ": '" + v + "' is not a non-negative integer");
         p.seed = s;
       },
       [](const Parameters &p) { return std::to_string(p.seed); }},
      {"skin", "", false, "Verlet-list skin (0.3); numerics only", SPD_DOUBLE(skin)},
      {"disc_order", "", false,
       "insertion | spatial: the discs' order in memory, spatial = renumbered in rows at every "
       "list build (default insertion); numerics only",
       "ORDER", SPD_CHOICE(disc_order, disc_order_names)},
      {"rebuild_rule", "", false,
       "local | global: when the pair list is rebuilt, local = an unlisted pair's two "
       "displacements reach its gap, global = the two largest displacements reach the skin "
       "(default local; the campaigns in results/ ran with global); numerics only",
       "RULE", SPD_CHOICE(rebuild_rule, rebuild_rule_names)},
      {"output", "o", false, "series prefix: <prefix>.top.txt, .energy.txt, .top.h5, ...",
       SPD_STRING(output, "PREFIX")},
      {"formats", "", false, "comma-separated subset of txt,h5 (txt,h5)",
       SPD_STRING(formats, "LIST")},
      {"initial", "", false, "start from this state file or checkpoint",
       SPD_STRING(initial, "FILE")},
      {"save_state", "", false,
       "write the final pile (its state, without the series) to start runs from (--initial)",
       SPD_STRING(save_state, "FILE")},
      {"write_final", "", false, "write the final disc state as text",
       SPD_STRING(write_final, "FILE")},
      {"write_lammps_data", "", false, "write the final state as a LAMMPS data file (sphere)",
       SPD_STRING(write_lammps_data, "FILE")},
      {"dump", "", false, "snapshots in LAMMPS dump format (id type x y vx vy omegaz radius mass)",
       SPD_STRING(dump, "FILE")},
      {"dump_interval", "", false, "simulated time between snapshots (0 = off)",
       SPD_DOUBLE(dump_interval)},
      {"checkpoint", "", false, "checkpoint file", SPD_STRING(checkpoint, "FILE")},
      {"checkpoint_interval", "", false, "simulated time between checkpoints (0 = off)",
       SPD_DOUBLE(checkpoint_interval)},
      {"restart", "", false, "resume from this checkpoint (initial is then ignored)",
       SPD_STRING(restart, "FILE")},
      {"carry", "", false,
       "with every checkpoint, a compact copy for moving the run to another machine: "
       "PREFIX.ckpt, and the series so far at archive precision in PREFIX.top.h5 and "
       "PREFIX.energy.h5 (resume with --restart PREFIX.ckpt)",
       SPD_STRING(carry, "PREFIX")},
  };
  return table;
}

#undef SPD_DOUBLE
#undef SPD_STRING
#undef SPD_CHOICE

} // namespace

const char *to_string(Mode m)
{
  return name_of(m, mode_names);
}
const char *to_string(CoulombRule c)
{
  return name_of(c, coulomb_names);
}
const char *to_string(RebuildRule r)
{
  return name_of(r, rebuild_rule_names);
}

const char *to_string(DiscOrder o)
{
  return name_of(o, disc_order_names);
}

const char *to_string(DiameterDistribution d)
{
  return name_of(d, diameter_names);
}

void Parameters::set(const std::string &key, const std::string &value)
{
  for (const Key &k : keys()) {
    if (key == k.name || (k.alias[0] != '\0' && key == k.alias)) {
      k.set(*this, k.name, value);
      return;
    }
  }
  throw ConfigError("unknown parameter '" + key + "' (see --help for the list)");
}

std::vector<std::pair<std::string, std::string>> Parameters::to_pairs() const
{
  std::vector<std::pair<std::string, std::string>> out;
  for (const Key &k : keys()) out.emplace_back(k.name, k.get(*this));
  return out;
}

bool Parameters::is_physics_key(const std::string &key)
{
  for (const Key &k : keys())
    if (key == k.name) return k.physics;
  return false;
}

std::vector<Parameters::KeyInfo> Parameters::key_infos()
{
  std::vector<KeyInfo> out;
  for (const Key &k : keys()) out.push_back({k.name, k.alias, k.value, k.help});
  return out;
}

long Parameters::steps_in(double interval, const char *key) const
{
  double n = interval / dt;
  double r = std::round(n);
  if (r < 1.0 || std::fabs(n - r) > 1e-9 * r)
    throw ConfigError(std::string(key) + ": " + format_number(interval) +
                      " is not a positive whole number of time steps dt = " + format_number(dt));
  if (r > max_steps)
    throw ConfigError(std::string(key) + ": " + format_number(interval) + " is " +
                      format_number(r) + " time steps dt = " + format_number(dt) +
                      ", more than 2^53 (a step count must be exact in a double)");
  return static_cast<long>(r);
}

void Parameters::validate() const
{
  auto positive = [](double v, const char *key) {
    if (!(v > 0.0)) throw ConfigError(std::string(key) + ": must be > 0, got " + format_number(v));
  };
  auto non_negative = [](double v, const char *key) {
    if (!(v >= 0.0))
      throw ConfigError(std::string(key) + ": must be >= 0, got " + format_number(v));
  };
  positive(k_n, "k_n");
  non_negative(k_t, "k_t");
  non_negative(eta, "eta");
  non_negative(mu, "mu");
  non_negative(gravity, "gravity");
  positive(dt, "dt");
  non_negative(feed_interval, "feed_interval");
  non_negative(drop_height, "drop_height");
  non_negative(release_jitter, "release_jitter");
  positive(d_min, "d_min");
  positive(d_max, "d_max");
  if (d_min > d_max)
    throw ConfigError("d_min: " + format_number(d_min) +
                      " is larger than d_max = " + format_number(d_max));
  if (d_max > 1.0)
    throw ConfigError("d_max: " + format_number(d_max) +
                      " exceeds the unit diameter d = 1 (the largest disc defines the units)");
  non_negative(strip_half_width, "strip_half_width");
  non_negative(duration, "duration");
  non_negative(transient, "transient");
  if (transient / dt > max_steps)
    throw ConfigError("transient: " + format_number(transient) +
                      " is more than 2^53 time steps dt = " + format_number(dt) +
                      " (a step count must be exact in a double)");
  positive(skin, "skin");
  non_negative(checkpoint_interval, "checkpoint_interval");
  // The explicit integrators need several steps per collision; 10 is a hard floor.
  SpringDashpot sd{k_n, eta};
  if (sd.damping_ratio() < 1.0 / std::sqrt(2.0) && dt > sd.collision_time_with_cut() / 10.0)
    throw ConfigError("dt: " + format_number(dt) + " resolves a collision (duration " +
                      format_number(sd.collision_time_with_cut()) + ") with fewer than 10 steps");
  if (!(sd.damping_ratio() < 1.0 / std::sqrt(2.0)))
    throw ConfigError("eta: " + format_number(eta) +
                      " gives damping ratio >= 1/sqrt(2); the model needs an underdamped contact");
  steps_in(top_interval, "top_interval");
  steps_in(energy_interval, "energy_interval");
  if (steps_in(top_interval, "top_interval") % steps_in(energy_interval, "energy_interval") != 0)
    throw ConfigError("top_interval: must be a multiple of energy_interval");
  if (feed_interval > 0.0) steps_in(feed_interval, "feed_interval");
  non_negative(dump_interval, "dump_interval");
  if (dump_interval > 0.0) {
    steps_in(dump_interval, "dump_interval");
    if (dump.empty()) throw ConfigError("dump_interval: set, but no dump file given (--dump)");
  }
  if (checkpoint_interval > 0.0) {
    steps_in(checkpoint_interval, "checkpoint_interval");
    if (checkpoint.empty())
      throw ConfigError("checkpoint_interval: set, but no checkpoint file given (--checkpoint)");
  }
  if (!carry.empty() && !(checkpoint_interval > 0.0))
    throw ConfigError("carry: a carried copy is written with each checkpoint, but "
                      "checkpoint_interval is 0 (set --checkpoint and --checkpoint-interval)");
  if (duration > 0.0) steps_in(duration, "duration");
  if (output.empty()) throw ConfigError("output: empty prefix");
  std::stringstream fs(formats);
  std::string f;
  bool any = false;
  while (std::getline(fs, f, ',')) {
    if (f != "txt" && f != "h5") throw ConfigError("formats: '" + f + "' is not one of txt, h5");
    any = true;
  }
  if (!any) throw ConfigError("formats: empty list");
}

std::string Parameters::contact_law_name() const
{
  if (mode == Mode::lammps)
    return "lammps-granular: hooke k_n*m_r eta mass_velocity limit_damping, linear_history "
           "k_t*m_r 0 mu";
  return std::string("paper: spring-dashpot k_n*m_r eta*m_r Theta, Coulomb ") + to_string(coulomb);
}

std::string Parameters::integrator_name() const
{
  if (mode == Mode::lammps) return "velocity-verlet (fix nve/sphere disc)";
  return "adams-bashforth-2 (first step euler)";
}

} // namespace sandpile::dem
