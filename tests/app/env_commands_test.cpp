// `swarmrl rollout`, `eval`, `render`, `bench env` through the real binary.
#include <gtest/gtest.h>

#include "tests/common/swarmrl_binary.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using Result = swarmrl::testing::CommandResult;
Result run(const std::string& args) { return swarmrl::testing::run_swarmrl(args); }
using swarmrl::testing::slurp;

class EnvCommands : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return scratch_.file(name); }
  swarmrl::testing::ScratchDir scratch_{"env_cmd"};
};

TEST_F(EnvCommands, RolloutSameSeedSameBytes) {
  const std::string config = std::string(SWARMRL_SOURCE_DIR) + "/configs/paper.pbtxt";
  for (const char* name : {"a.jsonl", "b.jsonl"}) {
    const Result r = run("rollout --config " + config +
                         " --policy random --episodes 4 --seed 9 --log-obs --log " + path(name));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const std::string a = slurp(path("a.jsonl"));
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, slurp(path("b.jsonl")));
  EXPECT_NE(a.find("\"obs\":[["), std::string::npos);
  ASSERT_EQ(run("rollout --policy random --episodes 4 --seed 10 --log-obs --log " + path("c.jsonl"))
                .exit_code,
            0);
  EXPECT_NE(a, slurp(path("c.jsonl")));
}

