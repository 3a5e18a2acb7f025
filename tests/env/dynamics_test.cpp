// The rules of ENV_SPEC.md "Dynamics", each on a hand-made state
// (CoverageEnv::reset(EpisodeSetup)) or on the reset draws of many seeds:
// wear, wear-out thresholds and failures, sudden failures, external
// failures, wind shifts, and what a failure means for rewards, the end of the
// episode, observations and the learner's transitions (EnvBatch).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "env/coverage_env.h"
#include "env/env_batch.h"
#include "env/obs_layout.h"
#include "tests/env/env_fixture.h"

namespace swarmrl::env {
namespace {

constexpr int N = 0, E = 1, S = 2, W = 3;

struct Dyn {
  int width = 5, height = 5, uavs = 1, obstacles = 0;
  int wear_head = 0, wear_cross = 0, wear_tail = 0;
  double wearout_max = 0, r_wearout = 0;
  double sudden_prob = 0, wind_shift_prob = 0;
  int sudden_last = 0, shift_last = 0;
  double r_coop = 1, r_complete = 0;
};

Scenario scenario(const Dyn& d) {
  pb::EnvConfig c;
  c.set_width(d.width);
  c.set_height(d.height);
  c.set_num_uavs(d.uavs);
  c.set_num_obstacles(d.obstacles);
  c.set_wear_head(d.wear_head);
  c.set_wear_cross(d.wear_cross);
  c.set_wear_tail(d.wear_tail);
  c.set_wearout_max(d.wearout_max);
  c.set_r_wearout(d.r_wearout);
  c.set_sudden_failure_prob(d.sudden_prob);
  c.set_sudden_failure_last_step(d.sudden_last);
  c.set_wind_shift_prob(d.wind_shift_prob);
  c.set_wind_shift_last_step(d.shift_last);
  c.set_r_coop(d.r_coop);
  c.set_r_complete(d.r_complete);
  return Scenario::from_config(c);
}

using test_support::Fixture;

EpisodeSetup setup(std::vector<std::pair<int, int>> starts, std::vector<double> conditions,
                   std::array<double, 2> wind = {1, 0}) {
  EpisodeSetup s;
  s.starts = std::move(starts);
  s.conditions = std::move(conditions);
  s.wind = wind;
  return s;
}

// ---- Wear ----

// Wind east: E is TAIL, W is HEAD, N and S are CROSS.
TEST(Wear, EachLoadClassLosesItsHundredths) {
  Dyn d;
  d.wear_head = 7;
  d.wear_cross = 3;
  d.wear_tail = 5;
  Fixture f(scenario(d), setup({{2, 2}}, {0.9}));
  f.step({E});  // tail
  EXPECT_EQ(f.env.condition_hundredths(0), 85);
  f.step({N});  // cross
  EXPECT_EQ(f.env.condition_hundredths(0), 82);
  f.step({S});  // cross
  EXPECT_EQ(f.env.condition_hundredths(0), 79);
  f.step({W});  // head
  EXPECT_EQ(f.env.condition_hundredths(0), 72);
  EXPECT_DOUBLE_EQ(f.env.condition(0), 0.72);
  EXPECT_DOUBLE_EQ(f.env.start_condition(0), 0.9);
  // The observation shows the condition after the wear (exactly hundredths / 100).
  EXPECT_EQ(f.uav_obs(0)[ObsLayout::of(f.env.scenario()).own_condition()],
            static_cast<float>(0.72));
}

TEST(Wear, NeverBelowZero) {
  Dyn d;
  d.wear_head = 7;
  Fixture f(scenario(d), setup({{3, 2}}, {0.1}));
  f.step({W});
  EXPECT_EQ(f.env.condition_hundredths(0), 3);
  f.step({W});
  EXPECT_EQ(f.env.condition_hundredths(0), 0);
  f.step({W});
  EXPECT_EQ(f.env.condition_hundredths(0), 0);
  EXPECT_TRUE(f.env.active(0));  // no wear-out without a threshold
}

TEST(Wear, CrashedUavDoesNotWear) {
  Dyn d;
  d.wear_tail = 10;
  Fixture f(scenario(d), setup({{4, 0}}, {0.6}));
  f.step({E});  // outside the grid
  EXPECT_TRUE(f.env.crashed_last_step(0));
  EXPECT_EQ(f.env.condition_hundredths(0), 60);
}

// The good/bad test of the usage reward uses the condition at the step's start.
TEST(Wear, UsageRewardUsesTheConditionAtTheStepStart) {
  Dyn d;
  d.wear_tail = 5;
  Fixture f(scenario(d), setup({{0, 0}}, {0.5}));
  f.step({E});  // good (0.50) aligned: r_new 1 + 1; then 0.45
  EXPECT_FLOAT_EQ(f.rewards[0], 2);
  EXPECT_EQ(f.env.condition_hundredths(0), 45);
  EXPECT_TRUE(f.env.good_at_step_start(0));
  EXPECT_FALSE(f.env.good(0));
  f.step({E});  // bad (0.45) aligned: 1 - 1
  EXPECT_FLOAT_EQ(f.rewards[0], 0);
}

// ---- Wear-out thresholds and failures ----

TEST(Wearout, ThresholdDrawnUniformlyUpToTheSmallerOfWearoutMaxAndCondition) {
  for (const double condition : {0.2, 0.9}) {
    pb::EnvConfig c;
    c.set_condition_min(condition);
    c.set_condition_max(condition);
    c.set_wearout_max(0.3);
    CoverageEnv env(Scenario::from_config(c));
    const int hi = condition < 0.3 ? 20 : 30;
    std::vector<int> seen(101, 0);
    for (std::uint64_t seed = 0; seed < 3000; ++seed) {
      env.reset(seed, nullptr);
      for (int i = 0; i < 2; ++i) {
        const double t = env.threshold(i);
        const int h = static_cast<int>(std::lround(t * 100));
        ASSERT_DOUBLE_EQ(t, h / 100.0);  // whole hundredths
        ASSERT_GE(h, 0);
        ASSERT_LE(h, hi) << "condition " << condition;
        ++seen[h];
      }
    }
    // Uniform on 0..hi: every value, none far from 6000 / (hi + 1).
    for (int h = 0; h <= hi; ++h) {
      EXPECT_GT(seen[h], 6000 / (hi + 1) / 2) << h;
      EXPECT_LT(seen[h], 6000 / (hi + 1) * 2) << h;
    }
  }
}

TEST(Wearout, NoThresholdsWhenOff) {
  pb::EnvConfig c;
  c.set_wear_head(50);
  CoverageEnv env(Scenario::from_config(c));
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    env.reset(seed, nullptr);
    EXPECT_EQ(env.threshold(0), 0);
    EXPECT_EQ(env.threshold(1), 0);
  }
}

// Fails when the condition after the move is below the threshold (not equal),
// after moving: it visited its target, gets the step reward (with r_coop,
// A counted before failures) plus r_wearout, and is inactive from then on.
TEST(Wearout, FailsOnceBelowTheThreshold) {
  Dyn d{.uavs = 2};
  d.wear_head = 5;
  d.wearout_max = 0.5;
  d.r_wearout = -30;
  EpisodeSetup s = setup({{4, 0}, {0, 4}}, {0.45, 0.9});
  s.thresholds = {0.4, 0};
  Fixture f(scenario(d), s);
  f.step({W, S});  // UAV 0 head: 0.40, not below 0.40
  EXPECT_TRUE(f.env.active(0));
  EXPECT_FALSE(f.env.failed_last_step(0));
  EXPECT_FLOAT_EQ(f.rewards[0], 1 - 1 + 1);  // r_new, bad aligned, r_coop
  const StepResult r = f.step({W, S});       // 0.35 < 0.40
  EXPECT_TRUE(f.env.failed_last_step(0));
  EXPECT_EQ(f.env.failure(0), FailureCause::Wearout);
  EXPECT_FALSE(f.env.active(0));
  EXPECT_FALSE(f.env.crashed_last_step(0));
  EXPECT_EQ(f.env.position(0), std::make_pair(2, 0));  // moved, position kept
  EXPECT_EQ(f.env.visits(2), 1);                       // and visited
  EXPECT_FLOAT_EQ(f.rewards[0], 1 - 1 + 1 - 30);       // r_coop: A = 2 before the failure
  EXPECT_FLOAT_EQ(f.rewards[1], 1 - 5 + 1);            // good, S is crosswind to an east wind
  EXPECT_EQ(r.reason, EndReason::None);
  EXPECT_FALSE(r.terminated);
  // Next step: UAV 0 is out (action -1, no reward), UAV 1 alone gets no r_coop.
  f.step({W, S});
  EXPECT_EQ(f.env.last_action(0), -1);
  EXPECT_FALSE(f.env.failed_last_step(0));  // failed in the step before, not this one
  EXPECT_TRUE(f.env.failed(0));
  EXPECT_EQ(f.rewards[0], 0);
  EXPECT_EQ(f.env.position(0), std::make_pair(2, 0));
}

TEST(Wearout, CrashIsNotAFailure) {
  Dyn d;
  d.wear_head = 50;
  d.wearout_max = 1;
  EpisodeSetup s = setup({{0, 0}}, {0.6});
  s.thresholds = {0.6};
  Fixture f(scenario(d), s);
  f.step({W});  // outside: crashes, no move, no wear
  EXPECT_TRUE(f.env.crashed_last_step(0));
  EXPECT_FALSE(f.env.failed_last_step(0));
  EXPECT_EQ(f.env.failure(0), FailureCause::None);
}

// ---- Sudden failures ----

TEST(SuddenFailure, AtItsStepOnlyIfTheUavIsActiveAndMoves) {
  Dyn d{.uavs = 2};
  EpisodeSetup s = setup({{1, 1}, {3, 3}}, {0.9, 0.9});
  s.sudden_failure = SuddenFailure{1, 3};
  {
    Fixture f(scenario(d), s);
    f.step({N, S});
    f.step({N, S});
    EXPECT_TRUE(f.env.active(1));
    f.step({N, W});  // step 3: UAV 1 moves to (2,2) and fails there
    EXPECT_TRUE(f.env.failed_last_step(1));
    EXPECT_EQ(f.env.failure(1), FailureCause::Sudden);
    EXPECT_FALSE(f.env.active(1));
    EXPECT_EQ(f.env.position(1), std::make_pair(2, 1));
    EXPECT_FALSE(f.env.failed_last_step(0));
    f.step({E, W});
    EXPECT_FALSE(f.env.failed_last_step(1));
  }
  {
    Fixture f(scenario(d), s);
    f.step({N, S});
    f.step({N, S});
    f.step({N, E});  // step 3: UAV 1 at (3,1) moves E to (4,1): fine, fails
    EXPECT_TRUE(f.env.failed_last_step(1));
  }
  {
    Fixture f(scenario(d), s);
    f.step({N, E});
    f.step({N, E});  // UAV 1 at (4,3) -> (5,3): crashes in step 2
    EXPECT_TRUE(f.env.crashed_last_step(1));
    f.step({N, S});  // step 3: UAV 1 is inactive: no failure
    EXPECT_FALSE(f.env.failed_last_step(1));
    EXPECT_EQ(f.env.failure(1), FailureCause::None);
  }
  {
    EpisodeSetup crash_at_t = s;
    crash_at_t.sudden_failure = SuddenFailure{1, 1};
    Fixture f(scenario(d), crash_at_t);
    f.step({N, E});  // step 1 = T: UAV 1 moves and fails
    f.step({N, E});  // its move off the grid is ignored: it is no longer active
    EXPECT_EQ(f.env.failure(1), FailureCause::Sudden);
    EXPECT_FALSE(f.env.crashed_last_step(1));
  }
}

TEST(SuddenFailure, CrashInStepTIsACrash) {
  Dyn d;
  EpisodeSetup s = setup({{0, 0}}, {0.9});
  s.sudden_failure = SuddenFailure{0, 1};
  Fixture f(scenario(d), s);
  f.step({S});
  EXPECT_TRUE(f.env.crashed_last_step(0));
  EXPECT_FALSE(f.env.failed_last_step(0));
}

TEST(SuddenFailure, WearoutInTheSameStepComesFirst) {
  Dyn d;
  d.wear_tail = 10;
  d.wearout_max = 1;
  d.r_wearout = -7;
  EpisodeSetup s = setup({{0, 0}, {4, 4}}, {0.5, 0.9});
  s.thresholds = {0.45, 0};
  s.sudden_failure = SuddenFailure{0, 1};
  d.uavs = 2;
  Fixture f(scenario(d), s);
  f.step({E, W});
  EXPECT_EQ(f.env.failure(0), FailureCause::Wearout);
  EXPECT_FLOAT_EQ(f.rewards[0],
                  1 + 1 + 1 - 7);  // new, good aligned (0.50 at the start), coop, wear-out
}

TEST(SuddenFailure, ScheduleDrawnUniformly) {
  pb::EnvConfig c;
  c.set_num_uavs(3);
  c.set_sudden_failure_prob(1);
  c.set_sudden_failure_last_step(7);
  CoverageEnv env(Scenario::from_config(c));
  std::set<int> uavs, steps;
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    env.reset(seed, nullptr);
    ASSERT_TRUE(env.sudden_failure().has_value());
    uavs.insert(env.sudden_failure()->uav);
    steps.insert(env.sudden_failure()->step);
  }
  EXPECT_EQ(uavs, (std::set<int>{0, 1, 2}));
  EXPECT_EQ(steps, (std::set<int>{1, 2, 3, 4, 5, 6, 7}));
  c.set_sudden_failure_prob(0.3);
  CoverageEnv sometimes(Scenario::from_config(c));
  int with = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    sometimes.reset(seed, nullptr);
    with += sometimes.sudden_failure().has_value();
  }
  EXPECT_NEAR(with / 2000.0, 0.3, 0.04);
}

