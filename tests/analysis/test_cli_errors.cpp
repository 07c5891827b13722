// The sandpile-analyze executable end to end, bad inputs to every command: exit status 1, a message
// naming the file, the line and the problem, no output that looks complete.
#include "cli_runs.hpp"

#include <nlohmann/json.hpp>

using namespace sandpile::test::cli;

// An end of the fit range of 0 or below is refused, not replaced by the default range.
TEST(Cli, FitRangeEndsOfZeroOrBelowAreRefused)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 3, 4000);
  for (const char *option : {"--fmin 0", "--fmax -0.1", "--lorentz-fmin 0", "--lorentz-fmax -1"}) {
    SCOPED_TRACE(option);
    const ToolResult r = run_analyze(dir, "spectrum '" + dir + "/run.top.txt' --no-plots " +
                                              option + " --out '" + dir + "/out'");
    EXPECT_EQ(r.status, 2) << r.err;
    expect_contains(r.err, {"must be > 0", "leave it out for the default"});
    EXPECT_FALSE(fs::exists(dir + "/out"));
  }
}

TEST(Cli, BadGoodnessOfFitAndSkipOptions)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 6, 3000);
  struct Case {
    std::string args;
    int status;
    std::vector<std::string> message;
  };
  const std::vector<Case> cases = {
      {"--skip -5", 2, {"--skip must be >= 0", "-5"}},
      {"--skip soon", 2, {"--skip", "'soon' is not a number"}},
      {"--bootstrap -1", 2, {"--bootstrap", "not a non-negative integer"}},
      {"--bootstrap-seed x", 2, {"--bootstrap-seed", "not a non-negative integer"}},
      {"--skip 1e9", 1, {"run.top.txt", "leaves 0 of 3000 samples"}},
  };
  for (const auto &c : cases) {
    SCOPED_TRACE(c.args);
    const std::string out = dir + "/out";
    const ToolResult r =
        run_analyze(dir, "all '" + dir + "/run' " + c.args + " --out '" + out + "'");
    EXPECT_EQ(r.status, c.status);
    expect_contains(r.err, c.message);
    expect_no_output(out);
  }
}

TEST(Cli, BadInputsFailCleanly)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/good", 2.0, 3, 10000);
  const std::string good_energy = dir + "/good.energy.txt";
  const std::string header = "# T: 2\n# time x_top y_top n_pile\n";
  struct Case {
    std::string name, top_text, extra_args;
    std::vector<std::string> message;
  };
  std::string rows;
  for (int i = 0; i < 3000; ++i) rows += std::to_string(i) + " 0.5 1 10\n";
  const std::vector<Case> cases = {
      {"missing_column",
       "# T: 2\n# time y_top n_pile\n0 1 10\n1 1 10\n",
       "",
       {"missing_column.top.txt", "missing column 'x_top'"}},
      {"ragged", header + "0 1 1 10\n1 1 1\n", "", {"ragged.top.txt:4:", "expected 4 fields"}},
      {"non_numeric",
       header + "0 1 1 10\n1 x1 1 10\n",
       "",
       {"non_numeric.top.txt:4:", "'x1'", "not a number"}},
      {"nan", header + "0 1 1 10\n1 nan 1 10\n", "", {"nan.top.txt:4:", "not finite"}},
      {"inf", header + "0 1 1 10\n1 -inf 1 10\n", "", {"inf.top.txt:4:", "not finite"}},
      {"non_uniform",
       header + "0 1 1 10\n1 1 1 10\n2 1 1 10\n4 1 1 10\n5 1 1 10\n",
       "",
       {"non_uniform.top.txt:6:", "non-uniform sampling"}},
      {"too_short",
       header + rows,
       "--segment-samples 1000",
       {"too_short.top.txt", "3000 samples, but 10 segments of 1000 samples need 10000"}},
      {"empty", "", "", {"empty.top.txt", "empty file"}},
  };
  for (const auto &c : cases) {
    SCOPED_TRACE(c.name);
    const std::string top = dir + "/" + c.name + ".top.txt";
    write_text(top, c.top_text);
    const std::string out = dir + "/out_" + c.name;
    const ToolResult r = run_analyze(dir, "all --top '" + top + "' --energy '" + good_energy +
                                              "' --out '" + out + "' " + c.extra_args);
    EXPECT_EQ(r.status, 1);
    expect_contains(r.err, c.message);
    expect_no_output(out);
  }
  {
    const ToolResult r =
        run_analyze(dir, "all '" + dir + "/no_such_run' --out '" + dir + "/out_none'");
    EXPECT_EQ(r.status, 1);
    expect_contains(r.err, {"no_such_run.top.txt", "does not exist"});
    EXPECT_FALSE(fs::exists(dir + "/out_none"));
    const ToolResult s =
        run_analyze(dir, "spectrum '" + dir + "/missing.txt' --out '" + dir + "/out_m'");
    EXPECT_EQ(s.status, 1);
    expect_contains(s.err, {"missing.txt", "cannot open"});
  }
  {
    // A truncated dump: recompute fails naming file and line and writes no series.
    write_text(dir + "/t.dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS "
                                "pp pp pp\n-1 1\n-1 1\n-1 1\nITEM: ATOMS id type x y vx vy "
                                "omegaz radius mass\n1 1 0 0 0 0 0 0.5 1\n");
    const ToolResult r =
        run_analyze(dir, "recompute '" + dir + "/t.dump' --prefix '" + dir + "/t'");
    EXPECT_EQ(r.status, 1);
    expect_contains(r.err, {"t.dump:10:", "truncated", "1 of 3"});
    EXPECT_FALSE(fs::exists(dir + "/t.top.txt"));
    EXPECT_FALSE(fs::exists(dir + "/t.energy.txt"));
  }
}
