#include "run_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "checkpoint.h"
#include "config_io.h"
#include "progress_line.h"
#include "training_session.h"

namespace swarmrl::learner {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class RunDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("swarmrl_run_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(RunDirTest, WritesCsvAndJsonlRowsWithAFixedHeader) {
  RunDirectory run((root_ / "r").string(), false);
  MetricsRow a;
  a.set("training_iteration", 1);
  a.set("episode_reward_mean", -12.5);
  run.append_metrics(a);
  MetricsRow b;
  b.set("training_iteration", 2);
  b.set("episode_reward_mean", std::nan(""));
  b.set("extra", 3);  // a late column goes to result.jsonl, not the CSV header
  run.append_metrics(b);
  EXPECT_EQ(slurp(root_ / "r/progress.csv"), "training_iteration,episode_reward_mean\n1,-12.5\n2,NaN\n");
  EXPECT_EQ(slurp(root_ / "r/result.jsonl"),
            "{\"training_iteration\":1,\"episode_reward_mean\":-12.5}\n"
            "{\"training_iteration\":2,\"episode_reward_mean\":null,\"extra\":3}\n");
}

TEST_F(RunDirTest, RefusesToOverwriteARunAndResumesOnlyWithACheckpoint) {
  const std::string dir = (root_ / "r").string();
  EXPECT_THROW(RunDirectory(dir, true), std::runtime_error);  // nothing to resume
  {
    RunDirectory run(dir, false);
    MetricsRow a;
    a.set("training_iteration", 1);
    run.append_metrics(a);
  }
  EXPECT_THROW(RunDirectory(dir, false), std::runtime_error);
}

TEST_F(RunDirTest, KeepsTheLastCheckpointsAndTheBest) {
  RunDirectory run((root_ / "r").string(), false);
  pb::Config config;
  config::resolve_defaults(config);
  pb::Checkpoint c;
  *c.mutable_config() = config;
  c.add_weights(1.0f);
  for (int i = 1; i <= 5; ++i) {
    c.set_iteration(i);
    run.save_checkpoint(c, i, i == 2, 1, 2);
  }
  EXPECT_TRUE(fs::exists(root_ / "r/checkpoints/iteration_000005.ckpt"));
  EXPECT_TRUE(fs::exists(root_ / "r/checkpoints/iteration_000004.ckpt"));
  EXPECT_FALSE(fs::exists(root_ / "r/checkpoints/iteration_000003.ckpt"));
  EXPECT_EQ(read_checkpoint(run.best_checkpoint()).iteration(), 2);
  EXPECT_EQ(read_checkpoint(run.latest_checkpoint()).iteration(), 5);
}

TEST_F(RunDirTest, SessionResumesWhereItStopped) {
  pb::Config config;
  config::resolve_defaults(config);
  config.mutable_model()->clear_hidden_sizes();
  config.mutable_model()->add_hidden_sizes(4);
  config.mutable_trainer()->set_iterations(2);
  config.mutable_ppo()->set_minibatch_size(2);
  config.mutable_ppo()->set_num_epochs(1);
  TrajectoryFragment f;
  f.obs_size = 3;
  f.num_actions = 4;
  const float obs[3] = {1, 2, 3}, logits[4] = {0, 0, 0, 0};
  f.push(obs, 1, 2.0f, std::log(0.25f), logits, 0.0f, true, false, 0);
  f.push(obs, 2, -1.0f, std::log(0.25f), logits, 0.0f, true, false, 0);
  f.episodes.push_back({1.0, 1, true, 1.0});
  SessionOptions opts;
  opts.run_dir = (root_ / "s").string();
  opts.progress = false;
  std::vector<float> weights;
  {
    TrainingSession s(config, 3, 4, opts);
    s.train_iteration({f}, MetricsRow{}, {Rng(9).state()});
    EXPECT_FALSE(s.done());
    s.train_iteration({f}, MetricsRow{}, {Rng(9).state()});
    EXPECT_TRUE(s.done());
    weights = s.weights();
  }
  config.mutable_trainer()->set_iterations(3);
  opts.resume = true;
  TrainingSession r(config, 3, 4, opts);
  EXPECT_EQ(r.iteration(), 2);
  EXPECT_EQ(r.policy_version(), 2);
  EXPECT_EQ(r.weights(), weights);
  ASSERT_EQ(r.resumed_worker_rngs().size(), 1u);
  EXPECT_EQ(r.resumed_worker_rngs()[0], Rng(9).state());
  const MetricsRow row = r.train_iteration({f}, MetricsRow{}, {});
  EXPECT_EQ(row.get("training_iteration"), 3);
  EXPECT_EQ(row.get("timesteps_total"), 6);
  EXPECT_EQ(row.get("full_coverage_rate"), 1.0);
  // Another env config refuses to resume.
  config.mutable_env()->set_width(6);
  EXPECT_THROW(TrainingSession(config, 3, 4, opts), CheckpointError);
}

TEST(ProgressLine, PlainLinesWhenPipedRedrawnOnATerminal) {
  ProgressInfo info;
  info.iteration = 3;
  info.iterations = 10;
  info.timesteps = 12000;
  info.steps_per_s = 4000;
  info.reward_mean = -50.25;
  info.coverage_rate = 0.5;
  info.kl = 0.01;
  info.entropy = 1.2;
  info.time_left_s = 75;
  EXPECT_EQ(format_progress(info),
            "iter 3/10  steps 12000  4000 steps/s  reward -50.2  coverage 50%  kl 0.0100  entropy 1.200  left 1:15");
  char* buf = nullptr;
  std::size_t size = 0;
  std::FILE* mem = open_memstream(&buf, &size);
  {
    ProgressLine piped(mem, false);
    piped.update(info);
    piped.update(info);
  }
  std::fflush(mem);
  EXPECT_EQ(std::string(buf, size), format_progress(info) + "\n" + format_progress(info) + "\n");
  std::fclose(mem);
  std::free(buf);
  mem = open_memstream(&buf, &size);
  {
    ProgressLine tty(mem, true);
    tty.update(info);
  }
  std::fflush(mem);
  EXPECT_EQ(std::string(buf, size), "\r\033[2K" + format_progress(info) + "\n");
  std::fclose(mem);
  std::free(buf);
}

}  // namespace
}  // namespace swarmrl::learner
