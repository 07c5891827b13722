// Bad configuration values are rejected with a message naming the value; the executable
// exits non-zero and writes nothing.
#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sys/wait.h>

#include <gtest/gtest.h>

#include "io/config.hpp"
#include "test_support.hpp"

using namespace sandpile::dem;

namespace {
std::string error_of(const std::vector<std::string> &args)
{
  try {
    CommandLine cl = parse_command_line(args);
    cl.params.validate();
  } catch (const ConfigError &e) {
    return e.what();
  }
  return "";
}

struct Result {
  int status;
  std::string output;
};
Result run_exe(const std::string &args)
{
  const std::string cmd = std::string(SANDPILE_DEM_EXE) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE *)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 256> buf{};
  while (fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  int status = pclose(pipe.release());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}
} // namespace

TEST(Config, BadValuesNameTheParameter)
{
  EXPECT_NE(error_of({"--dt", "abc"}).find("dt: 'abc' is not a number"), std::string::npos);
  EXPECT_NE(error_of({"--T", "-1"}).find("feed_interval: must be >= 0"), std::string::npos);
  EXPECT_NE(error_of({"--T", "0.0015"}).find("not a positive whole number of time steps"),
            std::string::npos);
  EXPECT_NE(error_of({"--d-min", "0.9", "--d-max", "0.8"}).find("d_min"), std::string::npos);
  EXPECT_NE(error_of({"--d-max", "1.2"}).find("d_max"), std::string::npos);
  EXPECT_NE(error_of({"--dt", "0.01"}).find("fewer than 10 steps"), std::string::npos);
  EXPECT_NE(error_of({"--mode", "hertz"}).find("mode: 'hertz' is not one of paper, lammps"),
            std::string::npos);
  EXPECT_NE(error_of({"--coulomb", "slip"}).find("coulomb"), std::string::npos);
  EXPECT_NE(error_of({"--no-such-key", "1"}).find("unknown option '--no-such-key'"),
            std::string::npos);
  EXPECT_NE(error_of({"--no_such_key", "1"}).find("unknown option '--no-such-key'"),
            std::string::npos);
  EXPECT_NE(error_of({"stray"}).find("unexpected argument 'stray'"), std::string::npos);
  EXPECT_NE(error_of({"--seed", "-3"}).find("seed"), std::string::npos);
  EXPECT_NE(error_of({"--mu", "nan"}).find("mu"), std::string::npos);
  EXPECT_NE(error_of({"--formats", "txt,csv"}).find("formats: 'csv'"), std::string::npos);
  EXPECT_NE(error_of({"--checkpoint-interval", "10"}).find("no checkpoint file"),
            std::string::npos);
  EXPECT_NE(error_of({"--eta", "150"}).find("underdamped"), std::string::npos);
  EXPECT_NE(error_of({"--H"}).find("--H: 1 required NUM missing"), std::string::npos);
  EXPECT_NE(error_of({"-T", "2", "--T", "3"}).find("--T: At Most 1 required but received 2"),
            std::string::npos);
  EXPECT_EQ(error_of({"--T=2", "--H", "40", "--mode", "lammps"}), "");
}

TEST(Config, ConfigFileLinesAreCheckedToo)
{
  const std::string path = sandpile::dem::test::temp_path("bad.cfg");
  std::ofstream(path) << "# comment\nT = 2\ndrop_height = high\n";
  const std::string e = error_of({"--config", path});
  EXPECT_NE(e.find("bad.cfg:3: drop_height: 'high' is not a number"), std::string::npos) << e;
  std::ofstream(path) << "T = 2\n\nno equals sign\n";
  EXPECT_NE(error_of({"--config", path}).find("bad.cfg:3: expected 'key = value'"),
            std::string::npos);
  std::ofstream(path) << "T = 2\ncolour = red\n";
  EXPECT_NE(error_of({"--config", path}).find("bad.cfg:2: unknown parameter 'colour'"),
            std::string::npos);
  EXPECT_NE(error_of({"--config", path + ".missing"}).find("--config: cannot open"),
            std::string::npos);
}

// A key given twice in a config file is refused, naming both lines, as the command line
// refuses an option given twice; CLI11 would keep the first value. Its spellings (dashes,
// underscores, the alias) are one key.
TEST(Config, AKeyGivenTwiceInAConfigFileIsRefused)
{
  const std::string path = sandpile::dem::test::temp_path("twice.cfg");
  std::ofstream(path) << "dt = 0.001\nduration = 10\ndt = 0.002\n";
  std::string e = error_of({"--config", path});
  EXPECT_NE(e.find("twice.cfg:3: 'dt' given twice (first on line 1 as 'dt = 0.001')"),
            std::string::npos)
      << e;
  std::ofstream(path) << "T = 2\nfeed-interval = 5\n";
  e = error_of({"--config", path});
  EXPECT_NE(e.find("twice.cfg:2: 'feed-interval' given twice (first on line 1"), std::string::npos)
      << e;
  std::ofstream(path) << "k_n = 2e4\nk-n = 3e4\n";
  EXPECT_NE(error_of({"--config", path}).find("twice.cfg:2:"), std::string::npos);
  Result r = run_exe("--config " + path + " --duration 1 -o " +
                     sandpile::dem::test::temp_path("twice-run"));
  EXPECT_EQ(r.status, 2) << r.output;
}

