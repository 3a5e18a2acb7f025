// baseline-replan on dynamic missions of the env (docs/environment.md "Dynamics"):
// sudden failures, external failures, wind shifts and wear that carries a
// UAV's condition across good_condition. It must recover (complete the
// mission with the UAVs left), re-plan for the observed change, and never
// crash UAVs into each other or into anything.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "env/baseline_policy.h"
#include "env/replan_policy.h"

namespace swarmrl::env {
namespace {

struct Tally {
  int missions = 0, complete = 0, crashes = 0, failed_missions = 0;
  int replan_missions[kReplanReasons] = {};  // missions with >= 1 plan for that reason
};

// Flies `missions` missions (seeds 0..missions-1); `before_step(env, t)` may
// act on the env before step t (an external failure).
template <typename Before>
Tally fly(const Scenario& s, Policy& policy, int missions, Before before_step) {
  CoverageEnv env(s);
  std::vector<float> obs(s.num_uavs * s.obs_size());
  std::vector<std::int32_t> actions(s.num_uavs);
  auto* replan = dynamic_cast<ReplanPolicy*>(&policy);
  Tally tally;
  for (int m = 0; m < missions; ++m) {
    env.reset(static_cast<std::uint64_t>(m), obs.data());
    policy.begin_episode(env);
    bool failed = false;
    for (int t = 1; !env.done(); ++t) {
      policy.act(env, obs.data(), actions.data());
      before_step(env, t);
      env.step(actions.data(), obs.data(), nullptr);
      for (int i = 0; i < s.num_uavs; ++i) {
        tally.crashes += env.crashed_last_step(i);
        failed = failed || env.failed_last_step(i);
      }
    }
    ++tally.missions;
    tally.complete += env.end_reason() == EndReason::Complete;
    tally.failed_missions += failed;
    for (int r = 0; r < kReplanReasons && replan; ++r) {
      tally.replan_missions[r] += replan->replans(static_cast<ReplanReason>(r)) > 0;
    }
  }
  return tally;
}

Tally fly(const Scenario& s, Policy& policy, int missions) {
  return fly(s, policy, missions, [](CoverageEnv&, int) {});
}

int of(const Tally& t, ReplanReason r) { return t.replan_missions[static_cast<int>(r)]; }

Scenario dynamic(int uavs, double sudden, double shift, int wear_aligned, int wear_cross,
                 double wearout_max = 0) {
  pb::EnvConfig c;
  c.set_num_uavs(uavs);
  c.set_sudden_failure_prob(sudden);
  c.set_wind_shift_prob(shift);
  c.set_wear_head(wear_aligned);
  c.set_wear_tail(wear_aligned);
  c.set_wear_cross(wear_cross);
  c.set_wearout_max(wearout_max);
  return Scenario::from_config(c);
}

TEST(ReplanDynamics, OneUavLostInEveryMissionStillCompletes) {
  // The target: wear off, sudden_failure_prob 1, 200 paper missions.
  const Scenario s = dynamic(2, 1.0, 0, 0, 0);
  ReplanPolicy replan;
  const Tally r = fly(s, replan, 200);
  EXPECT_EQ(r.crashes, 0);
  EXPECT_GE(r.complete, 198);  // >= 99%
  EXPECT_GT(r.failed_missions, 150);
  EXPECT_GE(of(r, ReplanReason::UavLost), r.failed_missions - 5);
  // baseline-wind leaves the lost UAV's region unvisited.
  BaselinePolicy wind(BaselinePolicy::Variant::Wind);
  const Tally w = fly(s, wind, 200);
  EXPECT_LT(w.complete, r.complete - 100);
}

TEST(ReplanDynamics, RecoversFromSuddenFailuresWithThreeAndFourUavs) {
  for (int uavs : {3, 4}) {
    ReplanPolicy replan;
    const Tally r = fly(dynamic(uavs, 1.0, 0, 0, 0), replan, 200);
    EXPECT_EQ(r.crashes, 0) << uavs;
    EXPECT_GE(r.complete, 198) << uavs;
  }
}

TEST(ReplanDynamics, RecoversFromAnExternalFailure) {
  // The runtime fails UAV (m % 2) at step 10 + m % 30 of mission m.
  const Scenario s = dynamic(2, 0, 0, 0, 0);
  ReplanPolicy replan;
  int injected = 0;
  const Tally r = fly(s, replan, 100, [&](CoverageEnv& env, int t) {
    const int uav = static_cast<int>(env.seed() % 2);
    if (t == 10 + static_cast<int>(env.seed() % 30) && env.active(uav)) {
      env.fail_externally(uav);
      ++injected;
    }
  });
  EXPECT_GT(injected, 80);
  EXPECT_EQ(r.crashes, 0);
  EXPECT_EQ(r.complete, 100);
  EXPECT_GE(of(r, ReplanReason::UavLost), injected - 3);
}

// 200 missions of `s` with no failures: baseline-replan completes them all
// without a crash.
Tally expect_all_complete(const Scenario& s) {
  ReplanPolicy replan;
  const Tally r = fly(s, replan, 200);
  EXPECT_EQ(r.crashes, 0);
  EXPECT_EQ(r.complete, 200);
  return r;
}

TEST(ReplanDynamics, WindShiftsReorientTheLanesWithoutACrash) {
  const Tally r = expect_all_complete(dynamic(2, 0, 1.0, 0, 0));
  // A new cardinal wind turns the axis 2 times in 3; most shifts come early.
  EXPECT_GT(of(r, ReplanReason::WindShift), 60);
}

TEST(ReplanDynamics, WearAcrossGoodConditionReassignsTheLegsWithoutACrash) {
  // 1 hundredth per aligned move, none crosswind, no wear-out: good UAVs fly
  // along the wind and wear below good_condition during the mission.
  const Tally r = expect_all_complete(dynamic(2, 0, 0, 1, 0));
  EXPECT_GT(of(r, ReplanReason::Condition), 40);
}

TEST(ReplanDynamics, EverythingAtOnceNeverCrashesUavsIntoEachOther) {
  for (int uavs : {2, 3, 4}) {
    ReplanPolicy replan;
    const Tally r = fly(dynamic(uavs, 1.0, 1.0, 4, 1, 0.3), replan, 200);
    EXPECT_EQ(r.crashes, 0) << uavs;
    EXPECT_GT(r.failed_missions, 150) << uavs;
  }
}

}  // namespace
}  // namespace swarmrl::env