// ---- What a failure means ----

// r_coop is decided with A after crashes and before failures.
TEST(Failure, CoopCountedBeforeFailures) {
  Dyn d{.uavs = 2};
  d.r_coop = 10;
  EpisodeSetup s = setup({{0, 0}, {4, 4}}, {0.9, 0.9});
  s.sudden_failure = SuddenFailure{0, 1};
  Fixture f(scenario(d), s);
  f.step({E, W});  // both tail/head aligned for a good UAV: +1
  EXPECT_TRUE(f.env.failed_last_step(0));
  EXPECT_FLOAT_EQ(f.rewards[0], 1 + 1 + 10);
  EXPECT_FLOAT_EQ(f.rewards[1], 1 + 1 + 10);
  f.step({E, W});
  EXPECT_FLOAT_EQ(f.rewards[1], 1 + 1);  // alone now
}

TEST(Failure, LastUavFailingEndsAllCrashed) {
  Dyn d{.uavs = 2};
  EpisodeSetup s = setup({{0, 0}, {4, 4}}, {0.9, 0.9});
  s.sudden_failure = SuddenFailure{1, 1};
  Fixture f(scenario(d), s);
  const StepResult r = f.step({S, W});  // UAV 0 crashes, UAV 1 moves and fails
  EXPECT_TRUE(f.env.crashed_last_step(0));
  EXPECT_TRUE(f.env.failed_last_step(1));
  EXPECT_EQ(r.reason, EndReason::AllCrashed);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  // r_coop: A after crashes = 1.
  EXPECT_FLOAT_EQ(f.rewards[1], 1 + 1);
}

