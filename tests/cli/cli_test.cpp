// Runs the real `swarmrl` binary and checks exit codes and messages.
#include <gtest/gtest.h>

#include "swarmrl_binary.h"

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {

using Result = swarmrl::testing::CommandResult;
Result run(const std::string& args) { return swarmrl::testing::run_swarmrl(args); }

TEST(Cli, VersionListsBothVendors) {
  const Result r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("swarmrl "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fastdds"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cyclonedds"), std::string::npos) << r.output;
}

TEST(Cli, HelpListsSubcommands) {
  const Result r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("version"), std::string::npos) << r.output;
}

TEST(Cli, UnknownSubcommandExitsTwo) {
  const Result r = run("fly-to-the-moon");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("fly-to-the-moon"), std::string::npos) << r.output;
}

TEST(Cli, UnknownFlagExitsTwo) {
  const Result r = run("version --frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("frobnicate"), std::string::npos) << r.output;
}

TEST(Cli, NoSubcommandExitsTwo) {
  const Result r = run("");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
