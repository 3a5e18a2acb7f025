// baseline-replan flying real missions of the env: static, with a UAV lost
// (crashed on purpose), and with the wind or a condition changing in what the
// policy observes. It must complete, never crash a UAV of its own, and
// re-plan for the right reason.
#include "env/replan_policy.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "env/baseline_policy.h"
#include "env/rng.h"

namespace swarmrl::env {
namespace {

struct Outcome {
  EndReason reason = EndReason::None;
  int steps = 0;
  int crashes = 0;
};

// Runs one mission. `tamper(t, view)` may change what the policy observes
// before its act() of step t; `override(t, actions)` may change the actions
// the env gets (the test's own crash), returning the UAV it crashed or -1.
Outcome fly(CoverageEnv& env, ReplanPolicy& policy, std::uint64_t seed,
            const std::function<void(int, SwarmView&)>& tamper = {},
            const std::function<int(int, std::int32_t*)>& override_actions = {}) {
  std::vector<float> obs(env.num_uavs() * env.obs_size());
  std::vector<std::int32_t> actions(env.num_uavs());
  env.reset(seed, obs.data());
  SwarmView view;
  observe_swarm(env, view);
  if (tamper) tamper(0, view);
  policy.begin_episode(view);
  Outcome out;
  int forced_crash = -1;
  for (int t = 1; !env.done(); ++t) {
    observe_swarm(env, view);
    if (tamper) tamper(t, view);
    policy.act(view, actions.data());
    const int crashed = override_actions ? override_actions(t, actions.data()) : -1;
    if (crashed >= 0) forced_crash = crashed;
    env.step(actions.data(), obs.data(), nullptr);
    for (int i = 0; i < env.num_uavs(); ++i) {
      if (env.crashed_last_step(i) && i != forced_crash) ++out.crashes;
    }
  }
  out.reason = env.end_reason();
  out.steps = env.steps();
  return out;
}

Scenario scenario(int uavs, pb::WindMode wind = pb::CARDINAL) {
  pb::EnvConfig c;
  c.set_num_uavs(uavs);
  c.set_wind(wind);
  return Scenario::from_config(c);
}

// An action of UAV i that flies it off the grid or into an obstacle, or -1.
int crash_action(const CoverageEnv& env, int i) {
  const Scenario& s = env.scenario();
  const auto [x, y] = env.position(i);
  for (int a = 0; a < kNumActions; ++a) {
    const int tx = x + kActionDx[a], ty = y + kActionDy[a];
    if (tx < 0 || tx >= s.width || ty < 0 || ty >= s.height || env.obstacle(ty * s.width + tx))
      return a;
  }
  return -1;
}

TEST(ReplanPolicy, CompletesEveryStaticPaperMapNoSlowerThanBaselineWind) {
  const Scenario s = scenario(2);
  CoverageEnv env(s);
  ReplanPolicy policy;
  BaselinePolicy wind(BaselinePolicy::Variant::Wind);
  long replan_steps = 0, wind_steps = 0;
  for (int seed = 0; seed < 300; ++seed) {
    const Outcome out = fly(env, policy, static_cast<std::uint64_t>(seed));
    ASSERT_EQ(out.reason, EndReason::Complete) << "seed " << seed;
    ASSERT_EQ(out.crashes, 0) << "seed " << seed;
    EXPECT_EQ(policy.replans(ReplanReason::UavLost), 0);
    EXPECT_EQ(policy.forced_moves(), 0);
    replan_steps += out.steps;
    std::vector<float> obs(2 * s.obs_size());
    std::int32_t actions[2];
    env.reset(static_cast<std::uint64_t>(seed), obs.data());
    wind.begin_episode(env);
    while (!env.done()) {
      wind.act(env, obs.data(), actions);
      env.step(actions, obs.data(), nullptr);
    }
    wind_steps += env.steps();
  }
  EXPECT_LE(replan_steps, wind_steps);
}

TEST(ReplanPolicy, CompletesWithThreeAndFourUavsAndContinuousWind) {
  for (int uavs : {1, 3, 4}) {
    CoverageEnv env(scenario(uavs, uavs == 3 ? pb::CONTINUOUS : pb::CARDINAL));
    ReplanPolicy policy;
    int complete = 0, crashes = 0;
    for (int seed = 0; seed < 100; ++seed) {
      const Outcome out = fly(env, policy, static_cast<std::uint64_t>(seed));
      complete += out.reason == EndReason::Complete;
      crashes += out.crashes;
    }
    EXPECT_EQ(crashes, 0) << uavs << " UAVs";
    EXPECT_GE(complete, 99) << uavs << " UAVs";
  }
}

// One UAV (drawn per mission) is crashed on purpose from a step drawn in
// [1, latest] on, at its first chance (a border or obstacle to fly into); the
// others must re-divide the rest and complete without a crash.
void expect_recovers_from_a_lost_uav(int uavs, int latest, int missions, int min_complete) {
  CoverageEnv env(scenario(uavs));
  ReplanPolicy policy;
  Rng rng(99);
  int complete = 0, lost = 0;
  for (int m = 0; m < missions; ++m) {
    const int victim = static_cast<int>(rng.uniform_int(uavs));
    const int from = 1 + static_cast<int>(rng.uniform_int(latest));
    int crashed_at = 0;
    const Outcome out = fly(env, policy, 1000 + m, {}, [&](int t, std::int32_t* actions) {
      if (crashed_at || t < from || !env.active(victim)) return -1;
      const int a = crash_action(env, victim);
      if (a < 0) return -1;
      actions[victim] = a;
      crashed_at = t;
      return victim;
    });
    EXPECT_EQ(out.crashes, 0) << "mission " << m;
    if (crashed_at) ++lost;
    // Re-planned once, unless the mission ended in the crash's step.
    if (crashed_at && out.steps > crashed_at) {
      EXPECT_EQ(policy.replans(ReplanReason::UavLost), 1) << "mission " << m;
    }
    complete += out.reason == EndReason::Complete;
  }
  EXPECT_GT(lost, missions * 3 / 4);
  EXPECT_GE(complete, min_complete);
}

TEST(ReplanPolicy, RecoversFromALostUav) {
  expect_recovers_from_a_lost_uav(2, 40, 200, 200);
  expect_recovers_from_a_lost_uav(3, 25, 100, 99);
}

// 100 paper missions in which what the policy observes changes from a step
// `at` on (`change`); each must complete without a crash. `check` runs after
// every mission that went on past `at`; returns how many did.
int fly_changed_missions(
    const std::function<void(SwarmView&)>& change,
    const std::function<void(const CoverageEnv&, const ReplanPolicy&)>& check) {
  CoverageEnv env(scenario(2));
  ReplanPolicy policy;
  int changed = 0;
  for (int seed = 0; seed < 100; ++seed) {
    const int at = 5 + seed % 30;
    const Outcome out =
        fly(env, policy, static_cast<std::uint64_t>(seed), [&](int t, SwarmView& v) {
          if (t >= at) change(v);
        });
    EXPECT_EQ(out.crashes, 0) << "seed " << seed;
    EXPECT_EQ(out.reason, EndReason::Complete) << "seed " << seed;
    if (out.steps <= at) continue;
    ++changed;
    SCOPED_TRACE("seed " + std::to_string(seed));
    check(env, policy);
  }
  return changed;
}

TEST(ReplanPolicy, WindShiftReorientsTheLanes) {
  // The policy observes the wind turned by 90 degrees.
  const int shifted = fly_changed_missions(
      [](SwarmView& v) {
        v.wind = {-v.wind[1], v.wind[0]};
      },
      [](const CoverageEnv& env, const ReplanPolicy& policy) {
        EXPECT_EQ(policy.replans(ReplanReason::WindShift), 1);
        // The lanes follow the new wind: good UAVs along it.
        const std::array<double, 2> w = env.wind(), turned = {-w[1], w[0]};
        for (int i = 0; i < 2; ++i) {
          if (!env.active(i)) continue;
          EXPECT_EQ(policy.plan().axis[i], env.good(i) ? wind_axis(turned) : cross_axis(turned));
        }
      });
  EXPECT_GT(shifted, 80);
}

TEST(ReplanPolicy, ConditionCrossingReassignsTheLegs) {
  // UAV 0 is observed on the other side of good_condition (worn below it, or
  // a bad UAV counted good).
  const int crossed = fly_changed_missions([](SwarmView& v) { v.good[0] = !v.good[0]; },
                                           [](const CoverageEnv& env, const ReplanPolicy& policy) {
                                             EXPECT_EQ(policy.replans(ReplanReason::Condition), 1);
                                             const std::array<double, 2> w = env.wind();
                                             EXPECT_EQ(policy.plan().axis[0],
                                                       env.good(0) ? cross_axis(w) : wind_axis(w));
                                           });
  EXPECT_GT(crossed, 80);
}

TEST(ReplanPolicy, WalledInUavMakesAForcedMoveAndThePlanIsMadeAgain) {
  // 5x5, UAV 0 in the corner, UAVs 1 and 2 on both of its neighbours.
  pb::EnvConfig c;
  c.set_width(5);
  c.set_height(5);
  c.set_num_uavs(3);
  c.set_num_obstacles(0);
  CoverageEnv env(Scenario::from_config(c));
  EpisodeSetup setup;
  setup.starts = {{0, 0}, {1, 0}, {0, 1}};
  setup.conditions = {0.9, 0.9, 0.9};
  env.reset(setup, nullptr);
  ReplanPolicy policy;
  policy.begin_episode(env);
  std::int32_t actions[3];
  policy.act(env, nullptr, actions);
  EXPECT_EQ(policy.forced_moves(), 1);
  env.step(actions, nullptr, nullptr);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(env.crashed_last_step(i)) << i;
  policy.act(env, nullptr, actions);
  EXPECT_EQ(policy.replans(ReplanReason::OffPlan), 1);
  while (!env.done()) {
    env.step(actions, nullptr, nullptr);
    for (int i = 0; i < 3; ++i) EXPECT_FALSE(env.crashed_last_step(i)) << i;
    if (!env.done()) policy.act(env, nullptr, actions);
  }
  EXPECT_EQ(env.end_reason(), EndReason::Complete);
}

}  // namespace
}  // namespace swarmrl::env
