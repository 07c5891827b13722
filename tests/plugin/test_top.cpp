// compute sandpile/top on hand-built configurations against an independent
// brute-force computation of the SPEC section 2 definitions, on 1 and 2 ranks.
#include "lmp_run.hpp"

#include <sandpile/series.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

using namespace plugin_test;

namespace {

struct Disc {
  double x, y, d, m, vx, vy, w;
};

// The 80 floor discs: diameter 1, mass 1, at rest, x = -39.5 ... 39.5, y = 0.
std::vector<Disc> floor_discs()
{
  std::vector<Disc> f;
  for (int i = 1; i <= 80; i++) f.push_back({-40.5 + i, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0});
  return f;
}

struct Expected {
  double x_top = 0, y_top = 0, K_l = 0, K_r = 0;
  long n_pile = 0, top_id = 0;
};

// Brute force, O(N^2), straight from the definitions: a mobile disc is in the pile if
// |x_i - x_j| < r_i + r_j for some other disc j (floor included); the top is the highest
// pile disc, ties to the smallest ID; K = m v^2/2 + I w^2/2 with I = m r^2/2 for pile
// discs with x < -w (K_l) or x > w (K_r).
Expected brute_force(const std::vector<Disc> &floor, const std::vector<Disc> &mobile, double w,
                     double x0 = 0.0)
{
  std::vector<Disc> all = floor;
  all.insert(all.end(), mobile.begin(), mobile.end());
  Expected e;
  bool any = false;
  for (std::size_t k = 0; k < mobile.size(); k++) {
    std::size_t i = floor.size() + k;
    long id = static_cast<long>(i) + 1;
    bool touches = false;
    for (std::size_t j = 0; j < all.size(); j++) {
      if (j == i) continue;
      double dx = all[i].x - all[j].x, dy = all[i].y - all[j].y;
      double rs = 0.5 * (all[i].d + all[j].d);
      if (dx * dx + dy * dy < rs * rs) touches = true;
    }
    if (!touches) continue;
    const Disc &a = all[i];
    double r = 0.5 * a.d;
    double kin = 0.5 * a.m * (a.vx * a.vx + a.vy * a.vy) + 0.5 * (0.5 * a.m * r * r) * a.w * a.w;
    e.n_pile++;
    if (a.x - x0 < -w) e.K_l += kin;
    if (a.x - x0 > w) e.K_r += kin;
    if (!any || a.y > e.y_top || (a.y == e.y_top && id < e.top_id)) {
      e.x_top = a.x;
      e.y_top = a.y;
      e.top_id = id;
      any = true;
    }
  }
  return e;
}

std::string disc_commands(const std::vector<Disc> &mobile)
{
  std::string s;
  char buf[512];
  for (std::size_t k = 0; k < mobile.size(); k++) {
    const Disc &a = mobile[k];
    long id = 81 + static_cast<long>(k);
    std::snprintf(buf, sizeof(buf),
                  "create_atoms 2 single %.17g %.17g 0.0\n"
                  "set atom %ld diameter %.17g mass %.17g vx %.17g vy %.17g omega 0.0 0.0 %.17g\n",
                  a.x, a.y, id, a.d, a.m, a.vx, a.vy, a.w);
    s += buf;
  }
  s += "group mobile type 2\n";
  return s;
}

// One LAMMPS evaluation of compute top on the configuration (no time step taken).
// newton_on = false: the compute takes its contacts from pair granular's half list,
// true: from an occasional full list of its own (both paths are checked).
Expected run_compute(const std::string &name, const std::vector<Disc> &mobile, int nprocs,
                     const std::string &compute_args = "", bool newton_on = true)
{
  std::string input = std::string(newton_on ? "newton on\n" : "newton off\n") + preamble(2, false) +
                      disc_commands(mobile);
  if (!compute_args.empty())
    input += "uncompute top\ncompute top mobile sandpile/top " + compute_args + "\n";
  input += "thermo_style custom step c_top[1]\n"
           "run 0\n"
           "print \"RESULT x_top $(c_top[1]:%.17g)\"\n"
           "print \"RESULT y_top $(c_top[2]:%.17g)\"\n"
           "print \"RESULT K_l $(c_top[3]:%.17g)\"\n"
           "print \"RESULT K_r $(c_top[4]:%.17g)\"\n"
           "print \"RESULT n_pile $(c_top[5]:%.17g)\"\n"
           "print \"RESULT top_id $(c_top[6]:%.17g)\"\n";
  auto r = run_lmp(scratch_dir(name), input, nprocs);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(newton_on ? "compute sandpile/top: contacts from an occasional"
                                    : "compute sandpile/top: contacts from the pair style"),
            std::string::npos)
      << r.output;
  auto res = read_results(r.output);
  Expected e;
  if (r.exit_code != 0) return e;
  e.x_top = res.at("x_top");
  e.y_top = res.at("y_top");
  e.K_l = res.at("K_l");
  e.K_r = res.at("K_r");
  e.n_pile = static_cast<long>(res.at("n_pile"));
  e.top_id = static_cast<long>(res.at("top_id"));
  return e;
}