// A UTF-8 byte-order mark at the start of a config file is not part of its first key.
TEST(Config, AByteOrderMarkIsNotPartOfTheFirstKey)
{
  const std::string path = sandpile::dem::test::temp_path("bom.cfg");
  std::ofstream(path) << "\xEF\xBB\xBF"
                      << "T = 5\nduration = 10\n";
  const CommandLine cl = parse_command_line({"--config", path});
  EXPECT_EQ(cl.params.feed_interval, 5.0);
}

// Two outputs naming one file are refused before the run: a dump or a checkpoint written over
// a series, a saved pile over the series it promised, a carried copy over the checkpoint.
// Nothing is written, and a file already there keeps its bytes.
TEST(Config, OutputsThatNameOneFileAreRefusedBeforeTheRun)
{
  const std::string run = sandpile::dem::test::temp_path("collide");
  const std::string base = "--duration 5 -T 2 -H 5 --quiet -o " + run + " ";
  struct Case {
    std::string options, fragment;
  };
  const Case cases[] = {
      {"--dump " + run + ".top.txt --dump-interval 1", "--dump " + run + ".top.txt"},
      {"--checkpoint " + run + ".energy.h5 --checkpoint-interval 1", "--checkpoint"},
      {"--save-state " + run + ".top.h5", "--save-state"},
      {"--write-final " + std::string(::testing::TempDir()) + "/./collide.energy.txt",
       "--write-final"}, // one file, spelt another way
      {"--checkpoint " + run + ".ckpt --checkpoint-interval 1 --carry " + run, "--carry"},
      {"--save-state " + run + ".x --write-final " + run + ".x", "--write-final"},
  };
  for (const Case &c : cases) {
    for (const char *ext : {".top.txt", ".energy.txt", ".top.h5", ".energy.h5", ".ckpt"})
      std::ofstream(run + ext) << "kept\n";
    std::remove((run + ".x").c_str());
    const Result r = run_exe(base + c.options);
    EXPECT_EQ(r.status, 2) << c.options << ": " << r.output;
    EXPECT_NE(r.output.find("would be written to this file"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.fragment), std::string::npos) << r.output;
    for (const char *ext : {".top.txt", ".energy.txt", ".top.h5", ".energy.h5", ".ckpt"}) {
      std::ifstream in(run + ext);
      std::string line;
      std::getline(in, line);
      EXPECT_EQ(line, "kept") << c.options << ": " << run + ext << " was written";
    }
    EXPECT_FALSE(std::ifstream(run + ".x").good()) << c.options;
  }
}

// The config file's keys are the options' (underscores or dashes, the one-letter aliases), its
// values are taken verbatim (a comma-separated list stays one value), and an option given on
// the command line wins over the file wherever --config stands.
TEST(Config, ConfigFileSetsWhatTheCommandLineDoesNotAndTheCommandLineWins)
{
  const std::string path = sandpile::dem::test::temp_path("run.cfg");
  std::ofstream(path) << "T = 5   # the feed interval\nk-n = 2e4\nd_min = 0.9\n"
                         "formats = txt,h5\no = from-file\n";
  for (const std::vector<std::string> &args :
       {std::vector<std::string>{"--config", path, "-T", "3"},
        std::vector<std::string>{"-T", "3", "--config", path},
        std::vector<std::string>{"--T=3", "--config=" + path}}) {
    const CommandLine cl = parse_command_line(args);
    EXPECT_EQ(cl.params.feed_interval, 3.0);
    EXPECT_EQ(cl.params.k_n, 2e4);
    EXPECT_EQ(cl.params.d_min, 0.9);
    EXPECT_EQ(cl.params.formats, "txt,h5");
    EXPECT_EQ(cl.params.output, "from-file");
  }
  EXPECT_EQ(parse_command_line({"--config", path}).params.feed_interval, 5.0);
  EXPECT_EQ(parse_command_line({"--config", path, "--k_n", "3e4"}).params.k_n, 3e4);
  EXPECT_NE(error_of({"--config", path, "--config", path}).find("--config: At Most 1"),
            std::string::npos);
}

TEST(Config, ExecutableRejectsBadInputWithoutWritingOutput)
{
  const std::string prefix = sandpile::dem::test::temp_path("rejected");
  Result r = run_exe("--dt 0 -o " + prefix);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("dt: must be > 0"), std::string::npos) << r.output;
  EXPECT_FALSE(std::ifstream(prefix + ".top.txt").good());
  Result missing = run_exe("--restart /nonexistent/run.ckpt -o " + prefix);
  EXPECT_EQ(missing.status, 3) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/run.ckpt"), std::string::npos);
  Result help = run_exe("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.output.find("-T,--T,--feed-interval NUM"), std::string::npos) << help.output;
}

// Found by fuzzing the config parser (tests/fuzz/fuzz_config.cpp): an interval of more than
// 2^63 time steps (duration = 1e308) was converted to a long, undefined behaviour (in practice
// a negative step count: the run did nothing and reported success), and a transient that large
// wrapped to a negative step, so that every sample was recorded.
TEST(Config, StepCountsBeyondWhatADoubleHoldsExactlyAreRefused)
{
  for (const char *key : {"--duration", "--top-interval", "--energy-interval", "--T"}) {
    const std::string e = error_of({key, "1e300"});
    EXPECT_NE(e.find("more than 2^53"), std::string::npos) << key << ": '" << e << "'";
  }
  EXPECT_NE(error_of({"--dt", "1e-300"}).find("more than 2^53"), std::string::npos);
  EXPECT_NE(error_of({"--transient", "1e300"}).find("transient"), std::string::npos);
  EXPECT_EQ(error_of({"--duration", "1e9", "--transient", "1e9"}), ""); // 1e12 steps are fine
}