// A failing move that completes the coverage ends COMPLETE; the failed UAV is
// not still active, so it gets no r_complete.
TEST(Failure, CompleteBeforeAllCrashedAndNoCompleteBonusForTheFailed) {
  Dyn d;
  d.width = 2;
  d.height = 1;
  d.r_complete = 100;
  EpisodeSetup s = setup({{0, 0}}, {0.9});
  s.sudden_failure = SuddenFailure{0, 1};
  Fixture f(scenario(d), s);
  const StepResult r = f.step({E});
  EXPECT_EQ(r.reason, EndReason::Complete);
  EXPECT_TRUE(f.env.failed_last_step(0));
  EXPECT_FLOAT_EQ(f.rewards[0], 1 + 1);
}

TEST(Failure, ObservationsSeeTheFailedUavInactive) {
  Dyn d{.uavs = 2};
  EpisodeSetup s = setup({{0, 0}, {2, 2}}, {0.9, 0.8});
  s.sudden_failure = SuddenFailure{1, 1};
  Fixture f(scenario(d), s);
  f.step({N, N});  // UAV 1 to (2,3), fails there
  const ObsLayout lay = ObsLayout::of(f.env.scenario());
  const float* o = f.uav_obs(0);
  EXPECT_EQ(o[lay.other_offsets()], 0.0f);
  EXPECT_EQ(o[lay.other_offsets() + 1], 0.0f);
  EXPECT_EQ(o[lay.other_active()], 0.0f);
  EXPECT_EQ(o[3 * 5 + 2], 0.1f);  // its cell: visited once, no UAV on it
  EXPECT_EQ(o[lay.other_conditions()], static_cast<float>(0.8));
  // The failed UAV's own history holds the move it flew.
  EXPECT_EQ(f.env.history(1)[0], N);
}

