#include "actor/checkpoint_policy.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "env/coverage_env.h"
#include "env/obs_layout.h"
#include "idl/config_io.h"
#include "learner/action_mask.h"
#include "learner/categorical.h"
#include "learner/checkpoint.h"
#include "learner/trainer.h"

namespace swarmrl::actor {
namespace {
namespace fs = std::filesystem;

class CheckpointPolicyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (fs::temp_directory_path() / ("swarmrl_policy_" + std::to_string(::getpid()) + ".ckpt"))
                .string();
    config::resolve_defaults(config_);
    config_.mutable_env()->set_width(5);
    config_.mutable_env()->set_height(5);
    config_.mutable_env()->set_num_obstacles(1);
    config_.mutable_model()->clear_hidden_sizes();
    config_.mutable_model()->add_hidden_sizes(12);
    scenario_ = env::Scenario::from_config(config_.env());
    trainer_ = std::make_unique<learner::Trainer>(learner::ModelSpec::from_config(config_),
                                                  learner::PpoParams{}, 4);
    pb::Checkpoint c;
    *c.mutable_config() = config_;
    c.set_config_hash(config::config_hash(config_));
    learner::store_trainer_state(*trainer_, c);
    learner::write_checkpoint(path_, c);
  }
  void TearDown() override { fs::remove(path_); }

  std::string path_;
  pb::Config config_;
  env::Scenario scenario_;
  std::unique_ptr<learner::Trainer> trainer_;
};

TEST_F(CheckpointPolicyTest, DeterministicActsGreedilyWithTheCheckpointWeights) {
  CheckpointPolicy policy(path_, scenario_, true, 0);
  env::CoverageEnv env(scenario_);
  std::vector<float> obs(static_cast<std::size_t>(scenario_.num_uavs) * scenario_.obs_size());
  env.reset(11, obs.data());
  std::int32_t actions[2];
  policy.act(env, obs.data(), actions);
  learner::InferenceModel reference(trainer_->model().spec(), 2);
  reference.set_weights(trainer_->weights(), 0);
  reference.evaluate_policy(obs.data(), 2);
  for (int i = 0; i < 2; ++i)
    EXPECT_EQ(actions[i], learner::greedy_action(reference.logits() + 4 * i, 4));
}

TEST_F(CheckpointPolicyTest, SamplingIsSeeded) {
  CheckpointPolicy a(path_, scenario_, false, 3), b(path_, scenario_, false, 3);
  env::CoverageEnv env(scenario_);
  std::vector<float> obs(static_cast<std::size_t>(scenario_.num_uavs) * scenario_.obs_size());
  env.reset(1, obs.data());
  for (int k = 0; k < 20; ++k) {
    std::int32_t x[2], y[2];
    a.act(env, obs.data(), x);
    b.act(env, obs.data(), y);
    EXPECT_EQ(x[0], y[0]);
    EXPECT_EQ(x[1], y[1]);
  }
}

TEST_F(CheckpointPolicyTest, RefusesAScenarioOfAnotherObservationSize) {
  pb::EnvConfig other = config_.env();
  other.set_width(6);
  try {
    CheckpointPolicy p(path_, env::Scenario::from_config(other), true, 0);
    FAIL() << "accepted a scenario with other observations";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("observations of size"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CheckpointPolicy("/nonexistent/x.ckpt", scenario_, true, 0),
               learner::CheckpointError);
}

// Issue 28: a LOCAL checkpoint flies other grids than its own. Its shield
// must read the neighbour offsets with the flown grid's divisors (width - 1):
// read with the trained 20x20 grid's, a UAV two cells east on 12x12 looks
// more than two cells away, and the move next to it is allowed.
TEST(CheckpointPolicyOnAnotherGrid, TheShieldReadsTheGridItFlies) {
  pb::Config trained;
  config::resolve_defaults(trained);
  pb::EnvConfig& e = *trained.mutable_env();
  e.set_width(20);
  e.set_height(20);
  e.set_num_uavs(8);
  e.set_num_obstacles(0);
  e.set_observation(pb::LOCAL);
  trained.mutable_model()->clear_hidden_sizes();
  trained.mutable_model()->add_hidden_sizes(8);
  trained.mutable_model()->set_action_mask(pb::ModelConfig::SHIELD);
  config::resolve_defaults(trained);
  const learner::Trainer trainer(learner::ModelSpec::from_config(trained), learner::PpoParams{}, 4);
  pb::Checkpoint c;
  *c.mutable_config() = trained;
  c.set_config_hash(config::config_hash(trained));
  learner::store_trainer_state(trainer, c);

  pb::EnvConfig flown_env = trained.env();
  flown_env.set_width(12);
  flown_env.set_height(12);
  flown_env.set_num_uavs(2);
  const env::Scenario flown = env::Scenario::from_config(flown_env);
  CheckpointPolicy policy(c, flown, true, 0);
  env::CoverageEnv env(flown);
  env::EpisodeSetup setup;
  setup.starts = {{5, 5}, {7, 5}};
  setup.conditions = {0.9, 0.3};
  std::vector<float> obs(static_cast<std::size_t>(flown.num_uavs) * flown.obs_size());
  env.reset(setup, obs.data());

  const auto flown_mask =
      learner::ActionMask::from_config(trained.model(), env::ObsLayout::of(flown));
  const auto trained_mask = learner::ActionMask::from_config(
      trained.model(), env::ObsLayout::of(env::Scenario::from_config(trained.env())));
  const unsigned want = flown_mask.allowed(obs.data());
  EXPECT_EQ(want & (1u << 1), 0u) << "east, next to UAV 1, is masked";
  EXPECT_EQ(policy.mask().allowed(obs.data()), want);
  EXPECT_NE(trained_mask.allowed(obs.data()), want)
      << "the trained grid's layout reads it otherwise";
}

}  // namespace
}  // namespace swarmrl::actor
