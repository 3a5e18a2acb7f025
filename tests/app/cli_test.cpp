// Runs the real `swarmrl` binary and checks exit codes and messages.
#include <gtest/gtest.h>

#include "tests/common/swarmrl_binary.h"

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {

using Result = swarmrl::testing::CommandResult;
Result run(const std::string& args) { return swarmrl::testing::run_swarmrl(args); }

// A line "  <name>  <description>": indented, the name, blanks, then text.
bool lists_on_own_line(const std::string& text, const std::string& name) {
  std::size_t start = 0;
  while (start < text.size()) {
    auto end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    const auto first = line.find_first_not_of(' ');
    if (first == 0 || first == std::string::npos || line.compare(first, name.size(), name) != 0) {
      continue;
    }
    const auto after = first + name.size();
    const auto desc = line.find_first_not_of(' ', after);
    if (after < line.size() && line[after] == ' ' && desc != std::string::npos) return true;
  }
  return false;
}

TEST(Cli, VersionListsBothVendors) {
  const Result r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("swarmrl "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fastdds"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cyclonedds"), std::string::npos) << r.output;
}

// Every subcommand stands on a line of its own in the Subcommands section
// (the --version flag elsewhere in the help does not count).
TEST(Cli, HelpListsSubcommands) {
  const Result r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  const auto section = r.output.find("Subcommands:");
  ASSERT_NE(section, std::string::npos) << r.output;
  const std::string listed = r.output.substr(section);
  for (const char* name : {"version", "learner", "actor", "monitor", "train", "rollout", "eval",
                           "render", "mission", "uav", "report", "bench", "security"}) {
    EXPECT_TRUE(lists_on_own_line(listed, name)) << name << " is not listed:\n" << listed;
  }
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

// A bad --set value is one line of ours naming the field and what was
// expected, with no protobuf log line before it.
TEST(Cli, BadSetValueIsOneLineOfOurs) {
  const Result r =
      run("rollout --episodes 1 --log /dev/null --set transport.vendor=cyclonedds --set "
          "env.width=wide");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--set transport.vendor: 'cyclonedds' is not valid; expected one of"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("libprotobuf"), std::string::npos) << r.output;
  const Result list = run("rollout --episodes 1 --log /dev/null --set model.hidden_sizes=64,x");
  EXPECT_NE(list.exit_code, 0) << list.output;
  EXPECT_EQ(list.output.find("libprotobuf"), std::string::npos) << list.output;
}

}  // namespace