// The learner's view: a failure ends the UAV's trajectory terminally (like a
// crash, not truncated); the other UAV goes on.
TEST(Failure, EndsTheTrajectoryTerminallyInEnvBatch) {
  Dyn d{.uavs = 2};
  d.sudden_prob = 1;
  d.sudden_last = 1;
  const Scenario s = scenario(d);
  EnvBatch batch(s, 8, 5);
  // Moves that crash nobody: for each env, the first pair of actions whose
  // targets are in the grid, free, distinct and not a swap.
  std::vector<std::int32_t> actions(batch.num_agents());
  for (int k = 0; k < batch.num_envs(); ++k) {
    const CoverageEnv& env = batch.env(k);
    bool found = false;
    for (int a0 = 0; a0 < 4 && !found; ++a0) {
      for (int a1 = 0; a1 < 4 && !found; ++a1) {
        const int acts[2] = {a0, a1};
        int tx[2], ty[2];
        bool ok = true;
        for (int i = 0; i < 2; ++i) {
          tx[i] = env.position(i).first + kActionDx[acts[i]];
          ty[i] = env.position(i).second + kActionDy[acts[i]];
          ok = ok && tx[i] >= 0 && tx[i] < s.width && ty[i] >= 0 && ty[i] < s.height &&
               !env.obstacle(ty[i] * s.width + tx[i]);
        }
        ok = ok && !(tx[0] == tx[1] && ty[0] == ty[1]) &&
             !(tx[0] == env.position(1).first && ty[0] == env.position(1).second &&
               tx[1] == env.position(0).first && ty[1] == env.position(0).second);
        if (ok) {
          actions[2 * k] = a0;
          actions[2 * k + 1] = a1;
          found = true;
        }
      }
    }
    ASSERT_TRUE(found);
  }
  std::vector<int> failing(batch.num_envs());
  for (int k = 0; k < batch.num_envs(); ++k) failing[k] = batch.env(k).sudden_failure()->uav;
  batch.step(actions.data());
  for (int k = 0; k < batch.num_envs(); ++k) {
    const int f = 2 * k + failing[k], other = 2 * k + 1 - failing[k];
    EXPECT_TRUE(batch.env(k).failed_last_step(failing[k]));
    EXPECT_TRUE(batch.acted()[f]);
    EXPECT_TRUE(batch.terminated()[f]);
    EXPECT_FALSE(batch.truncated()[f]);
    EXPECT_FALSE(batch.active()[f]);
    EXPECT_FALSE(batch.terminated()[other]);
    EXPECT_TRUE(batch.active()[other]);
  }
  batch.step(actions.data());  // whatever happens to the others, the failed do not act
  for (int k = 0; k < batch.num_envs(); ++k) {
    if (batch.env(k).steps() == 2) {
      EXPECT_FALSE(batch.acted()[2 * k + failing[k]]);
    }
  }
}

