// sandpile-analyze's option parser (app/cli.cpp, on CLI11): what a subcommand gets from its
// command line, and the usage errors, each naming the option.
#include <gtest/gtest.h>

#include "app/cli.hpp"

using sandpile::cli::Args;
using sandpile::cli::Spec;
using sandpile::cli::UsageError;

namespace {
const Spec spec{{"top", "segments", "fmin"}, {"hann", "no-plots"}, {"param"}};

std::string usage_error(const std::vector<std::string> &argv)
{
  try {
    Args a(argv, spec);
  } catch (const UsageError &e) {
    return e.what();
  }
  return "(accepted)";
}
} // namespace

TEST(CliArgs, OptionsSwitchesRepeatedOptionsAndPositionalsInAnyOrder)
{
  const Args a({"run1", "--param", "T=2", "--top=a.txt", "run2", "--hann", "--param", "H=20",
                "--fmin", "-0.5", "run3"},
               spec);
  EXPECT_EQ(a.positional(), (std::vector<std::string>{"run1", "run2", "run3"}));
  EXPECT_EQ(a.value("top"), "a.txt");
  EXPECT_EQ(a.values("param"), (std::vector<std::string>{"T=2", "H=20"}));
  EXPECT_EQ(a.number("fmin"), -0.5);
  EXPECT_TRUE(a.flag("hann"));
  EXPECT_FALSE(a.flag("no-plots"));
  EXPECT_FALSE(a.value("segments").has_value());
  EXPECT_FALSE(a.count("segments").has_value());
  EXPECT_TRUE(a.values("nothing").empty());
  // after "--" everything is positional
  EXPECT_EQ(Args({"--", "--hann"}, spec).positional(), (std::vector<std::string>{"--hann"}));
}

TEST(CliArgs, UsageErrorsNameTheOption)
{
  EXPECT_EQ(usage_error({"--colour", "red"}), "unknown option --colour");
  EXPECT_EQ(usage_error({"x", "-c"}), "unknown option -c");
  EXPECT_EQ(usage_error({"--hann=1"}), "option --hann takes no value");
  EXPECT_NE(usage_error({"--top"}).find("--top"), std::string::npos);
  EXPECT_NE(usage_error({"--top", "a", "--top", "b"}).find("--top: At Most 1"), std::string::npos);
  EXPECT_EQ(usage_error({"--segments", "2.5"}), "(accepted)"); // checked when read, below
  EXPECT_THROW((void)Args({"--segments", "2.5"}, spec).count("segments"), UsageError);
  EXPECT_THROW((void)Args({"--segments", "-1"}, spec).count("segments"), UsageError);
  EXPECT_THROW((void)Args({"--fmin", "nan"}, spec).number("fmin"), UsageError);
  EXPECT_THROW((void)Args({"--fmin", "1x"}, spec).number("fmin"), UsageError);
}
