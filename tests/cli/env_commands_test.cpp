// `swarmrl rollout`, `eval`, `render`, `bench env` through the real binary.
#include <gtest/gtest.h>

#include "swarmrl_binary.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

using Result = swarmrl::testing::CommandResult;
Result run(const std::string& args) { return swarmrl::testing::run_swarmrl(args); }
using swarmrl::testing::slurp;

class EnvCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarmrl_env_cmd_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(EnvCommands, RolloutSameSeedSameBytes) {
  const std::string config = std::string(SWARMRL_SOURCE_DIR) + "/configs/paper.pbtxt";
  for (const char* name : {"a.jsonl", "b.jsonl"}) {
    const Result r = run("rollout --config " + config + " --policy random --episodes 4 --seed 9 --log-obs --log " + path(name));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const std::string a = slurp(path("a.jsonl"));
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, slurp(path("b.jsonl")));
  EXPECT_NE(a.find("\"obs\":[["), std::string::npos);
  ASSERT_EQ(run("rollout --policy random --episodes 4 --seed 10 --log-obs --log " + path("c.jsonl")).exit_code, 0);
  EXPECT_NE(a, slurp(path("c.jsonl")));
}

TEST_F(EnvCommands, RolloutTakesSetOverrides) {
  const Result r = run("rollout --policy baseline --set env.num_uavs=3 --set env.wind=CONTINUOUS --log " +
                       path("a.jsonl"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto first = nlohmann::json::parse(slurp(path("a.jsonl")).substr(0, slurp(path("a.jsonl")).find('\n')));
  EXPECT_EQ(first["scenario"]["num_uavs"], 3);
  EXPECT_EQ(first["scenario"]["wind"], "CONTINUOUS");
  EXPECT_EQ(first["starts"].size(), 3u);
}

TEST_F(EnvCommands, BadInputExitsNonzeroNamingTheProblem) {
  Result r = run("rollout --policy nonsense --log " + path("a.jsonl"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("unknown policy 'nonsense'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("random, baseline, baseline-wind"), std::string::npos) << r.output;
  r = run("rollout --set env.num_uavs=5 --log " + path("a.jsonl"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("env.num_uavs=5"), std::string::npos) << r.output;
  r = run("eval --set env.max_visits=0 --out " + path("ev"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("env.max_visits"), std::string::npos) << r.output;
  r = run("rollout --episodes 0 --log " + path("a.jsonl"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run("rollout --policy random");  // --log missing
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run("render --log " + path("missing.jsonl") + " --out " + path("x.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST_F(EnvCommands, EvalWritesReportAndTable) {
  const Result r = run("eval --policy baseline-wind --episodes 30 --seed 3 --out " + path("ev") + " --log " +
                       path("ev.jsonl"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("full_coverage_rate"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wind load"), std::string::npos) << r.output;
  const auto report = nlohmann::json::parse(slurp(path("ev") + "/report.json"));
  EXPECT_EQ(report["missions"], 30);
  EXPECT_EQ(report["full_coverage_rate"], 1.0);
  EXPECT_TRUE(report["wind_load"]["bad"].contains("CROSS"));
  EXPECT_TRUE(fs::exists(path("ev") + "/config.pbtxt"));
  // The episode log holds the same 30 missions.
  std::istringstream log(slurp(path("ev.jsonl")));
  std::string line;
  int ends = 0;
  while (std::getline(log, line)) ends += line.rfind("{\"type\":\"end\"", 0) == 0;
  EXPECT_EQ(ends, 30);
}

TEST_F(EnvCommands, RenderWritesPngAndGif) {
  ASSERT_EQ(run("rollout --policy baseline --episodes 2 --seed 1 --log " + path("a.jsonl")).exit_code, 0);
  const Result r = run("render --log " + path("a.jsonl") + " --episode 1 --out " + path("e.png") + " --gif " +
                       path("e.gif"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string png = slurp(path("e.png"));
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(slurp(path("e.gif")).substr(0, 6), "GIF89a");
  const Result missing = run("render --log " + path("a.jsonl") + " --episode 7 --out " + path("f.png"));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("no episode 7"), std::string::npos) << missing.output;
  std::ofstream(path("bad.jsonl")) << "{\"type\":\"episode\",\"episode\":0}\nnot json\n";
  const Result bad = run("render --log " + path("bad.jsonl") + " --out " + path("g.png"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("bad.jsonl:1"), std::string::npos) << bad.output;
}

TEST_F(EnvCommands, BenchEnvPrintsTheFigureLast) {
  const Result r = run("bench env --seconds 0.2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto last = r.output.rfind("env_agent_steps_per_s: ");
  ASSERT_NE(last, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\n', last), r.output.size() - 1) << "not the last line: " << r.output;
  EXPECT_GT(std::stod(r.output.substr(last + 23)), 0.0);
}

}  // namespace