// ---- External failures ----

TEST(ExternalFailure, TakesEffectAtTheStartOfTheNextStep) {
  Dyn d{.uavs = 2};
  d.r_coop = 10;
  Fixture f(scenario(d), setup({{0, 0}, {4, 4}}, {0.9, 0.9}));
  f.step({E, W});
  f.env.fail_externally(1);
  EXPECT_TRUE(f.env.external_failure_pending(1));
  EXPECT_TRUE(f.env.active(1));          // until the next step starts
  f.env.fail_externally(1);              // twice is one failure
  const StepResult r = f.step({E, 99});  // its action is ignored
  EXPECT_TRUE(f.env.failed_last_step(1));
  EXPECT_EQ(f.env.failure(1), FailureCause::External);
  EXPECT_FALSE(f.env.acted_last_step(1));
  EXPECT_EQ(f.env.last_action(1), -1);
  EXPECT_EQ(f.rewards[1], 0);
  EXPECT_EQ(f.env.position(1), std::make_pair(3, 4));  // did not move
  EXPECT_FLOAT_EQ(f.rewards[0], 1 + 1);                // not in A: no r_coop
  EXPECT_FALSE(r.terminated);
  const ObsLayout lay = ObsLayout::of(f.env.scenario());
  EXPECT_EQ(f.uav_obs(0)[lay.other_active()], 0.0f);
  EXPECT_EQ(f.uav_obs(0)[4 * 5 + 3], 0.1f);  // its cell no longer shows a UAV
}

