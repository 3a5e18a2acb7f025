// Fails if learning breaks: PPO on a small 4x4 mission must clearly beat the
// untrained (near-uniform) policy within a few seconds of training.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "actor/rollout_worker.h"
#include "learner/trainer.h"

namespace swarmrl::actor {
namespace {

struct Score {
  double mean_return = 0;
  double complete_rate = 0;
  int episodes = 0;
};

Score score(const std::vector<learner::TrajectoryFragment>& fragments) {
  Score s;
  for (const auto& f : fragments) {
    for (const auto& e : f.episodes) {
      s.mean_return += e.episode_return;
      s.complete_rate += e.complete ? 1 : 0;
      ++s.episodes;
    }
  }
  if (s.episodes > 0) {
    s.mean_return /= s.episodes;
    s.complete_rate /= s.episodes;
  }
  return s;
}

TEST(LearningSmoke, PpoLearnsTheSmallMission) {
  pb::EnvConfig c;
  c.set_width(4);
  c.set_height(4);
  c.set_num_uavs(2);
  c.set_num_obstacles(1);
  c.set_r_complete(20);
  const env::Scenario scenario = env::Scenario::from_config(c);
  const learner::ModelSpec spec{scenario.obs_size(), env::kNumActions, {64, 64}, learner::Activation::kTanh, {}};
  // Fast-learning settings for a 2-second test (not the paper's).
  const learner::PpoParams p{.lr = 1e-3, .gamma = 0.99, .lambda = 0.95, .vf_clip_param = 1e6,
                             .entropy_coeff = 0.003, .train_batch_size = 4000, .minibatch_size = 500,
                             .num_epochs = 6};
  learner::Trainer trainer(spec, p, 1);
  RolloutConfig rc;
  rc.num_envs = 40;
  rc.fragment_length = 50;
  rc.seed = 1;
  RolloutWorker worker(scenario, spec, rc);

  const auto sample = [&] {
    std::vector<learner::TrajectoryFragment> fragments;
    std::size_t n = 0;
    while (n < static_cast<std::size_t>(p.train_batch_size)) {
      worker.set_weights(trainer.weights(), trainer.policy_version());
      fragments.emplace_back();
      worker.sample(fragments.back());
      n += fragments.back().size();
    }
    return fragments;
  };
  const Score before = score(sample());
  Score after;
  for (int it = 0; it < 40; ++it) {
    const auto fragments = sample();
    after = score(fragments);
    trainer.train(fragments);
  }
  std::printf("untrained: return %.1f, complete %.2f; trained: return %.1f, complete %.2f\n",
              before.mean_return, before.complete_rate, after.mean_return, after.complete_rate);
  EXPECT_GT(after.mean_return, before.mean_return + 40.0);
  EXPECT_GT(after.complete_rate, 0.5);
}

}  // namespace
}  // namespace swarmrl::actor
