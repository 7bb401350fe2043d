// The program as a user meets it: help, version, exit codes and error messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "tests/run_otslam.h"

namespace {

using ::testing::HasSubstr;

using otslam::cli_testing::Outcome;
using otslam::cli_testing::RunOtslam;

TEST(Cli, HelpListsSubcommands) {
  const Outcome out = RunOtslam("--help");
  EXPECT_EQ(out.exit_code, 0);
  EXPECT_THAT(out.output, HasSubstr("Subcommands:"));
  EXPECT_THAT(out.output, HasSubstr("backends"));
}

TEST(Cli, EverySubcommandHasItsOwnHelp) {
  const Outcome all = RunOtslam("--help");
  // Subcommand names are the first word of the indented lines after "Subcommands:".
  const auto start = all.output.find("Subcommands:");
  ASSERT_NE(start, std::string::npos);
  std::istringstream lines(all.output.substr(start));
  std::string line;
  std::getline(lines, line);
  int checked = 0;
  while (std::getline(lines, line) && line.rfind("  ", 0) == 0) {
    const std::string name = line.substr(2, line.find(' ', 2) - 2);
    const Outcome out = RunOtslam(name + " --help");
    EXPECT_EQ(out.exit_code, 0) << name;
    EXPECT_THAT(out.output, HasSubstr("Usage:")) << name;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(Cli, VersionPrintsTheProjectVersion) {
  const Outcome out = RunOtslam("--version");
  EXPECT_EQ(out.exit_code, 0);
  EXPECT_THAT(out.output, HasSubstr("otslam 0."));
}

TEST(Cli, UnknownOptionExitsTwoWithMessage) {
  const Outcome out = RunOtslam("backends --frobnicate");
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_THAT(out.output, HasSubstr("--frobnicate"));
  EXPECT_THAT(out.output, HasSubstr("otslam --help"));
}

TEST(Cli, UnknownSubcommandAndMissingSubcommandExitTwo) {
  EXPECT_EQ(RunOtslam("fly").exit_code, 2);
  EXPECT_EQ(RunOtslam("").exit_code, 2);
  EXPECT_EQ(RunOtslam("backends --bogus").exit_code, 2);
}

}  // namespace
