// Bad arguments stop LAMMPS with an error that names the style, the argument and the
// bad value: a non-zero exit, an "ERROR:" line, no crash.
#include "lmp_run.hpp"

#include <gtest/gtest.h>

using namespace plugin_test;

namespace {

struct BadInput {
  const char *name;
  const char *commands; // appended to the preamble
  const char *message;  // must appear in the ERROR line
};

// ctest shows the case's name, not the bytes of the struct
void PrintTo(const BadInput &bad, std::ostream *os)
{
  *os << bad.name;
}

const BadInput bad_inputs[] = {
    {"NegativeInterval", "fix feed mobile sandpile/feed -1 20 5 top top",
     "fix sandpile/feed: feed interval T = -1 must be > 0"},
    {"ZeroHeight", "fix feed mobile sandpile/feed 5 0 5 top top",
     "fix sandpile/feed: release height H = 0 must be > 0"},
    {"ZeroSeed", "fix feed mobile sandpile/feed 5 20 0 top top",
     "fix sandpile/feed: seed = 0 must be a positive integer"},
    {"MissingTop", "fix feed mobile sandpile/feed 5 20 5",
     "fix sandpile/feed: keyword 'top compute-ID' (a compute sandpile/top) is required"},
    {"UnknownKeyword", "fix feed mobile sandpile/feed 5 20 5 top top colour red",
     "fix sandpile/feed: unknown keyword colour"},
    {"BadDiameterRange", "fix feed mobile sandpile/feed 5 20 5 top top diameter uniform 1.0 0.8",
     "fix sandpile/feed: diameter uniform 1.0 0.8: need 0 < lo <= hi"},
    {"ClassCountMismatch",
     "fix feed mobile sandpile/feed 5 20 5 top top diameter classes 3 0.8 0.9",
     "fix sandpile/feed: diameter classes 3 needs 3 diameters, got 2"},
    {"TypeOutOfRange", "fix feed mobile sandpile/feed 5 20 5 top top type 3",
     "fix sandpile/feed: atom types 3..3 of the fed discs are not in 1..2"},
    {"BadOverlapMode", "fix feed mobile sandpile/feed 5 20 5 top top overlap ignore",
     "fix sandpile/feed: overlap ignore is not warn or error"},
    {"NegativeOffset", "fix feed mobile sandpile/feed 5 20 5 top top offset -0.1",
     "fix sandpile/feed: offset = -0.1 must be >= 0"},
    {"NonNumericInterval", "fix feed mobile sandpile/feed five 20 5 top top",
     "Expected floating point parameter instead of 'five'"},
    {"MissingTopCompute", "fix feed mobile sandpile/feed 5 20 5 top nosuch\nrun 1",
     "fix sandpile/feed: compute ID nosuch (keyword top) does not exist"},
    {"TopComputeOfWrongStyle",
     "compute ke mobile ke\nfix feed mobile sandpile/feed 5 20 5 top ke\nrun 1",
     "fix sandpile/feed: compute ke (keyword top) has style ke, not sandpile/top"},
    {"IntervalNotWholeSteps", "fix feed mobile sandpile/feed 0.0105 20 5 top top\nrun 1",
     "fix sandpile/feed: feed interval T = 0.0105 is not a whole number of time steps"},
    {"CutoffTooShort",
     "pair_coeff * * hooke 5000.0 100.0 tangential linear_history 1000.0 0.0 0.5 damping "
     "mass_velocity limit_damping cutoff 0.9\n"
     "fix feed mobile sandpile/feed 5 20 5 top top\nrun 1",
     "fix sandpile/feed: pair cutoff 0.9 for atom types 2 1 is shorter than the contact distance "
     "1"},
    {"ComputeOnAnotherGroup",
     "compute top2 all sandpile/top\nfix feed mobile sandpile/feed 5 20 5 top top2\nrun 1",
     "fix sandpile/feed: group mobile of the fix differs from group all of compute top2 (keyword "
     "top)"},
    {"StripNegative", "compute top2 mobile sandpile/top strip -1",
     "compute sandpile/top: strip half-width = -1 must be >= 0"},
    {"ComputeUnknownKeyword", "compute top2 mobile sandpile/top width 2",
     "compute sandpile/top: unknown keyword width"},
    // LAMMPS 29 Sep 2021 reads 1e400 as inf and the compute refuses it ("x0 = 1e400 must be a
    // finite number"); LAMMPS 4 Feb 2025 refuses it itself ("Floating point number 1e400 ... is
    // out of range"): either way an ERROR naming the value
    {"CentreNotFinite", "compute top2 mobile sandpile/top x0 1e400", "1e400"},
    {"CentreWithoutValue", "compute top2 mobile sandpile/top x0",
     "compute sandpile/top: keyword x0 needs a value"},
    {"NumberAWord", "sandpile/number run abc", "-var run abc: not a number"},
    {"NumberTrailingLetters", "sandpile/number T 2 run 10x", "-var run 10x: not a number"},
    {"NumberTwoPoints", "sandpile/number run 1.2.3", "-var run 1.2.3: not a number"},
    {"NumberLeadingPlus", "sandpile/number run +5", "-var run +5: not a number"},
    {"NumberBareExponent", "sandpile/number run 1e", "-var run 1e: not a number"},
    {"NumberPointOnly", "sandpile/number run -.", "-var run -.: not a number"},
    {"NumberNotInPairs", "sandpile/number run", "expected NAME VALUE pairs, got 1 words"},
};

class BadArguments : public ::testing::TestWithParam<BadInput> {};

} // namespace

TEST_P(BadArguments, StopWithAnErrorNamingStyleArgumentAndValue)
{
  const BadInput &bad = GetParam();
  auto r = run_lmp(scratch_dir(std::string("error_") + bad.name), preamble() + bad.commands + "\n");
  EXPECT_NE(r.exit_code, 0) << r.output;
  // LAMMPS's own error path (exceptions): an ERROR line, not a signal or a crash
  EXPECT_NE(r.output.find("ERROR: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(bad.message), std::string::npos)
      << "expected \"" << bad.message << "\" in:\n"
      << r.output;
  EXPECT_EQ(r.output.find("Segmentation"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Plugin, BadArguments, ::testing::ValuesIn(bad_inputs),
                         [](const ::testing::TestParamInfo<BadInput> &param) {
                           return std::string(param.param.name);
                         });

// The numbers LAMMPS's `if` reads are accepted, every one of them, whole.
TEST(SandpileNumber, AcceptsTheNumbersTheIfCommandReads)
{
  auto r = run_lmp(scratch_dir("number_good"),
                   preamble() + "sandpile/number a 0 b -2 c 2.5 d .5 e 5. f 1e-3 g -1.5E+2 h 007\n"
                                "print \"RESULT passed 1\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_results(r.output).at("passed"), 1.0);
}