TEST(ExternalFailure, OfTheLastUavEndsAllCrashed) {
  Fixture f(scenario(Dyn{}), setup({{2, 2}}, {0.9}));
  f.env.fail_externally(0);
  const StepResult r = f.step({N});
  EXPECT_EQ(r.reason, EndReason::AllCrashed);
  EXPECT_EQ(f.env.steps(), 1);
  EXPECT_EQ(f.env.visits(2 * 5 + 2), 1);
}

TEST(ExternalFailure, RejectsBadCalls) {
  Dyn d{.uavs = 2};
  Fixture f(scenario(d), setup({{0, 0}, {4, 4}}, {0.9, 0.9}));
  EXPECT_THROW(f.env.fail_externally(2), std::out_of_range);
  EXPECT_THROW(f.env.fail_externally(-1), std::out_of_range);
  f.step({S, W});  // UAV 0 crashes
  EXPECT_THROW(f.env.fail_externally(0), std::logic_error);
  f.env.fail_externally(1);
  f.step({0, 0});
  EXPECT_TRUE(f.env.done());
  EXPECT_THROW(f.env.fail_externally(1), std::logic_error);
}

TEST(ExternalFailure, ResetClearsAPendingFailure) {
  Fixture f(scenario(Dyn{}), setup({{2, 2}}, {0.9}));
  f.env.fail_externally(0);
  f.env.reset(setup({{2, 2}}, {0.9}), nullptr);
  EXPECT_FALSE(f.env.external_failure_pending(0));
  f.step({N});
  EXPECT_TRUE(f.env.active(0));
}

// ---- Wind shift ----

