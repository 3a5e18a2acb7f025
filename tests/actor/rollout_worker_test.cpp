#include "actor/rollout_worker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "learner/actor_critic.h"
#include "learner/categorical.h"
#include "learner/gae.h"

namespace swarmrl::actor {
namespace {

env::Scenario small_scenario() {
  pb::EnvConfig c;
  c.set_width(4);
  c.set_height(4);
  c.set_num_uavs(2);
  c.set_num_obstacles(1);
  c.set_max_steps(12);  // short: truncations happen inside a fragment
  return env::Scenario::from_config(c);
}

struct WorkerSetup {
  env::Scenario scenario = small_scenario();
  learner::ModelSpec spec{
      scenario.obs_size(), env::kNumActions, {16}, learner::Activation::kTanh, {}};
  learner::ActorCritic model{spec};
  std::vector<float> weights = model.initial_params(3);

  RolloutWorker make(std::uint64_t seed, int actor_id = 0, bool max_steps_terminal = false) const {
    RolloutConfig rc;
    rc.num_envs = 4;
    rc.fragment_length = 30;
    rc.seed = seed;
    rc.actor_id = actor_id;
    rc.max_steps_terminal = max_steps_terminal;
    RolloutWorker w(scenario, spec, rc);
    w.set_weights(weights, 7);
    return w;
  }
};

TEST(RolloutWorker, FragmentIsWellFormed) {
  const WorkerSetup s;
  RolloutWorker w = s.make(1);
  learner::TrajectoryFragment f;
  w.sample(f);
  const std::size_t n = f.size();
  ASSERT_GT(n, 0u);
  EXPECT_LE(n, 30u * 8u);
  EXPECT_EQ(f.policy_version, 7);
  EXPECT_EQ(f.obs_size, s.scenario.obs_size());
  EXPECT_EQ(f.obs.size(), n * f.obs_size);
  EXPECT_EQ(f.logits.size(), n * 4);
  EXPECT_EQ(f.env_steps, 30 * 4);
  // Every segment is closed, GAE accepts it; some episodes end in 30 steps of a
  // 12-step limit, so there are terminal and truncated ends both.
  std::vector<float> adv(n), ret(n);
  EXPECT_TRUE(learner::compute_gae(n, f.rewards.data(), f.values.data(), f.terminated.data(),
                                   f.truncated.data(), f.bootstrap_values.data(), 0.99f, 0.95f, 1.0f,
                                   adv.data(), ret.data()));
  int terminal = 0, truncated = 0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_FALSE(f.terminated[i] && f.truncated[i]);
    terminal += f.terminated[i];
    truncated += f.truncated[i];
    EXPECT_GE(f.actions[i], 0);
    EXPECT_LT(f.actions[i], 4);
    // The stored log-prob is that of the stored logits.
    float lp[4];
    learner::log_softmax(f.logits.data() + i * 4, 4, lp);
    EXPECT_NEAR(lp[f.actions[i]], f.logp[i], 1e-5);
    if (!f.truncated[i]) {
      EXPECT_EQ(f.bootstrap_values[i], 0.0f);
    }
  }
  EXPECT_GT(terminal, 0);
  EXPECT_GT(truncated, 0);  // agents still flying at the end are cut and bootstrapped
  EXPECT_FALSE(f.episodes.empty());
}

TEST(RolloutWorker, TruncationBootstrapsFromTheValueOfTheFinalObservation) {
  const WorkerSetup s;
  RolloutWorker w = s.make(2);
  learner::TrajectoryFragment f;
  w.sample(f);
  learner::InferenceModel model(s.spec, 1);
  model.set_weights(s.weights, 7);
  // Crash transitions carry the crash penalty and end terminally.
  bool saw_crash = false;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.rewards[i] <= -100.0f) {
      EXPECT_TRUE(f.terminated[i]) << "a crash (reward " << f.rewards[i] << ") must end terminally";
      saw_crash = true;
    }
    if (f.truncated[i]) {
      EXPECT_NE(f.bootstrap_values[i], 0.0f);
    }
  }
  EXPECT_TRUE(saw_crash);
  // Inside a segment, the value of transition i+1 is V of its observation.
  for (std::size_t i = 0; i + 1 < f.size(); i += 7) {
    model.evaluate(f.obs.data() + (i + 1) * f.obs_size, 1);
    EXPECT_NEAR(model.values()[0], f.values[i + 1], 1e-5);
  }
}

// ppo.max_steps_end TERMINAL (RLlib 1.x): the same trajectories, but a
// MAX_STEPS cut ends its segment as a terminal, without bootstrap; the end
// of the fragment still bootstraps.
TEST(RolloutWorker, MaxStepsTerminalEndsTheSegmentWithoutBootstrap) {
  const WorkerSetup s;
  RolloutWorker bootstrap = s.make(5);
  RolloutWorker terminal = s.make(5, 0, true);
  learner::TrajectoryFragment a, b;
  bootstrap.sample(a);
  terminal.sample(b);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.actions, b.actions);
  ASSERT_EQ(a.rewards, b.rewards);
  int max_steps_cuts = 0, fragment_cuts = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.terminated[i]) {
      EXPECT_TRUE(b.terminated[i]);
    }
    if (!a.truncated[i]) continue;
    if (b.truncated[i]) {
      ++fragment_cuts;  // the fragment's end: the same bootstrap
      EXPECT_EQ(a.bootstrap_values[i], b.bootstrap_values[i]);
    } else {
      ++max_steps_cuts;
      EXPECT_TRUE(b.terminated[i]);
      EXPECT_EQ(b.bootstrap_values[i], 0.0f);
      EXPECT_NE(a.bootstrap_values[i], 0.0f);
    }
  }
  EXPECT_GT(max_steps_cuts, 0) << "12-step limit in 30-step fragments";
  EXPECT_GT(fragment_cuts, 0);
}

TEST(RolloutWorker, DeterministicGivenSeedsAndDifferentAcrossActors) {
  const WorkerSetup s;
  RolloutWorker a = s.make(5, 0), b = s.make(5, 0), c = s.make(5, 1);
  learner::TrajectoryFragment fa, fb, fc;
  for (int k = 0; k < 2; ++k) {
    a.sample(fa);
    b.sample(fb);
    c.sample(fc);
    EXPECT_EQ(fa.actions, fb.actions);
    EXPECT_EQ(fa.rewards, fb.rewards);
    EXPECT_EQ(fa.obs, fb.obs);
    EXPECT_EQ(fa.sequence, k);
  }
  EXPECT_NE(fa.obs, fc.obs);
}

TEST(RolloutWorker, RejectsWeightsOfAnotherModel) {
  const WorkerSetup s;
  RolloutWorker w = s.make(1);
  EXPECT_THROW(w.set_weights(std::vector<float>(10), 1), std::invalid_argument);
}

}  // namespace
}  // namespace swarmrl::actor
