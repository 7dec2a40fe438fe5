// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/cli/command_line.h"
#include "test_support.h"

namespace cli = active_jammer_localization::cli;
namespace po = boost::program_options;

namespace
{
struct Values
{
  int count = 3;
  double level = 0.0;
  cli::OnOff flag;
  std::vector<std::string> items;
};

po::options_description describe(Values& v)
{
  po::options_description d("Options");
  d.add_options()
      ("help,h", "help")
      ("count", po::value<int>(&v.count)->default_value(3)->notifier(cli::atLeast("--count", 1)), "a count")
      ("level", po::value<double>(&v.level)->notifier(cli::inRange("--level", -10.0, 10.0)), "a level")
      ("flag", po::value<cli::OnOff>(&v.flag), "a switch")
      ("item", po::value<std::vector<std::string>>(&v.items)->composing(), "repeatable");
  return d;
}

/** The UsageError message of parsing args, or "" when it parses. */
std::string parseError(const std::vector<std::string>& args)
{
  Values v;
  return ajl_test_support::errorOf<cli::UsageError>([&] { cli::parse(args, describe(v)); });
}
}  // namespace

TEST(CommandLine, ParsesTypedValuesRepeatedListsAndNegativeNumbers)
{
  Values v;
  const po::variables_map vm =
      cli::parse({"--count", "5", "--level", "-2.5", "--flag", "on", "--item", "a,b", "--item=c"}, describe(v));
  EXPECT_EQ(v.count, 5);
  EXPECT_DOUBLE_EQ(v.level, -2.5);
  EXPECT_TRUE(v.flag.value);
  EXPECT_EQ(cli::splitLists(v.items), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_FALSE(vm["count"].defaulted());
  Values d;
  EXPECT_TRUE(cli::parse({}, describe(d))["count"].defaulted());
  EXPECT_EQ(d.count, 3);
}

TEST(CommandLine, BadCommandLinesNameTheFlag)
{
  EXPECT_NE(parseError({"--bogus"}).find("--bogus"), std::string::npos);
  EXPECT_NE(parseError({"--cou", "4"}).find("--cou"), std::string::npos);  // no completion of abbreviations
  EXPECT_NE(parseError({"--count"}).find("--count"), std::string::npos);   // missing value
  EXPECT_NE(parseError({"--count", "--flag", "on"}).find("--count"), std::string::npos);
  EXPECT_NE(parseError({"--count", "many"}).find("--count"), std::string::npos);
  EXPECT_NE(parseError({"--count", "2.5"}).find("--count"), std::string::npos);
  EXPECT_NE(parseError({"--count", "1", "--count", "2"}).find("--count"), std::string::npos);
  EXPECT_NE(parseError({"stray"}).find("unexpected argument 'stray'"), std::string::npos);
  const std::string flag = parseError({"--flag", "maybe"});
  EXPECT_NE(flag.find("--flag"), std::string::npos) << flag;
  EXPECT_NE(flag.find("maybe"), std::string::npos) << flag;
}

TEST(CommandLine, RangeChecksNameFlagAndValue)
{
  EXPECT_EQ(parseError({"--count", "1"}), "");
  EXPECT_EQ(parseError({"--count", "0"}), "--count must be >= 1 (got 0)");
  EXPECT_NE(parseError({"--level", "11"}).find("--level must be in [-10, 10] (got 11)"), std::string::npos);
  EXPECT_NE(parseError({"--level", "nan"}).find("--level"), std::string::npos);
  EXPECT_NO_THROW(cli::notNan("--x")(std::numeric_limits<double>::infinity()));
  EXPECT_THROW(cli::notNan("--x")(std::nan("")), cli::UsageError);
  EXPECT_NO_THROW(cli::oneOf("--m", {"a", "b"})("b"));
  EXPECT_EQ(ajl_test_support::errorOf<cli::UsageError>([] { cli::oneOf("--m", {"a", "b"})("c"); }),
            "--m: unknown 'c' (known: a, b)");
}

TEST(CommandLine, OnOffSpellings)
{
  for (const char* on : {"on", "true", "yes", "1"})
  {
    Values v;
    cli::parse({"--flag", on}, describe(v));
    EXPECT_TRUE(v.flag.value) << on;
  }
  for (const char* off : {"off", "false", "no", "0"})
  {
    Values v;
    v.flag.value = true;
    cli::parse({"--flag", off}, describe(v));
    EXPECT_FALSE(v.flag.value) << off;
  }
}

TEST(CommandLine, ListsAndNumbers)
{
  EXPECT_EQ(cli::splitList("a,,b,"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(cli::splitList("/opt/ros:/ws/devel", ':'), (std::vector<std::string>{"/opt/ros", "/ws/devel"}));
  EXPECT_TRUE(cli::splitList("").empty());
  EXPECT_TRUE(std::isinf(cli::parseNumber("--d", "inf")));
  EXPECT_LT(cli::parseNumber("--d", "-inf"), 0.0);
  EXPECT_DOUBLE_EQ(cli::parseNumber("--d", "1e-3"), 1e-3);
  EXPECT_THROW(cli::parseNumber("--d", "nan"), cli::UsageError);
  EXPECT_THROW(cli::parseNumber("--d", "1.5x"), cli::UsageError);
  EXPECT_EQ(cli::parseNumberList("--k", "0.5,2,5"), (std::vector<double>{0.5, 2.0, 5.0}));
  EXPECT_THROW(cli::parseNumberList("--k", ","), cli::UsageError);
  EXPECT_EQ(cli::parseIntList("--s", "35,100"), (std::vector<int>{35, 100}));
  EXPECT_EQ(ajl_test_support::errorOf<cli::UsageError>([] { cli::parseIntList("--s", "35,1e2"); }),
            "--s: expected an integer, got '1e2'");
}

TEST(CommandLine, RunMapsErrorsToExitCodes)
{
  std::ostringstream err;
  EXPECT_EQ(cli::run("tool", err, [] { return 0; }), cli::kExitOk);
  EXPECT_EQ(cli::run("tool", err, [] { return 3; }), 3);
  EXPECT_TRUE(err.str().empty());
  EXPECT_EQ(cli::run("tool", err, []() -> int { throw cli::UsageError("--x is required"); }), cli::kExitUsage);
  EXPECT_EQ(err.str(), "tool: error: --x is required\n");
  err.str("");
  EXPECT_EQ(cli::run("tool", err, []() -> int { throw std::runtime_error("disk full"); }), cli::kExitFailure);
  EXPECT_EQ(err.str(), "tool: error: disk full\n");
}

TEST(CommandLine, HelpIsGeneratedFromTheOptions)
{
  int count = 3;
  cli::CommandLine cl("tool [options] DIR...", "Does things.");
  cl.options().add_options()("count", po::value<int>(&count)->default_value(3)->value_name("N"), "a count");
  cl.group("More").add_options()("extra", "an extra switch");
  const std::string help = cl.help();
  EXPECT_EQ(help.rfind("usage: tool [options] DIR...\n\nDoes things.\n\nOptions:\n", 0), 0u) << help;
  EXPECT_NE(help.find("-h [ --help ]"), std::string::npos) << help;
  EXPECT_NE(help.find("--count N (=3)"), std::string::npos) << help;
  EXPECT_LT(help.find("--count"), help.find("More:"));
  EXPECT_LT(help.find("More:"), help.find("--extra"));
  std::ostringstream out;
  po::variables_map vm;
  EXPECT_FALSE(cl.parse({"--help"}, out, vm));  // the tool exits 0
  EXPECT_EQ(out.str(), help);
  out.str("");
  EXPECT_TRUE(cl.parse({"--count", "4", "--extra"}, out, vm));
  EXPECT_TRUE(out.str().empty());
  EXPECT_EQ(count, 4);
  EXPECT_EQ(vm.count("extra"), 1u);
}

TEST(CommandLine, PositionalArgumentsWhereTheToolTakesThem)
{
  std::vector<std::string> dirs;
  cli::CommandLine cl("tool DIR...", "Takes directories.");
  cl.options().add_options()("fast", "a switch");
  cl.positional("dir", po::value<std::vector<std::string>>(&dirs));
  po::variables_map vm;
  std::ostringstream out;
  ASSERT_TRUE(cl.parse({"a", "--fast", "b"}, out, vm));
  EXPECT_EQ(dirs, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(cl.help().find("--dir"), std::string::npos);  // hidden
  EXPECT_THROW(cl.parse({"a", "--slow"}, out, vm), cli::UsageError);
}

TEST(CommandLine, ArgumentsSkipTheProgramName)
{
  const char* argv[] = {"prog", "--a", "b"};
  EXPECT_EQ(cli::arguments(3, argv), (std::vector<std::string>{"--a", "b"}));
  EXPECT_TRUE(cli::arguments(1, argv).empty());
}
