// The planners for swarms (issue 27): baseline, baseline-wind and
// baseline-replan fly 16 UAVs over a 32x32 grid with 30 obstacles to full
// coverage without a crash, and baseline-replan still completes when a UAV
// fails suddenly. (The 200-mission figures are measured with `swarmrl eval`,
// docs/environment.md "Policies".)
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "env/baseline_policy.h"
#include "env/replan_policy.h"
#include "env/rollout.h"

namespace swarmrl::env {
namespace {

pb::EnvConfig swarm_config() {
  pb::EnvConfig c;
  c.set_num_uavs(16);
  c.set_width(32);
  c.set_height(32);
  c.set_num_obstacles(30);
  return c;
}

struct Outcome {
  int complete = 0, crashed_uavs = 0, failed_uavs = 0;
};

// Missions k of `swarmrl eval --seed 1000` (rollout_seed(1000, k)).
Outcome fly(const Scenario& s, Policy& policy, const std::vector<int>& missions) {
  CoverageEnv env(s);
  std::vector<float> obs(static_cast<std::size_t>(s.num_uavs) * s.obs_size());
  std::vector<std::int32_t> actions(s.num_uavs);
  Outcome out;
  for (const int m : missions) {
    env.reset(rollout_seed(1000, m), obs.data());
    policy.begin_episode(env);
    while (!env.done()) {
      policy.act(env, obs.data(), actions.data());
      env.step(actions.data(), obs.data(), nullptr);
      for (int i = 0; i < s.num_uavs; ++i) {
        out.crashed_uavs += env.crashed_last_step(i);
        out.failed_uavs += env.failed_last_step(i);
      }
    }
    out.complete += env.end_reason() == EndReason::Complete;
  }
  return out;
}

TEST(SwarmPlanners, SixteenUavsCoverEveryMap) {
  const Scenario s = Scenario::from_config(swarm_config());
  BaselinePolicy fixed(BaselinePolicy::Variant::Fixed), wind(BaselinePolicy::Variant::Wind);
  ReplanPolicy replan;
  const std::pair<const char*, Policy*> policies[] = {
      {"baseline", &fixed}, {"baseline-wind", &wind}, {"baseline-replan", &replan}};
  // 0-3 and missions that ended INEFFICIENT before the partition's chain
  // moves and alternative growths and the patrol of worn-out walks: small
  // regions walled in by crowded starts, or walks crossing a cell often.
  const std::vector<int> missions = {0, 1, 2, 3, 22, 40, 44, 52, 61, 197};
  for (const auto& [name, policy] : policies) {
    const Outcome o = fly(s, *policy, missions);
    EXPECT_EQ(o.complete, static_cast<int>(missions.size())) << name;
    EXPECT_EQ(o.crashed_uavs, 0) << name;
  }
}

TEST(SwarmPlanners, ReplanCompletesAfterASuddenFailureOfOneOfSixteen) {
  pb::EnvConfig c = swarm_config();
  c.set_sudden_failure_prob(1);
  const Scenario s = Scenario::from_config(c);
  ReplanPolicy replan;
  const std::vector<int> missions = {0, 1, 2, 3, 4, 5, 6, 7};
  const Outcome o = fly(s, replan, missions);
  EXPECT_GE(o.failed_uavs, 4);  // the failure path ran (T may come after the end)
  EXPECT_EQ(o.complete, static_cast<int>(missions.size()));
  EXPECT_EQ(o.crashed_uavs, 0);
}

}  // namespace
}  // namespace swarmrl::env
