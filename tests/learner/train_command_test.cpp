// `swarmrl train --local`, `--resume`, `report` and `eval --policy
// checkpoint:` through the real binary on a tiny mission.
#include <gtest/gtest.h>

#include "swarmrl_binary.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {
namespace fs = std::filesystem;

using Result = swarmrl::testing::CommandResult;
Result run(const std::string& args) { return swarmrl::testing::run_swarmrl(args); }
using swarmrl::testing::slurp;

class TrainCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("swarmrl_train_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    config_ = root_ / "tiny.pbtxt";
    std::ofstream(config_) << "env { width: 4 height: 4 num_obstacles: 1 }\n"
                              "model { hidden_sizes: [16] }\n"
                              "ppo { train_batch_size: 200 minibatch_size: 50 num_epochs: 2 }\n"
                              "actor { num_envs: 2 fragment_length: 20 num_actors: 2 }\n"
                              "trainer { eval_episodes: 10 }\n";
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string train(const std::string& extra) const {
    return "train --local --config " + config_.string() + " --runs-dir " + root_.string() + " " + extra;
  }
  fs::path root_, config_;
};

TEST_F(TrainCommand, WritesTheRunDirectoryAndResumes) {
  Result r = run(train("--run r --iterations 2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path dir = root_ / "r";
  for (const char* f : {"config.pbtxt", "progress.csv", "result.jsonl", "checkpoints/latest.ckpt",
                        "checkpoints/best.ckpt", "eval/report.json"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const std::string csv = slurp(dir / "progress.csv");
  EXPECT_EQ(csv.rfind("training_iteration,timesteps_total,episode_reward_mean,episode_len_mean,"
                      "episodes_this_iter,full_coverage_rate,kl,entropy,kl_coeff,vf_loss,policy_loss,steps_per_s",
                      0),
            0u)
      << csv;
  EXPECT_NE(slurp(dir / "config.pbtxt").find("width: 4"), std::string::npos);
  EXPECT_NE(r.output.find("iter 2/2"), std::string::npos) << r.output;  // piped: plain lines

  // Same run again without --resume: refused; with --resume: goes on to iteration 3.
  r = run(train("--run r --iterations 2"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  r = run(train("--run r --iterations 3 --resume"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("at iteration 2"), std::string::npos) << r.output;
  std::istringstream rows(slurp(dir / "progress.csv"));
  std::string line;
  int n = 0;
  while (std::getline(rows, line)) ++n;
  EXPECT_EQ(n, 4);  // header + 3 iterations

  // Evaluating the checkpoint.
  r = run("eval --config " + (dir / "config.pbtxt").string() + " --policy checkpoint:" +
          (dir / "checkpoints/best.ckpt").string() + " --deterministic --episodes 5 --out " + (root_ / "ev").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(root_ / "ev/report.json"));
}

TEST_F(TrainCommand, RefusesCorruptOrForeignCheckpoints) {
  ASSERT_EQ(run(train("--run r --iterations 1")).exit_code, 0);
  const fs::path latest = root_ / "r/checkpoints/latest.ckpt";
  const std::string good = slurp(latest);
  std::string bad = good;
  bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 1);
  std::ofstream(latest, std::ios::binary | std::ios::trunc) << bad;
  Result r = run(train("--run r --iterations 2 --resume"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("latest.ckpt"), std::string::npos) << r.output;
  std::ofstream(latest, std::ios::binary | std::ios::trunc) << good.substr(0, good.size() - 7);
  r = run(train("--run r --iterations 2 --resume"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  std::ofstream(latest, std::ios::binary | std::ios::trunc) << good;
  r = run(train("--run r --iterations 2 --resume --set env.width=5"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("another env/model config"), std::string::npos) << r.output;
  r = run("eval --policy checkpoint:" + (root_ / "nope.ckpt").string() + " --out " + (root_ / "ev").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("nope.ckpt"), std::string::npos) << r.output;
}

TEST_F(TrainCommand, BadInputIsNamed) {
  Result r = run(train("--run r --set ppo.minibatch_size=0 --iterations 1"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("ppo.minibatch_size"), std::string::npos) << r.output;
  r = run(train("--run r --set ppo.nonsense=1"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("nonsense"), std::string::npos) << r.output;
  r = run(train("--run r --iterations 0"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("never stop"), std::string::npos) << r.output;
  r = run(train("--resume"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--run NAME"), std::string::npos) << r.output;
}

TEST_F(TrainCommand, ReportDrawsTheFigures) {
  ASSERT_EQ(run(train("--run r --iterations 2")).exit_code, 0);
  const Result r = run("report --run " + (root_ / "r").string() + " --episodes 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"report.md", "figures/fig3_learning_curve.png", "figures/fig4_visit_histogram.png",
                        "figures/fig5_wind_load.png", "figures/fig2_mission_policy.png",
                        "figures/fig2_mission_baseline.png", "figures/fig2_mission_baseline-wind.png",
                        "eval/policy/report.json", "eval/baseline-wind/report.json"}) {
    EXPECT_TRUE(fs::exists(root_ / "r" / f)) << f;
    EXPECT_GT(fs::file_size(root_ / "r" / f), 100u) << f;
  }
  EXPECT_NE(slurp(root_ / "r/report.md").find("| full-coverage rate |"), std::string::npos);
}

}  // namespace