TEST_F(EnvCommands, RolloutTakesSetOverrides) {
  const Result r =
      run("rollout --policy baseline --set env.num_uavs=3 --set env.wind=CONTINUOUS --log " +
          path("a.jsonl"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto first =
      nlohmann::json::parse(slurp(path("a.jsonl")).substr(0, slurp(path("a.jsonl")).find('\n')));
  EXPECT_EQ(first["scenario"]["num_uavs"], 3);
  EXPECT_EQ(first["scenario"]["wind"], "CONTINUOUS");
  EXPECT_EQ(first["starts"].size(), 3u);
}

TEST_F(EnvCommands, BadInputExitsNonzeroNamingTheProblem) {
  Result r = run("rollout --policy nonsense --log " + path("a.jsonl"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("unknown policy 'nonsense'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("random, baseline, baseline-wind, baseline-replan"), std::string::npos)
      << r.output;
  r = run("rollout --set env.num_uavs=65 --log " + path("a.jsonl"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("env.num_uavs=65"), std::string::npos) << r.output;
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
  const Result r = run("eval --policy baseline-wind --episodes 30 --seed 3 --out " + path("ev") +
                       " --log " + path("ev.jsonl"));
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

TEST_F(EnvCommands, EvalRunsBaselineReplan) {
  const Result r =
      run("eval --policy baseline-replan --episodes 30 --seed 3 --set env.num_uavs=3 --out " +
          path("ev"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto report = nlohmann::json::parse(slurp(path("ev") + "/report.json"));
  EXPECT_EQ(report["missions"], 30);
  EXPECT_EQ(report["full_coverage_rate"], 1.0);
  EXPECT_EQ(report["crash_rate"], 0.0);
}

TEST_F(EnvCommands, RenderWritesPngAndGif) {
  ASSERT_EQ(
      run("rollout --policy baseline --episodes 2 --seed 1 --log " + path("a.jsonl")).exit_code, 0);
  const Result r = run("render --log " + path("a.jsonl") + " --episode 1 --out " + path("e.png") +
                       " --gif " + path("e.gif"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string png = slurp(path("e.png"));
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(slurp(path("e.gif")).substr(0, 6), "GIF89a");
  const Result missing =
      run("render --log " + path("a.jsonl") + " --episode 7 --out " + path("f.png"));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("no episode 7"), std::string::npos) << missing.output;
  std::ofstream(path("bad.jsonl")) << "{\"type\":\"episode\",\"episode\":0}\nnot json\n";
  const Result bad = run("render --log " + path("bad.jsonl") + " --out " + path("g.png"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("bad.jsonl:1"), std::string::npos) << bad.output;
}

// A mission with a sudden failure and a wind shift renders (the marks
// themselves: episode_render_test).
TEST_F(EnvCommands, RenderDrawsADynamicMission) {
  ASSERT_EQ(
      run("rollout --policy baseline-replan --episodes 1 --seed 2 --set env.sudden_failure_prob=1 "
          "--set env.wind_shift_prob=1 --log " +
          path("d.jsonl"))
          .exit_code,
      0);
  const std::string log = slurp(path("d.jsonl"));
  const auto end = nlohmann::json::parse(log.substr(log.rfind("{\"type\":\"end\"")));
  ASSERT_EQ(end["failed"], nlohmann::json({false, true})) << log;  // UAV 1 fails in step 7 (seed 2)
  const Result r = run("render --log " + path("d.jsonl") + " --out " + path("d.png") + " --gif " +
                       path("d.gif"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(fs::file_size(path("d.png")), 1000u);
  EXPECT_EQ(slurp(path("d.gif")).substr(0, 6), "GIF89a");
}

// 64 UAVs on 64x64 render to a larger image than the small swarm's 1000 x 820
// (what is drawn at that size: episode_render_test).
TEST_F(EnvCommands, RenderGrowsTheImageWithTheSwarm) {
  ASSERT_EQ(run("rollout --policy baseline --episodes 1 --seed 4 --set env.num_uavs=64 --set "
                "env.width=64 --set env.height=64 --set env.num_obstacles=100 --log " +
                path("s.jsonl"))
                .exit_code,
            0);
  const Result r = run("render --log " + path("s.jsonl") + " --out " + path("s.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string png = slurp(path("s.png"));
  ASSERT_GT(png.size(), 24u);
  ASSERT_EQ(png.substr(12, 4), "IHDR");
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(png[at + k]);
    return v;
  };
  EXPECT_GT(be32(16), 1000u);  // width: the legend's three columns
  EXPECT_GT(be32(20), 1200u);  // height: the map and the legend's rows below it
}

TEST_F(EnvCommands, BenchEnvPrintsTheFigureLast) {
  const Result r = run("bench env --seconds 0.2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto last = r.output.rfind("env_agent_steps_per_s: ");
  ASSERT_NE(last, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\n', last), r.output.size() - 1) << "not the last line: " << r.output;
  EXPECT_GT(std::stod(r.output.substr(last + 23)), 0.0);
}

TEST_F(EnvCommands, BenchEnvOnADynamicConfigMeasuresTheStaticEnvBesideIt) {
  const Result r = run("bench env --seconds 0.2 --config " + std::string(SWARMRL_SOURCE_DIR) +
                       "/configs/dynamic.pbtxt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("dynamics on"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("static_env_agent_steps_per_s: "), std::string::npos) << r.output;
  const auto ratio = r.output.find("dynamic_over_static: ");
  ASSERT_NE(ratio, std::string::npos) << r.output;
  EXPECT_GT(std::stod(r.output.substr(ratio + 21)), 0.0);
  const auto last = r.output.rfind("env_agent_steps_per_s: ");
  EXPECT_EQ(r.output.find('\n', last), r.output.size() - 1) << "not the last line: " << r.output;
}

// configs/dynamic.pbtxt: eval reports the dynamics' metrics, the log holds
// the dynamics' fields.
TEST_F(EnvCommands, EvalOfADynamicConfigReportsAvailabilityAndFailures) {
  const Result r = run("eval --config " + std::string(SWARMRL_SOURCE_DIR) +
                       "/configs/dynamic.pbtxt --policy baseline --episodes 40 --seed 1 --out " +
                       path("dyn") + " --log " + path("dyn.jsonl"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key :
       {"availability", "failure_rate", "wearout_rate", "full_coverage_rate_after_failure",
        "mean_condition_loss_bad", "mean_condition_loss_good"}) {
    EXPECT_NE(r.output.find(key), std::string::npos) << key;
  }
  const auto report = nlohmann::json::parse(slurp(path("dyn") + "/report.json"));
  EXPECT_GT(report["failure_rate"].get<double>(), 0.0);
  EXPECT_LT(report["availability"].get<double>(), 1.0);
  EXPECT_GT(report["mean_condition_loss_bad"].get<double>(), 0.0);
  EXPECT_NE(slurp(path("dyn.jsonl")).find("\"sudden_failure\":[0,"), std::string::npos);
}

TEST_F(EnvCommands, BadDynamicsFieldIsNamed) {
  Result r = run("rollout --set env.wear_head=101 --log " + path("w.jsonl"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("env.wear_head=101"), std::string::npos) << r.output;
  r = run("rollout --set env.wearout_max=0.333 --log " + path("w.jsonl"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("env.wearout_max=0.333"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// `swarmrl replay` (docs/commands.md): exit 0 when every episode replays, 1
// for a mismatch, 3 for a log that is unreadable, garbled or cut (0 for a
// cut one with --allow-cut-end).
TEST_F(EnvCommands, ReplayChecksALogAndSaysWhatIsWrong) {
  ASSERT_EQ(
      run("rollout --policy baseline --episodes 2 --seed 4 --log " + path("a.jsonl")).exit_code, 0);
  Result r = run("replay --log " + path("a.jsonl"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("episode 1: replays exactly"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("replay: 2 episode(s) replay exactly"), std::string::npos) << r.output;

  std::string text = slurp(path("a.jsonl"));
  const std::size_t second = text.find("{\"type\":\"episode\",\"episode\":1");
  std::ofstream(path("cut.jsonl")) << text.substr(0, second + 30);
  r = run("replay --log " + path("cut.jsonl"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("cut after episode 0"), std::string::npos) << r.output;
  r = run("replay --allow-cut-end --log " + path("cut.jsonl"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("replay: 1 episode(s) replay exactly"), std::string::npos) << r.output;

  // The second step's "t" is 2: logged as 3 it is a mismatch named by field.
  const std::size_t t2 = text.find("\"t\":2,");
  std::ofstream(path("bad.jsonl")) << text.replace(t2, 6, "\"t\":3,");
  r = run("replay --log " + path("bad.jsonl"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("MISMATCH at step 2 (line 3): t logged 3, replayed 2"), std::string::npos)
      << r.output;

  r = run("replay --log " + path("missing.jsonl"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("cannot read episode log"), std::string::npos) << r.output;
  std::ofstream(path("junk.jsonl")) << "{\"type\":\"episode\"}\n";
  r = run("replay --log " + path("junk.jsonl"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("line 1: key \"episode\""), std::string::npos) << r.output;
}

}  // namespace