// Step T flies the old wind (load classes, rewards, wear); the observation
// after step T and every later step use the new one.
TEST(WindShift, StepTUsesTheOldWindTheObservationAfterItTheNew) {
  Dyn d;
  d.wear_cross = 4;
  d.wear_tail = 1;
  EpisodeSetup s = setup({{0, 0}}, {0.9}, {1, 0});
  s.wind_shift = WindShift{2, {0, 1}};
  Fixture f(scenario(d), s);
  const int wind_at = ObsLayout::of(f.env.scenario()).wind();
  f.step({N});  // cross under east wind: good cross -5
  EXPECT_FLOAT_EQ(f.rewards[0], 1 - 5);
  EXPECT_EQ(f.uav_obs(0)[wind_at], 1.0f);
  EXPECT_EQ(f.uav_obs(0)[wind_at + 1], 0.0f);
  f.step({N});  // step 2 = T: still east wind, cross
  EXPECT_FLOAT_EQ(f.rewards[0], 1 - 5);
  EXPECT_EQ(f.env.move_load_class(0), LoadClass::Cross);
  EXPECT_EQ(f.env.condition_hundredths(0), 82);
  EXPECT_EQ(f.uav_obs(0)[wind_at], 0.0f);  // the new wind is observed after step T
  EXPECT_EQ(f.uav_obs(0)[wind_at + 1], 1.0f);
  EXPECT_EQ(f.env.load_class(N), LoadClass::Tail);
  f.step({N});  // tail under north wind: good aligned +1, wear 1
  EXPECT_FLOAT_EQ(f.rewards[0], 1 + 1);
  EXPECT_EQ(f.env.move_load_class(0), LoadClass::Tail);
  EXPECT_EQ(f.env.condition_hundredths(0), 81);
}

TEST(WindShift, NewWindDiffersAndStepIsInRange) {
  for (const pb::WindMode mode : {pb::CARDINAL, pb::CONTINUOUS}) {
    pb::EnvConfig c;
    c.set_wind(mode);
    c.set_wind_shift_prob(1);
    c.set_wind_shift_last_step(4);
    CoverageEnv env(Scenario::from_config(c));
    std::set<int> steps;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
      env.reset(seed, nullptr);
      ASSERT_TRUE(env.wind_shift().has_value());
      const WindShift& w = *env.wind_shift();
      EXPECT_NE(w.wind, env.wind());
      EXPECT_NEAR(std::hypot(w.wind[0], w.wind[1]), 1.0, 1e-12);
      if (mode == pb::CARDINAL) {
        EXPECT_EQ(std::abs(w.wind[0]) + std::abs(w.wind[1]), 1.0);
      }
      steps.insert(w.step);
    }
    EXPECT_EQ(steps, (std::set<int>{1, 2, 3, 4}));
  }
}

// ---- Reset draw 7 comes after draws 1-4 ----

TEST(ResetDraws, DynamicsDoNotChangeTheStaticDraws) {
  pb::EnvConfig dynamic;
  dynamic.set_wear_head(5);
  dynamic.set_wearout_max(0.4);
  dynamic.set_sudden_failure_prob(0.5);
  dynamic.set_wind_shift_prob(0.5);
  CoverageEnv a(Scenario::paper()), b(Scenario::from_config(dynamic));
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    a.reset(seed, nullptr);
    b.reset(seed, nullptr);
    for (int c = 0; c < a.num_cells(); ++c) ASSERT_EQ(a.obstacle(c), b.obstacle(c));
    for (int i = 0; i < 2; ++i) {
      ASSERT_EQ(a.start(i), b.start(i));
      ASSERT_EQ(a.condition(i), b.condition(i));
    }
    ASSERT_EQ(a.wind(), b.wind());
  }
}

TEST(ResetDraws, SetupRejectsConditionsThatAreNotHundredths) {
  CoverageEnv env(scenario(Dyn{}));
  EXPECT_THROW(env.reset(setup({{0, 0}}, {0.555}), nullptr), std::invalid_argument);
  EXPECT_THROW(env.reset(setup({{0, 0}}, {1.5}), nullptr), std::invalid_argument);
  EpisodeSetup s = setup({{0, 0}}, {0.5});
  s.sudden_failure = SuddenFailure{1, 1};
  EXPECT_THROW(env.reset(s, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace swarmrl::env
