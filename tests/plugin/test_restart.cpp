// fix sandpile/feed's restart state: the feed continues across write_restart /
// read_restart (atom IDs included), changed settings are reported, and restart files
// with the older state without a version are still read.
#include "lmp_run.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace plugin_test;

namespace {

// After read_restart: what a restart file does not hold (plugin, neighbor settings,
// fixes, computes), as in the preamble. pair_coeff again: LAMMPS 29 Sep 2021's pair
// granular does not restore its history flags from a restart file.
std::string after_read_restart(const std::string &file)
{
  // pair_style again: after read_restart, LAMMPS 29 Sep 2021's pair granular has its history
  // flags unset (inputs/sandpile.in, docs/lammps.md)
  return "plugin load ${plugin}\n"
         "read_restart " +
         file +
         "\n"
         "pair_style granular\n"
         "pair_coeff * * hooke 5000.0 100.0 tangential linear_history 1000.0 0.0 0.5 "
         "damping mass_velocity limit_damping cutoff 1.0\n"
         "neighbor 0.2 bin\n"
         "neigh_modify delay 0 every 1 check yes\n"
         "fix integrate mobile nve/sphere disc\n"
         "fix gravity mobile gravity 1.0 vector 0 -1 0\n"
         "fix plane all enforce2d\n"
         "compute top mobile sandpile/top\n";
}

// Off the floor (x0 = 60) every disc drains before the next release (T = 5, H = 3).
const char *off_floor_feed = "fix feed mobile sandpile/feed 5.0 3.0 11 top top x0 60.0\n";

} // namespace

// Five discs fed and drained, restart, five more: IDs 86..90, not 81 again (the largest
// ID present at the restart is a floor disc's, 80).
TEST(FeedRestart, AtomIdsContinueAcrossARestartAfterTheNewestDrained)
{
  std::string dir = scratch_dir("restart_ids");
  auto first = run_lmp(dir, preamble() + off_floor_feed +
                                "run 29000\n"
                                "print \"RESULT present $(count(mobile))\"\n"
                                "write_restart fed.restart\n");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_EQ(read_results(first.output).at("present"), 0.0);

  auto second = run_lmp(dir, after_read_restart("fed.restart") + off_floor_feed +
                                 "dump d mobile custom 5000 discs.dump id type x y vx vy "
                                 "omegaz radius mass\n"
                                 "run 21000\n"
                                 "print \"RESULT inserted $(f_feed[1])\"\n");
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_EQ(read_results(second.output).at("inserted"), 10.0);
  EXPECT_EQ(dumped_ids(dir + "/discs.dump"), (std::vector<long>{86, 87, 88, 89, 90}));
  // the same settings: nothing to report
  EXPECT_EQ(second.output.find("other settings"), std::string::npos) << second.output;
}

// The same fix ID with other settings continues the file's state (random stream, next
// insertion step) with the new settings: never silently.
TEST(FeedRestart, ChangedSettingsAreReported)
{
  std::string dir = scratch_dir("restart_settings");
  auto first = run_lmp(dir, preamble() + off_floor_feed + "run 6000\nwrite_restart fed.restart\n");
  ASSERT_EQ(first.exit_code, 0) << first.output;

  auto second = run_lmp(dir, after_read_restart("fed.restart") +
                                 "fix feed mobile sandpile/feed 4.0 3.0 12 top top x0 60.0 "
                                 "diameter classes 1 0.9\n"
                                 "run 0\n");
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("WARNING: fix sandpile/feed: fix feed continues the state of the "
                               "restart file, which was written with other settings: seed 11 "
                               "(now 12), T 5 (now 4), diameter uniform 0.8 1 (now classes 1 "
                               "0.9)"),
            std::string::npos)
      << second.output;
  // the interval in steps changed with T
  EXPECT_NE(second.output.find("WARNING: fix sandpile/feed: the feed interval is now 4000 steps "
                               "(T = 4, dt = 0.001), the restart file's was 5000 steps"),
            std::string::npos)
      << second.output;
}

// A restart file written before the state had a version (13 values) is read: the feed
// continues (same next step, same random stream), atom IDs from the largest present.
TEST(FeedRestart, VersionOneRestartFilesAreRead)
{
  // data/feed-v1.restart was written by LAMMPS 29 Sep 2021 (the version-1 state predates the
  // newer LAMMPS versions this plugin supports), and a restart file is LAMMPS's own format:
  // LAMMPS 4 Feb 2025 cannot read that file's pair granular section ("Illegal model type"),
  // whatever the plugin does. The version-1 state is therefore checked with the LAMMPS that
  // wrote it; the current state's restarts are checked on every version by the tests above.
  if (SANDPILE_TEST_LAMMPS_VERSION_ID != 20210929)
    GTEST_SKIP() << "data/feed-v1.restart is a LAMMPS 29 Sep 2021 restart file, which LAMMPS "
                 << SANDPILE_TEST_LAMMPS_VERSION_ID << " cannot read (its pair granular section)";
  // the input that wrote data/feed-v1.restart, run on to the third insertion unsplit
  std::string generating = read_text(std::string(SANDPILE_TEST_DATA) + "/feed-v1.in");
  std::string unsplit_input = generating.substr(0, generating.find("run 3200")) +
                              "run 4700\n"
                              "print \"RESULT diameter $(f_feed[7]:%.17g)\"\n";
  auto unsplit = run_lmp(scratch_dir("restart_v1_unsplit"), unsplit_input);
  ASSERT_EQ(unsplit.exit_code, 0) << unsplit.output;

  auto r = run_lmp(scratch_dir("restart_v1"),
                   after_read_restart(std::string(SANDPILE_TEST_DATA) + "/feed-v1.restart") +
                       "fix feed mobile sandpile/feed 1.5 3.0 4242 top top\n"
                       "print \"RESULT next_before $(f_feed[4])\"\n"
                       "run 1500\n"
                       "print \"RESULT inserted $(f_feed[1])\"\n"
                       "print \"RESULT next $(f_feed[4])\"\n"
                       "print \"RESULT diameter $(f_feed[7]:%.17g)\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fix sandpile/feed: the restart file holds the version-1 state of fix "
                          "feed"),
            std::string::npos)
      << r.output;
  auto res = read_results(r.output);
  EXPECT_EQ(res.at("next_before"), 4500.0);
  EXPECT_EQ(res.at("inserted"), 3.0);
  EXPECT_EQ(res.at("next"), 6000.0);
  EXPECT_EQ(res.at("diameter"), read_results(unsplit.output).at("diameter"));
}
