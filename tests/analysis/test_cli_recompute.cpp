// The sandpile-analyze executable end to end, `recompute`: series from LAMMPS dumps, and the
// outputs it refuses to overwrite.
#include "cli_runs.hpp"

#include <nlohmann/json.hpp>

using namespace sandpile::test::cli;

TEST(Cli, RecomputeFromDumpsWritesSeries)
{
  const std::string dir = fresh_dir();
  std::string dump;
  for (int step = 0; step < 5; ++step)
    dump += "ITEM: TIMESTEP\n" + std::to_string(step * 1000) +
            "\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n-40 40\n-5 50\n-0.5 0.5\n"
            "ITEM: ATOMS id type x y vx vy omegaz radius mass\n"
            "1 1 -0.5 0 0 0 0 0.5 1\n2 1 0.5 0 0 0 0 0.5 1\n"
            "3 2 " +
            std::to_string(0.5 * step) + " 0.9 1 0 0 0.45 0.81\n";
  write_text(dir + "/d.dump", dump);
  const ToolResult r = run_analyze(dir, "recompute '" + dir + "/d.dump' --prefix '" + dir +
                                            "/rc' --param T=2 --param H=20");
  ASSERT_EQ(r.status, 0) << r.err;
  const Series top = sandpile::read_series(dir + "/rc.top.txt");
  const Series en = sandpile::read_series(dir + "/rc.energy.txt");
  EXPECT_EQ(top.column("time"), (std::vector<double>{0, 1, 2, 3, 4}));
  // Disc 3 at x = 0.5 step touches a floor disc while |x - (+-0.5)| < 0.95 (steps 0..2 here:
  // x = 0, 0.5, 1.0 -> distances to the nearer floor disc sqrt(0.25+0.81)=1.03?  No: the
  // nearer floor centre is at |dx| = 0.5, 0, 0.5 -> distances 1.03, 0.9, 1.03: only step 1.
  EXPECT_EQ(top.column("n_pile"), (std::vector<double>{0, 1, 0, 0, 0}));
  EXPECT_EQ(top.column("x_top")[1], 0.5);
  EXPECT_EQ(en.column("K_l"), (std::vector<double>(5, 0.0)));
  EXPECT_EQ(en.column("K_r"), (std::vector<double>(5, 0.0))); // x = 0.5 is inside the strip
  EXPECT_EQ(*top.parameter("T"), "2");
  // the numbers the recomputation records are written as every number is (sandpile/number.hpp):
  // shortest, read back exactly, not std::to_string's six decimals
  EXPECT_EQ(*top.parameter("dt"), "0.001");
  EXPECT_EQ(*top.parameter("strip_half_width"), "1");
  const ToolResult narrow = run_analyze(dir, "recompute '" + dir + "/d.dump' --prefix '" + dir +
                                                 "/rc2' --strip-half-width 0.25 --dt 2.5e-4");
  ASSERT_EQ(narrow.status, 0) << narrow.err;
  const Series top2 = sandpile::read_series(dir + "/rc2.top.txt");
  EXPECT_EQ(*top2.parameter("strip_half_width"), "0.25");
  EXPECT_EQ(*top2.parameter("dt"), "0.00025");
  // a negative strip width is refused, as snapshot and movie refuse it, and nothing is written
  const ToolResult negative = run_analyze(dir, "recompute '" + dir + "/d.dump' --prefix '" + dir +
                                                   "/rc3' --strip-half-width -1");
  EXPECT_EQ(negative.status, 2);
  expect_contains(negative.err, {"--strip-half-width must be >= 0"});
  EXPECT_FALSE(std::filesystem::exists(dir + "/rc3.top.txt"));
}

// recompute --prefix may replace the series an earlier recompute wrote, never an engine's
// series; a frame with an atom id twice (it would count the disc twice in K_l) is refused.
// Both before anything is written.
TEST(Cli, RecomputeRefusesToOverwriteARunsSeriesAndAFrameWithAnAtomTwice)
{
  const std::string dir = fresh_dir();
  const std::string frame =
      "ITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n-40 40\n-5 50\n-0.5 0.5\n"
      "ITEM: ATOMS id type x y vx vy omegaz radius mass\n"
      "1 1 -0.5 0 0 0 0 0.5 1\n2 1 0.5 0 0 0 0 0.5 1\n";
  std::string dump;
  for (int step = 0; step < 3; ++step)
    dump += "ITEM: TIMESTEP\n" + std::to_string(step * 1000) + "\n" + frame + "3 2 " +
            std::to_string(-5.0 + step) + " 0.9 1 0 0 0.45 0.81\n";
  write_text(dir + "/d.dump", dump);
  const std::string engine = "# engine: sandpile-dem\n# time x_top y_top n_pile\n0 1 2 3\n";
  write_text(dir + "/run.top.txt", engine);
  const ToolResult r =
      run_analyze(dir, "recompute '" + dir + "/d.dump' --prefix '" + dir + "/run'");
  EXPECT_EQ(r.status, 2) << r.err;
  expect_contains(r.err, {dir + "/run.top.txt", "not a series recompute wrote", "--prefix"});
  EXPECT_EQ(slurp_file(dir + "/run.top.txt"), engine);
  EXPECT_FALSE(fs::exists(dir + "/run.energy.txt"));
  // a series recompute wrote is replaced
  ASSERT_EQ(run_analyze(dir, "recompute '" + dir + "/d.dump' --prefix '" + dir + "/rc'").status, 0);
  const ToolResult again =
      run_analyze(dir, "recompute '" + dir + "/d.dump' --prefix '" + dir + "/rc'");
  EXPECT_EQ(again.status, 0) << again.err;
  // atom 2 twice in the second frame (lines 22 and 23)
  std::string twice = dump;
  const std::string second = "ITEM: TIMESTEP\n1000\n";
  const auto at = twice.find("\n1 1 -0.5", twice.find(second));
  twice.replace(at, 9, "\n2 1 -0.5");
  write_text(dir + "/twice.dump", twice);
  const ToolResult t =
      run_analyze(dir, "recompute '" + dir + "/twice.dump' --prefix '" + dir + "/tw'");
  EXPECT_EQ(t.status, 1) << t.err;
  expect_contains(
      t.err, {"twice.dump:23:", "atom id 2 appears twice", "timestep 1000", "first on line 22"});
  EXPECT_FALSE(fs::exists(dir + "/tw.top.txt"));
}