// A configuration that exercises every rule. Overlaps are made large (0.01 .. 0.2) or
// exactly zero so no rounding decides membership.
std::vector<Disc> hand_built()
{
  std::vector<Disc> m;
  // 81: on the floor disc at x = -10.5, moving and spinning, left side
  m.push_back({-10.5, 0.94, 0.9, 0.81, 0.3, -0.2, 1.5});
  // 82: on 81, left side
  m.push_back({-10.5, 1.78, 0.8, 0.64, -0.1, 0.4, -2.0});
  // 83: on the floor at x = 6.5, right side
  m.push_back({6.5, 0.90, 0.86, 0.7396, 0.5, 0.0, 3.0});
  // 84: in the central strip, x = 0.5: in the pile, in neither K_l nor K_r
  m.push_back({0.5, 0.92, 0.9, 0.81, 2.0, 1.0, 4.0});
  // 85: at x = -1 exactly, on the floor: not x < -1, excluded from K_l (strict)
  m.push_back({-1.0, 0.80, 0.9, 0.81, 1.0, 0.0, 0.0});
  // 86: above the floor disc at x = 20.5 at exactly r_i + r_j = 1.0: no contact
  m.push_back({20.5, 1.0, 1.0, 1.0, 0.7, 0.0, 1.0});
  // 87, 88: a pair touching only each other across x = 0 (the 2-rank boundary), at the
  // same height y = 10: both in the pile; the top is a tie, broken by the smaller ID.
  // 87 (smaller ID) is the right one.
  m.push_back({0.3, 10.0, 0.8, 0.64, 0.0, -1.0, 0.5});
  m.push_back({-0.3, 10.0, 0.8, 0.64, 0.2, -1.0, -0.5});
  // 89: in free flight, the highest atom, fast: not in the pile, no energy counted
  m.push_back({-5.0, 15.0, 1.0, 1.0, 3.0, -4.0, 7.0});
  // 90: right side, resting on 83
  m.push_back({6.5, 1.74, 0.84, 0.7056, -0.3, 0.1, 0.25});
  return m;
}

// The same brute force over the discs of a dump snapshot: the discs of `mobile_type` can be in
// the pile, every disc counts as a contact partner.
Expected brute_force_dump(const sandpile::DumpSnapshot &snap, int mobile_type, double w)
{
  const sandpile::DiscState &s = snap.discs;
  Expected e;
  bool any = false;
  for (std::size_t i = 0; i < s.id.size(); i++) {
    if (snap.type[i] != mobile_type) continue;
    const long id = s.id[i];
    const double x = s.x[i], y = s.y[i], r = s.radius[i], m = s.mass[i];
    bool touches = false;
    for (std::size_t j = 0; j < s.id.size(); j++) {
      if (j == i) continue;
      double dx = x - s.x[j], dy = y - s.y[j], rs = r + s.radius[j];
      if (dx * dx + dy * dy < rs * rs) touches = true;
    }
    if (!touches) continue;
    double vx = s.vx[i], vy = s.vy[i], wz = s.omega[i];
    double kin = 0.5 * m * (vx * vx + vy * vy) + 0.5 * (0.5 * m * r * r) * wz * wz;
    e.n_pile++;
    if (x < -w) e.K_l += kin;
    if (x > w) e.K_r += kin;
    if (!any || y > e.y_top || (y == e.y_top && id < e.top_id)) {
      e.x_top = x;
      e.y_top = y;
      e.top_id = id;
      any = true;
    }
  }
  return e;
}

