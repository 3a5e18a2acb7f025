// The one config path, seen from outside: what `swarmrl train --set` resolves
// is what the learner and actor processes run with (they read the run's
// config.pbtxt, never a re-assembled --set list), and a bad value of any
// section is refused before a process or a DDS participant starts.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "idl/config_io.h"
#include "learner/checkpoint.h"
#include "tests/common/files.h"
#include "tests/common/progress_csv.h"
#include "tests/common/swarmrl_binary.h"
#include "tests/integration/dds_test_util.h"
#include "tests/integration/process_harness.h"

namespace swarmrl {
namespace {

using namespace std::chrono_literals;

const std::string& kConfig = testing::kTinyConfig;

class ConfigPathTest : public ::testing::Test {
 protected:
  testing::ScratchDir scratch_{"config_path", /*keep_on_failure=*/true};
  const std::filesystem::path dir_ = scratch_.path();
};

TEST_F(ConfigPathTest, SetReachesTheLearnerAndTheActorUnchanged) {
  const std::string vendor = testing::vendors().front();
  // tiny.pbtxt has num_envs 2, fragment_length 25, r_new 1: every value below
  // differs, so a child that re-derived its config would show it.
  testing::ChildProcess train(
      {"train", "--config", kConfig, "--actors", "1", "--iterations", "2", "--set", "env.r_new=0.25", "--set",
       "actor.num_envs=3", "--set", "actor.fragment_length=7", "--set", "ppo.train_batch_size=84", "--set",
       "trainer.eval_episodes=0", "--run", "r", "--runs-dir", dir_.string(), "--transport", vendor, "--domain",
       std::to_string(testing::test_domain(140, vendor))},
      (dir_ / "train.log").string());
  ASSERT_EQ(train.wait(90s), 0) << train.log();
  const std::string log = train.log();
  EXPECT_EQ(log.find("--set"), std::string::npos) << log;

  // The learner wrote the config it ran with.
  const pb::Config learned = config::load_config_file((dir_ / "r" / "config.pbtxt").string());
  EXPECT_FLOAT_EQ(learned.env().r_new(), 0.25f);
  EXPECT_EQ(learned.actor().num_envs(), 3);
  EXPECT_EQ(learned.actor().fragment_length(), 7);
  EXPECT_EQ(learned.actor().num_actors(), 1);
  EXPECT_EQ(learned.trainer().iterations(), 2);
  const pb::Checkpoint ckpt = learner::read_checkpoint((dir_ / "r" / "checkpoints" / "latest.ckpt").string());
  EXPECT_FLOAT_EQ(ckpt.config().env().r_new(), 0.25f);

  // The actor's fragments carried the learner's config hash (env and model,
  // r_new included) and were made with 3 envs x 7 steps each.
  const auto csv = testing::read_progress((dir_ / "r" / "progress.csv").string());
  ASSERT_EQ(csv.rows.size(), 2u) << log;
  double fragments = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_EQ(csv.at(i, "dropped_config_hash"), 0);
    EXPECT_EQ(csv.at(i, "dropped_bad_shape"), 0);
    fragments += csv.at(i, "num_fragments");
  }
  ASSERT_GT(fragments, 0);
  EXPECT_EQ(csv.at(1, "env_steps_total") / fragments, 3 * 7);
}

TEST_F(ConfigPathTest, AnInvalidActorValueIsRefusedBeforeAnyProcessStarts) {
  const auto r = testing::run_swarmrl("train --config " + kConfig + " --set actor.fragment_length=0 --run bad" +
                                      " --runs-dir " + dir_.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("actor.fragment_length: 0; expected 1 to 100000"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("learner pid"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "bad")) << "a run directory was made for a refused config";
}

// The learner and actor commands take the same validator as train (they
// used to skip the actor section).
TEST_F(ConfigPathTest, LearnerAndActorRefuseWhatTrainRefuses) {
  const auto a = testing::run_swarmrl("actor --config " + kConfig + " --set actor.num_envs=0 --run bad --actor-id 0");
  EXPECT_EQ(a.exit_code, 1) << a.output;
  EXPECT_NE(a.output.find("actor.num_envs: 0; expected 1 to 4096"), std::string::npos) << a.output;
  const auto l = testing::run_swarmrl("learner --config " + kConfig + " --set actor.num_actors=300 --run bad" +
                                      " --runs-dir " + dir_.string());
  EXPECT_EQ(l.exit_code, 1) << l.output;
  EXPECT_NE(l.output.find("actor.num_actors: 300; expected 1 to 256"), std::string::npos) << l.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "bad"));
}

}  // namespace
}  // namespace swarmrl
