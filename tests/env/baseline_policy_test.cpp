#include "env/baseline_policy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "env/rollout.h"

namespace swarmrl::env {
namespace {

// Runs one episode of the policy; returns the end reason.
EndReason run(CoverageEnv& env, Policy& policy, std::uint64_t seed, int* crashes = nullptr) {
  std::vector<float> obs(env.num_uavs() * env.obs_size());
  std::vector<std::int32_t> actions(env.num_uavs());
  env.reset(seed, obs.data());
  policy.begin_episode(env);
  while (!env.done()) {
    policy.act(env, obs.data(), actions.data());
    env.step(actions.data(), obs.data(), nullptr);
    for (int i = 0; i < env.num_uavs(); ++i) {
      if (crashes && env.crashed_last_step(i)) ++*crashes;
    }
  }
  return env.end_reason();
}

void expect_complete_on_every_map(const Scenario& s, BaselinePolicy::Variant variant, int seeds) {
  CoverageEnv env(s);
  BaselinePolicy policy(variant);
  int crashes = 0;
  std::map<EndReason, int> reasons;
  for (int seed = 0; seed < seeds; ++seed) {
    const EndReason r = run(env, policy, static_cast<std::uint64_t>(seed), &crashes);
    reasons[r]++;
    EXPECT_EQ(r, EndReason::Complete) << "seed " << seed << " ended " << end_reason_name(r)
                                      << " after " << env.steps() << " steps";
    if (r != EndReason::Complete) break;
  }
  EXPECT_EQ(crashes, 0);
  EXPECT_EQ(reasons[EndReason::Complete], seeds);
}

TEST(Baseline, CompletesEveryPaperMap1000Seeds) {
  expect_complete_on_every_map(Scenario::paper(), BaselinePolicy::Variant::Fixed, 1000);
}

TEST(BaselineWind, CompletesEveryPaperMap1000Seeds) {
  expect_complete_on_every_map(Scenario::paper(), BaselinePolicy::Variant::Wind, 1000);
}

TEST(BaselineWind, CompletesWithContinuousWindAndMoreUavs) {
  for (int uavs : {1, 3}) {
    pb::EnvConfig c;
    c.set_num_uavs(uavs);
    c.set_wind(pb::CONTINUOUS);
    expect_complete_on_every_map(Scenario::from_config(c), BaselinePolicy::Variant::Wind, 200);
  }
}

TEST(BaselineWind, FourUavsNearlyAlwaysComplete) {
  // With four UAVs a corner start can be walled in by two other starts (a
  // region of one cell); the baseline then cannot avoid a crash.
  pb::EnvConfig c;
  c.set_num_uavs(4);
  const Scenario s = Scenario::from_config(c);
  CoverageEnv env(s);
  BaselinePolicy policy(BaselinePolicy::Variant::Wind);
  int complete = 0;
  for (int seed = 0; seed < 300; ++seed) complete += run(env, policy, static_cast<std::uint64_t>(seed)) == EndReason::Complete;
  EXPECT_GE(complete, 295);
}

TEST(BaselineWind, AUavBoxedInItsStartCellFliesOutSafely) {
  // On the 1000 missions of `eval --seed 2000` a corner start is walled in by
  // an obstacle and the other UAV's start: the partition leaves it its start
  // cell alone, no walk. It used to fly out of the grid (action 0); now it
  // follows the other UAV out, and every mission completes without a crash.
  const Scenario s = Scenario::paper();
  CoverageEnv env(s);
  BaselinePolicy policy(BaselinePolicy::Variant::Wind);
  int boxed = 0, crashes = 0;
  for (int k = 0; k < 1000; ++k) {
    std::vector<float> obs(env.num_uavs() * env.obs_size());
    env.reset(rollout_seed(2000, k), obs.data());
    policy.begin_episode(env);
    bool one_cell = false;
    for (int i = 0; i < env.num_uavs(); ++i) {
      one_cell |= std::count(policy.regions().begin(), policy.regions().end(), i) == 1;
    }
    boxed += one_cell;
    const EndReason r = run(env, policy, rollout_seed(2000, k), &crashes);
    EXPECT_EQ(r, EndReason::Complete)
        << "mission " << k << (one_cell ? " (a one-cell region)" : "");
  }
  EXPECT_GE(boxed, 1);  // the case is exercised
  EXPECT_EQ(crashes, 0);
}

TEST(Baseline, RegionsAreContiguousBalancedAndHoldTheirStart) {
  const Scenario s = Scenario::paper();
  CoverageEnv env(s);
  BaselinePolicy policy(BaselinePolicy::Variant::Fixed);
  for (int seed = 0; seed < 200; ++seed) {
    env.reset(static_cast<std::uint64_t>(seed), nullptr);
    policy.begin_episode(env);
    const auto& region = policy.regions();
    std::vector<int> size(2, 0);
    for (int c = 0; c < s.num_cells(); ++c) {
      if (env.obstacle(c)) {
        EXPECT_EQ(region[c], -1);
      } else {
        ASSERT_GE(region[c], 0);
        size[region[c]]++;
      }
    }
    EXPECT_LE(std::abs(size[0] - size[1]), 1) << "seed " << seed;
    for (int i = 0; i < 2; ++i) {
      const auto [x, y] = env.start(i);
      EXPECT_EQ(region[y * s.width + x], i);
      // The walk stays in the region, moves one cell a step, covers it.
      const auto& walk = policy.walk(i);
      std::vector<bool> covered(s.num_cells(), false);
      for (std::size_t k = 0; k < walk.size(); ++k) {
        EXPECT_EQ(region[walk[k]], i);
        covered[walk[k]] = true;
        if (k > 0) {
          const int d = std::abs(walk[k] % 10 - walk[k - 1] % 10) + std::abs(walk[k] / 10 - walk[k - 1] / 10);
          EXPECT_EQ(d, 1);
        }
      }
      for (int c = 0; c < s.num_cells(); ++c) {
        if (region[c] == i) {
          EXPECT_TRUE(covered[c]) << "cell " << c << " seed " << seed;
        }
      }
    }
  }
}

TEST(BaselineWind, BadUavFliesCrosswindGoodUavAlongTheWind) {
  const Scenario s = Scenario::paper();
  CoverageEnv env(s);
  BaselinePolicy fixed(BaselinePolicy::Variant::Fixed), wind(BaselinePolicy::Variant::Wind);
  int checked = 0;
  for (int seed = 0; seed < 100; ++seed) {
    env.reset(static_cast<std::uint64_t>(seed), nullptr);
    wind.begin_episode(env);
    fixed.begin_episode(env);
    const bool wind_along_x = env.wind()[0] != 0;
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(fixed.axis(i), LaneAxis::AlongX);
      const LaneAxis along = wind_along_x ? LaneAxis::AlongX : LaneAxis::AlongY;
      const LaneAxis across = wind_along_x ? LaneAxis::AlongY : LaneAxis::AlongX;
      EXPECT_EQ(wind.axis(i), env.good(i) ? along : across);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 200);
}

TEST(BaselineWind, BadUavMovesMostlyCrosswind) {
  // Over many missions, the bad UAVs' moves are mostly CROSS under baseline-wind.
  const Scenario s = Scenario::paper();
  CoverageEnv env(s);
  BaselinePolicy policy(BaselinePolicy::Variant::Wind);
  std::vector<float> obs(2 * s.obs_size());
  std::int32_t actions[2];
  int bad_cross = 0, bad_moves = 0;
  for (int seed = 0; seed < 100; ++seed) {
    env.reset(static_cast<std::uint64_t>(seed), obs.data());
    policy.begin_episode(env);
    while (!env.done()) {
      policy.act(env, obs.data(), actions);
      env.step(actions, obs.data(), nullptr);
      for (int i = 0; i < 2; ++i) {
        if (env.acted_last_step(i) && !env.good(i)) {
          ++bad_moves;
          bad_cross += env.load_class(env.last_action(i)) == LoadClass::Cross;
        }
      }
    }
  }
  ASSERT_GT(bad_moves, 0);
  EXPECT_GT(static_cast<double>(bad_cross) / bad_moves, 0.6);
}

}  // namespace
}  // namespace swarmrl::env