void expect_matches(const Expected &got, const Expected &want)
{
  // positions are stored exactly: equal to the last bit (DOUBLE_EQ: 4 ulps)
  EXPECT_DOUBLE_EQ(got.x_top, want.x_top);
  EXPECT_DOUBLE_EQ(got.y_top, want.y_top);
  // energy sums of a few terms in another order: relative rounding ~1e-16
  EXPECT_NEAR(got.K_l, want.K_l, 1e-12 * (1.0 + want.K_l));
  EXPECT_NEAR(got.K_r, want.K_r, 1e-12 * (1.0 + want.K_r));
  EXPECT_EQ(got.n_pile, want.n_pile);
  EXPECT_EQ(got.top_id, want.top_id);
}

} // namespace

TEST(ComputeTop, HandBuiltConfigurationMatchesBruteForce)
{
  auto mobile = hand_built();
  Expected want = brute_force(floor_discs(), mobile, 1.0);
  // the configuration means what its comments say
  ASSERT_EQ(want.n_pile, 8); // all but 86 and 89
  ASSERT_EQ(want.top_id, 87);
  ASSERT_GT(want.K_l, 0.0);
  ASSERT_GT(want.K_r, 0.0);
  expect_matches(run_compute("top_hand_built", mobile, 1), want);
}

TEST(ComputeTop, HandBuiltConfigurationOnTwoRanks)
{
  auto mobile = hand_built();
  Expected want = brute_force(floor_discs(), mobile, 1.0);
  expect_matches(run_compute("top_hand_built_np2", mobile, 2), want);
}

TEST(ComputeTop, HandBuiltConfigurationFromThePairListNewtonOff)
{
  auto mobile = hand_built();
  Expected want = brute_force(floor_discs(), mobile, 1.0);
  expect_matches(run_compute("top_pair_list", mobile, 1, "", false), want);
}

TEST(ComputeTop, HandBuiltConfigurationFromThePairListOnTwoRanks)
{
  auto mobile = hand_built();
  Expected want = brute_force(floor_discs(), mobile, 1.0);
  expect_matches(run_compute("top_pair_list_np2", mobile, 2, "", false), want);
}

TEST(ComputeTop, StripKeywordSetsTheHalfWidth)
{
  auto mobile = hand_built();
  // w = 0.2: disc 84 (x = 0.5) now counts in K_r, 85 (x = -1) in K_l
  Expected want = brute_force(floor_discs(), mobile, 0.2);
  Expected w1 = brute_force(floor_discs(), mobile, 1.0);
  ASSERT_GT(want.K_r, w1.K_r);
  ASSERT_GT(want.K_l, w1.K_l);
  expect_matches(run_compute("top_strip", mobile, 1, "strip 0.2"), want);
}

// x0 moves the centre line (a pile away from x = 0, as in LAMMPS's examples/pour, whose box
// is 0..100): at x0 = 6, w = 0.2 discs 83 and 90 (x = 6.5) are right of it, the rest left; x_top
// stays the top disc's own x.
TEST(ComputeTop, CentreKeywordMovesTheStrip)
{
  auto mobile = hand_built();
  Expected want = brute_force(floor_discs(), mobile, 0.2, 6.0);
  Expected at_zero = brute_force(floor_discs(), mobile, 0.2);
  ASSERT_GT(want.K_l, at_zero.K_l);
  ASSERT_LT(want.K_r, at_zero.K_r);
  ASSERT_GT(want.K_r, 0.0);
  expect_matches(run_compute("top_centre", mobile, 1, "strip 0.2 x0 6.0"), want);
  expect_matches(run_compute("top_centre_np2", mobile, 2, "x0 6.0 strip 0.2"), want);
}

TEST(ComputeTop, DiscInFreeFlightIsNotInThePile)
{
  // one disc far above the floor, moving: the pile is empty, every entry 0
  std::vector<Disc> mobile = {{0.2, 12.0, 0.9, 0.81, 1.0, -3.0, 2.0}};
  Expected got = run_compute("top_free_flight", mobile, 1);
  EXPECT_EQ(got.n_pile, 0);
  EXPECT_EQ(got.top_id, 0);
  EXPECT_EQ(got.x_top, 0.0);
  EXPECT_EQ(got.y_top, 0.0);
  EXPECT_EQ(got.K_l, 0.0);
  EXPECT_EQ(got.K_r, 0.0);

  // the same disc lowered onto the floor disc at x = 0.5 joins the pile
  mobile[0].y = 0.94;
  mobile[0].x = 0.5;
  got = run_compute("top_landed", mobile, 1);
  EXPECT_EQ(got.n_pile, 1);
  EXPECT_EQ(got.top_id, 81);
  EXPECT_DOUBLE_EQ(got.y_top, 0.94);
}

