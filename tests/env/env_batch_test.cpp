#include "env/env_batch.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "env/random_policy.h"

namespace swarmrl::env {
namespace {

std::vector<std::int32_t> random_actions(Rng& rng, int n) {
  std::vector<std::int32_t> a(n);
  for (auto& x : a) x = static_cast<std::int32_t>(rng.uniform_int(4));
  return a;
}

TEST(EnvBatch, ShapesAndInitialState) {
  EnvBatch batch(Scenario::paper(), 3, 5);
  EXPECT_EQ(batch.num_envs(), 3);
  EXPECT_EQ(batch.num_uavs(), 2);
  EXPECT_EQ(batch.num_agents(), 6);
  EXPECT_EQ(batch.obs_size(), 135);
  for (int a = 0; a < 6; ++a) EXPECT_EQ(batch.active()[a], 1);
  // Env k's first episode is reset with episode_seed(seed, stream, k, 0).
  CoverageEnv env(Scenario::paper());
  std::vector<float> obs(270);
  env.reset(episode_seed(5, 0, 2, 0), obs.data());
  EXPECT_TRUE(std::equal(obs.begin(), obs.end(), batch.observations() + 2 * 270));
}

TEST(EnvBatch, SameSeedSameTrajectoriesOtherStreamDiffers) {
  EnvBatch a(Scenario::paper(), 4, 11), b(Scenario::paper(), 4, 11), c(Scenario::paper(), 4, 11, 1);
  Rng rng(3);
  bool differs = false;
  for (int t = 0; t < 300; ++t) {
    const auto actions = random_actions(rng, 8);
    a.step(actions.data());
    b.step(actions.data());
    c.step(actions.data());
    ASSERT_TRUE(std::equal(a.observations(), a.observations() + 8 * 135, b.observations()));
    ASSERT_TRUE(std::equal(a.rewards(), a.rewards() + 8, b.rewards()));
    differs |= !std::equal(a.observations(), a.observations() + 8 * 135, c.observations());
  }
  EXPECT_TRUE(differs);
}

TEST(EnvBatch, FlagsMatchASingleEnvAndAutoResetIsDeterministic) {
  const Scenario s = Scenario::paper();
  EnvBatch batch(s, 2, 99);
  CoverageEnv env(s);  // mirrors env 1 of the batch
  env.set_observe_inactive(false);
  std::vector<float> obs(270), rewards(2);
  std::uint64_t episode = 0;
  env.reset(episode_seed(99, 0, 1, episode), obs.data());
  Rng rng(8);
  int finished = 0, crashes = 0, episode_crashes = 0, crashed_episodes = 0;
  // The episode's wind load by condition, by the spec's rule for two UAVs:
  // a step counts when both flew it, one good and one bad, conditions 0.5
  // apart; then every surviving UAV's move by its load class.
  std::array<std::array<long long, 3>, 2> load{};  // [good][class]
  long long counted_moves = 0;
  for (int t = 0; t < 2000; ++t) {
    const auto actions = random_actions(rng, 4);
    batch.step(actions.data());
    const StepResult r = env.step(actions.data() + 2, obs.data(), rewards.data());
    if (env.acted_last_step(0) && env.acted_last_step(1) &&
        env.good_at_step_start(0) != env.good_at_step_start(1) &&
        std::abs(env.step_start_condition(0) - env.step_start_condition(1)) >= 0.5 - 1e-9) {
      for (int u = 0; u < 2; ++u) {
        if (env.crashed_last_step(u)) continue;
        ++load[env.good_at_step_start(u)][static_cast<int>(env.move_load_class(u))];
        ++counted_moves;
      }
    }
    for (int u = 0; u < 2; ++u) {
      const int a = 2 + u;
      ASSERT_EQ(batch.acted()[a], env.acted_last_step(u));
      ASSERT_EQ(batch.rewards()[a], rewards[u]);
      const bool term = env.acted_last_step(u) && (env.crashed_last_step(u) || r.terminated);
      ASSERT_EQ(batch.terminated()[a], term);
      ASSERT_EQ(batch.truncated()[a], env.acted_last_step(u) && !term && r.truncated);
      if (term || batch.truncated()[a]) {
        // Final observation: the state before the auto-reset.
        ASSERT_TRUE(std::equal(obs.begin() + u * 135, obs.begin() + (u + 1) * 135,
                               batch.final_observations() + a * 135));
      }
      crashes += env.crashed_last_step(u);
      episode_crashes += env.crashed_last_step(u);
    }
    if (env.done()) {
      bool found = false;
      for (const auto& f : batch.finished()) {
        if (f.env != 1) continue;
        found = true;
        EXPECT_EQ(f.reason, env.end_reason());
        EXPECT_EQ(f.length, env.steps());
        EXPECT_DOUBLE_EQ(f.episode_return, env.episode_return());
        EXPECT_DOUBLE_EQ(f.coverage, env.coverage());
        EXPECT_EQ(f.seed, episode_seed(99, 0, 1, episode));
        EXPECT_EQ(f.crashed_uavs, episode_crashes);
        EXPECT_EQ(f.wind_load.bad, load[0]);
        EXPECT_EQ(f.wind_load.good, load[1]);
      }
      load = {};
      ASSERT_TRUE(found);
      ++finished;
      crashed_episodes += episode_crashes > 0;
      episode_crashes = 0;
      env.reset(episode_seed(99, 0, 1, ++episode), obs.data());
      for (int u = 0; u < 2; ++u) ASSERT_EQ(batch.active()[2 + u], 1);
    }
    ASSERT_TRUE(std::equal(obs.begin(), obs.end(), batch.observations() + 270));
  }
  EXPECT_GT(finished, 10);
  EXPECT_GT(crashes, 10);
  EXPECT_GT(crashed_episodes, 0);
  EXPECT_GT(counted_moves, 100);  // the wind-load comparison compared something
}

TEST(EnvBatch, MaxStepsSetsTruncatedNotTerminated) {
  pb::EnvConfig c;
  c.set_max_steps(2);
  c.set_num_uavs(1);
  c.set_num_obstacles(0);
  c.set_width(6);
  c.set_height(6);
  EnvBatch batch(Scenario::from_config(c), 1, 0);
  // Fly along the start side, away from the border: find a safe action pair.
  const CoverageEnv& env = batch.env(0);
  const auto [x, y] = env.position(0);
  std::int32_t inward = x == 0 ? 1 : (x == 5 ? 3 : (y == 0 ? 0 : 2));
  batch.step(&inward);
  ASSERT_EQ(batch.terminated()[0], 0);
  ASSERT_EQ(batch.truncated()[0], 0);
  batch.step(&inward);
  EXPECT_EQ(batch.truncated()[0], 1);
  EXPECT_EQ(batch.terminated()[0], 0);
  ASSERT_EQ(batch.finished().size(), 1u);
  EXPECT_EQ(batch.finished()[0].reason, EndReason::MaxSteps);
  EXPECT_EQ(batch.finished()[0].length, 2);
  EXPECT_EQ(batch.env(0).steps(), 0);  // auto-reset happened
}

TEST(EnvBatch, ResetAllStartsTheNextEpisodes) {
  EnvBatch batch(Scenario::paper(), 2, 4);
  batch.reset_all();
  EXPECT_EQ(batch.episode_index(0), 1u);
  CoverageEnv env(Scenario::paper());
  std::vector<float> obs(270);
  env.reset(episode_seed(4, 0, 0, 1), obs.data());
  EXPECT_TRUE(std::equal(obs.begin(), obs.end(), batch.observations()));
}

// reset_env_to(k, S): env k flies the mission of seed S (the others are
// untouched), its episode summary names S, and its next auto-reset is
// episode_seed of the next index again.
TEST(EnvBatch, ResetEnvToStartsAnySeededMission) {
  EnvBatch batch(Scenario::paper(), 2, 4);
  const std::vector<float> env0(batch.observations(), batch.observations() + 270);
  batch.reset_env_to(1, 12345);
  EXPECT_TRUE(std::equal(env0.begin(), env0.end(), batch.observations()));
  CoverageEnv env(Scenario::paper());
  std::vector<float> obs(270);
  env.reset(12345, obs.data());
  EXPECT_TRUE(std::equal(obs.begin(), obs.end(), batch.observations() + 270));
  EXPECT_EQ(batch.env(1).seed(), 12345u);
  Rng rng(8);
  std::vector<float> rewards(2);
  bool ended = false;
  for (int t = 0; t < 1000 && !ended; ++t) {
    const auto actions = random_actions(rng, 4);
    const StepResult r = env.step(actions.data() + 2, obs.data(), rewards.data());
    batch.step(actions.data());
    ASSERT_EQ(batch.rewards()[2], rewards[0]) << "step " << t;
    ASSERT_EQ(batch.rewards()[3], rewards[1]) << "step " << t;
    for (const EpisodeSummary& e : batch.finished()) {
      if (e.env != 1) continue;
      ended = true;
      EXPECT_TRUE(r.terminated || r.truncated);
      EXPECT_EQ(e.seed, 12345u);
      EXPECT_EQ(batch.episode_index(1), 1u);
      EXPECT_EQ(batch.env(1).seed(), episode_seed(4, 0, 1, 1));
    }
  }
  EXPECT_TRUE(ended);
}

}  // namespace
}  // namespace swarmrl::env
