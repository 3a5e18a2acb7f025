// run_episodes: how many episodes, what each sink sees and in which order,
// which seed each episode is reset with, and that the same seed repeats the
// same rollout.
#include "env/rollout.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "env/random_policy.h"

namespace swarmrl::env {
namespace {

Scenario small_scenario() {
  pb::EnvConfig c;
  c.set_width(5);
  c.set_height(4);
  c.set_num_uavs(2);
  c.set_num_obstacles(2);
  return Scenario::from_config(c);
}

// Records every call as a line: what the episode log would need to be
// replayed (seeds, observations, actions, positions, rewards, ends).
class Recorder final : public EpisodeSink {
 public:
  void on_begin(const CoverageEnv& env, int episode, const float* obs) override {
    begins.push_back(episode);
    seeds.push_back(env.seed());
    first_obs.emplace_back(obs, obs + env.num_uavs() * env.obs_size());
    log << "begin " << episode << " seed " << env.seed() << "\n";
  }
  void on_step(const CoverageEnv& env, const StepResult& result, const float* obs) override {
    ++steps;
    log << "step " << env.steps() << " reason " << static_cast<int>(result.reason);
    for (int i = 0; i < env.num_uavs(); ++i) {
      log << " uav " << env.last_action(i) << " " << env.position(i).first << "," << env.position(i).second << " "
          << env.last_reward(i);
    }
    for (int k = 0; k < env.num_uavs() * env.obs_size(); ++k) log << " " << obs[k];
    log << "\n";
    if (result.terminated || result.truncated) ++ending_steps;
  }
  void on_end(const CoverageEnv& env, int episode) override {
    ends.push_back(episode);
    ends_done.push_back(env.done());
    log << "end " << episode << "\n";
  }
  std::string text() const { return log.str(); }

  std::vector<int> begins, ends;
  std::vector<bool> ends_done;
  std::vector<std::uint64_t> seeds;
  std::vector<std::vector<float>> first_obs;
  int steps = 0, ending_steps = 0;
  std::ostringstream log;
};

// A RandomPolicy that counts begin_episode() and act() calls.
class CountingPolicy final : public Policy {
 public:
  explicit CountingPolicy(std::uint64_t seed) : inner_(seed) {}
  void begin_episode(const CoverageEnv& env) override {
    ++begins;
    acts_before_first_begin += begins == 1 ? acts : 0;
    inner_.begin_episode(env);
  }
  void act(const CoverageEnv& env, const float* obs, std::int32_t* actions) override {
    ++acts;
    inner_.act(env, obs, actions);
  }
  int begins = 0, acts = 0, acts_before_first_begin = 0;

 private:
  RandomPolicy inner_;
};

TEST(Rollout, RunsTheAskedNumberOfEpisodesAndTellsEverySink) {
  const Scenario s = small_scenario();
  CountingPolicy policy(4);
  Recorder a, b;
  run_episodes(s, policy, 5, 11, {&a, &b});
  EXPECT_EQ(a.begins, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(a.ends, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(a.ends_done, std::vector<bool>(5, true));  // on_end after the episode's end
  EXPECT_EQ(a.ending_steps, 5);                        // exactly one ending step per episode
  EXPECT_GE(a.steps, 5);
  EXPECT_EQ(policy.begins, 5);
  EXPECT_EQ(policy.acts, a.steps);  // one act() per step
  EXPECT_EQ(policy.acts_before_first_begin, 0);
  EXPECT_EQ(b.text(), a.text());  // every sink sees the same calls
}

TEST(Rollout, ZeroEpisodesCallsNothing) {
  CountingPolicy policy(4);
  Recorder r;
  run_episodes(small_scenario(), policy, 0, 11, {&r});
  EXPECT_TRUE(r.text().empty());
  EXPECT_EQ(policy.begins, 0);
  EXPECT_EQ(policy.acts, 0);
}

TEST(Rollout, EpisodeKIsResetWithRolloutSeedK) {
  const Scenario s = small_scenario();
  RandomPolicy policy(1);
  Recorder r;
  run_episodes(s, policy, 3, 99, {&r});
  ASSERT_EQ(r.seeds.size(), 3u);
  CoverageEnv env(s);
  std::vector<float> obs(static_cast<std::size_t>(s.num_uavs * s.obs_size()));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(r.seeds[k], rollout_seed(99, k)) << "episode " << k;
    env.reset(rollout_seed(99, k), obs.data());
    EXPECT_EQ(r.first_obs[k], obs) << "episode " << k << " reset observation";
  }
  EXPECT_NE(rollout_seed(99, 0), rollout_seed(99, 1));
  EXPECT_NE(rollout_seed(99, 0), rollout_seed(98, 0));
}

TEST(Rollout, SameSeedsGiveTheSameLogOtherSeedsAnother) {
  const Scenario s = small_scenario();
  const auto log_of = [&](std::uint64_t env_seed, std::uint64_t policy_seed) {
    RandomPolicy policy(policy_seed);
    Recorder r;
    run_episodes(s, policy, 4, env_seed, {&r});
    return r.text();
  };
  const std::string first = log_of(5, 6);
  EXPECT_EQ(log_of(5, 6), first);
  EXPECT_NE(log_of(7, 6), first);  // other missions
  EXPECT_NE(log_of(5, 8), first);  // other actions
}

}  // namespace
}  // namespace swarmrl::env