// With newton on the compute builds an occasional list of its own. LAMMPS re-sorts and
// re-exchanges the atoms at the setup of every run; a list built on the last step of the
// previous run (thermo output always invokes the compute there) holds the old indices
// and must be rebuilt. The compute at the setup of the second run (the first sample of
// a fix print, and the y_top of the feed's release one step later) is checked against
// the brute force on a dump of that state. Run 1 ends one step before an insertion (the
// feed measures the top at the setup of run 2), long after the last sort of the atoms:
// the setup's sort reorders them, and an old list would give another pile.
class SecondRun : public ::testing::TestWithParam<int> {};

TEST_P(SecondRun, ComputeAtTheSetupOfTheNextRunSeesTheCurrentPile)
{
  const int nprocs = GetParam();
  std::string dir = scratch_dir("top_second_run_np" + std::to_string(nprocs));
  const char *values = "$(c_top[1]:%.17g) $(c_top[2]:%.17g) $(c_top[3]:%.17g) "
                       "$(c_top[4]:%.17g) $(c_top[5]:%.17g) $(c_top[6]:%.17g)";
  std::string input =
      "newton on\n" + preamble() +
      "fix feed mobile sandpile/feed 1.5 3.0 77 top top\n"
      "thermo_style custom step c_top[5] c_top[2]\n"
      "thermo 1000\n"
      "run 46499\n"
      "write_dump all custom state.dump id type x y vx vy omegaz radius mass modify "
      "format float %.17g sort id\n"
      "print \"RESULT_END " +
      std::string(values) +
      "\"\n"
      "fix setup_sample all print 1 \"" +
      values +
      "\" file setup.txt screen no title \"# x_top y_top K_l K_r n_pile top_id\"\n"
      "run 10\n"
      "print \"RESULT ytop_used $(f_feed[8]:%.17g)\"\n"
      "print \"RESULT release_step $(f_feed[4]-1500)\"\n";
  auto r = run_lmp(dir, input, nprocs);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("compute sandpile/top: contacts from an occasional"), std::string::npos)
      << r.output;

  Expected want = brute_force_dump(read_last_snapshot(dir + "/state.dump"), 2, 1.0);
  ASSERT_GE(want.n_pile, 3); // a pile, not a few free discs

  auto parse = [](const std::string &line) {
    std::istringstream words(line);
    Expected e;
    double n_pile = 0, top_id = 0;
    words >> e.x_top >> e.y_top >> e.K_l >> e.K_r >> n_pile >> top_id;
    e.n_pile = static_cast<long>(n_pile);
    e.top_id = static_cast<long>(top_id);
    return e;
  };
  // the compute on the last step of run 1: the state the dump holds
  auto end_at = r.output.find("RESULT_END ");
  ASSERT_NE(end_at, std::string::npos) << r.output;
  std::string end_line = r.output.substr(end_at + 11, r.output.find('\n', end_at) - end_at - 11);
  {
    SCOPED_TRACE("compute at the end of run 1");
    expect_matches(parse(end_line), want);
  }
  // the first sample of the fix print: written at the setup of run 2, same step
  const sandpile::Series setup = sandpile::read_series(dir + "/setup.txt");
  {
    SCOPED_TRACE("compute at the setup of run 2");
    Expected e;
    e.x_top = setup.column("x_top").at(0);
    e.y_top = setup.column("y_top").at(0);
    e.K_l = setup.column("K_l").at(0);
    e.K_r = setup.column("K_r").at(0);
    e.n_pile = static_cast<long>(setup.column("n_pile").at(0));
    e.top_id = static_cast<long>(setup.column("top_id").at(0));
    expect_matches(e, want);
  }
  // the feed measured the top at that setup (the release is at the next step)
  auto res = read_results(r.output);
  EXPECT_EQ(res.at("release_step"), 46500.0);
  EXPECT_DOUBLE_EQ(res.at("ytop_used"), want.y_top);
}

INSTANTIATE_TEST_SUITE_P(ComputeTop, SecondRun, ::testing::Values(1, 2),
                         [](const ::testing::TestParamInfo<int> &param) {
                           return "np" + std::to_string(param.param);
                         });
