// Step rules, rewards, end reasons and observations of docs/environment.md, each on a
// hand-made state (CoverageEnv::reset(EpisodeSetup)).
#include "env/coverage_env.h"
#include "tests/env/env_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swarmrl::env {
namespace {

constexpr int N = 0, E = 1, S = 2, W = 3;

Scenario make_scenario(int width, int height, int uavs, int obstacles, int max_visits = 10,
                       int max_steps = 0) {
  pb::EnvConfig c;
  c.set_width(width);
  c.set_height(height);
  c.set_num_uavs(uavs);
  c.set_num_obstacles(obstacles);
  c.set_max_visits(max_visits);
  c.set_max_steps(max_steps);
  return Scenario::from_config(c);
}

using test_support::Fixture;

EpisodeSetup setup(std::vector<std::pair<int, int>> starts,
                   std::vector<std::pair<int, int>> obstacles = {},
                   std::vector<double> conditions = {}, std::array<double, 2> wind = {1, 0}) {
  EpisodeSetup s;
  s.starts = std::move(starts);
  s.obstacles = std::move(obstacles);
  s.conditions = conditions.empty() ? std::vector<double>(s.starts.size(), 0.9) : conditions;
  s.wind = wind;
  return s;
}

// Which UAVs crashed in the last step, UAV by UAV.
void expect_crashes(const CoverageEnv& env, const std::vector<bool>& crashed) {
  for (std::size_t i = 0; i < crashed.size(); ++i) {
    EXPECT_EQ(env.crashed_last_step(static_cast<int>(i)), crashed[i]) << "UAV " << i;
  }
}

// ---- Crashes (step rule 2) ----

TEST(Crash, A_OutsideTheGrid) {
  Fixture f(make_scenario(4, 4, 2, 0), setup({{0, 0}, {3, 3}}));
  f.step({W, S});
  EXPECT_TRUE(f.env.crashed_last_step(0));
  EXPECT_EQ(f.env.crash_rule_last_step(0), CrashRule::OutsideGrid);
  EXPECT_EQ(f.env.crash_rule_last_step(1), CrashRule::None);
  EXPECT_FALSE(f.env.active(0));
  EXPECT_EQ(f.env.position(0), std::make_pair(0, 0));  // keeps its last position
  EXPECT_FALSE(f.env.crashed_last_step(1));
  EXPECT_EQ(f.env.position(1), std::make_pair(3, 2));
  // U: 16 free - 3 visited.
  EXPECT_FLOAT_EQ(f.rewards[0], -100 - 13);
  EXPECT_EQ(f.env.visits(0), 1);  // the crashed UAV marks nothing
}

TEST(Crash, A_EveryBorder) {
  const Scenario s = make_scenario(3, 3, 1, 0);
  const std::pair<std::pair<int, int>, int> cases[] = {
      {{1, 2}, N}, {{2, 1}, E}, {{1, 0}, S}, {{0, 1}, W}};
  for (const auto& [start, action] : cases) {
    Fixture f(s, setup({start}));
    const StepResult r = f.step({action});
    EXPECT_TRUE(f.env.crashed_last_step(0)) << "action " << action;
    EXPECT_EQ(r.reason, EndReason::AllCrashed);
  }
}

TEST(Crash, B_IntoAnObstacle) {
  Fixture f(make_scenario(4, 4, 2, 1), setup({{0, 0}, {3, 3}}, {{1, 0}}));
  f.step({E, S});
  EXPECT_TRUE(f.env.crashed_last_step(0));
  EXPECT_EQ(f.env.crash_rule_last_step(0), CrashRule::Obstacle);
  EXPECT_FALSE(f.env.active(0));
  EXPECT_FALSE(f.env.crashed_last_step(1));
  EXPECT_EQ(f.env.visits(1), 0);             // obstacles never count visits
  EXPECT_FLOAT_EQ(f.rewards[0], -100 - 12);  // 15 free - 3 visited
}

TEST(Crash, C_SameTargetCrashesAllOfThem) {
  Fixture f(make_scenario(5, 5, 3, 0), setup({{0, 1}, {1, 2}, {2, 1}}));
  f.step({E, S, W});  // all three into (1, 1)
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(f.env.crashed_last_step(i)) << i;
  for (int i = 0; i < 3; ++i) EXPECT_EQ(f.env.crash_rule_last_step(i), CrashRule::SameTarget) << i;
  EXPECT_EQ(f.env.visits(1 * 5 + 1), 0);
}

TEST(Crash, C_OnlyThoseSharingTheTarget) {
  Fixture f(make_scenario(5, 5, 3, 0), setup({{0, 1}, {1, 2}, {3, 3}}));
  f.step({E, S, E});
  expect_crashes(f.env, {true, true, false});
  EXPECT_TRUE(f.env.active(2));
}

TEST(Crash, D_SwapCrashesBoth) {
  Fixture f(make_scenario(5, 5, 2, 0), setup({{1, 1}, {2, 1}}));
  f.step({E, W});
  expect_crashes(f.env, {true, true});
  EXPECT_EQ(f.env.crash_rule_last_step(0), CrashRule::Swap);
  EXPECT_EQ(f.env.crash_rule_last_step(1), CrashRule::Swap);
  EXPECT_EQ(f.env.position(0), std::make_pair(1, 1));
  EXPECT_EQ(f.env.position(1), std::make_pair(2, 1));
}

TEST(Crash, FollowingIntoAVacatedCellIsFine) {
  Fixture f(make_scenario(5, 5, 2, 0), setup({{1, 0}, {0, 0}}));
  f.step({E, E});  // UAV 1 moves into the cell UAV 0 leaves
  expect_crashes(f.env, {false, false});
  EXPECT_EQ(f.env.position(1), std::make_pair(1, 0));
}

TEST(Crash, NoCascadeFromAOrB) {
  // UAV 0 crashes out of the grid; UAV 1 moves onto UAV 0's cell: it is
  // removed from the field, so UAV 1 survives.
  Fixture f(make_scenario(5, 5, 2, 0), setup({{0, 0}, {1, 0}}));
  f.step({W, W});
  expect_crashes(f.env, {true, false});
  EXPECT_EQ(f.env.position(1), std::make_pair(0, 0));
  EXPECT_EQ(f.env.visits(0), 2);
}

TEST(Crash, NoCascadeFromC) {
  // UAVs 0 and 1 collide in (1, 1); UAV 2 moves onto UAV 0's cell (0, 1).
  Fixture f(make_scenario(5, 5, 3, 0), setup({{0, 1}, {1, 2}, {0, 0}}));
  f.step({E, S, N});
  expect_crashes(f.env, {true, true, false});
  EXPECT_EQ(f.env.position(2), std::make_pair(0, 1));
}

TEST(Crash, NoCascadeFromD) {
  // UAVs 0 and 1 swap and crash; UAV 2 moves on beside them untouched.
  Fixture f(make_scenario(5, 5, 3, 0), setup({{1, 1}, {2, 1}, {3, 1}}));
  f.step({E, W, N});
  expect_crashes(f.env, {true, true, false});
  EXPECT_EQ(f.env.position(2), std::make_pair(3, 2));
}

TEST(Crash, SharedTargetWithASwapperCrashesUnderC) {
  // UAV 2 targets (2, 1), also UAV 0's target: rule (c) among the (a)/(b)
  // survivors, independent of the swap.
  Fixture f(make_scenario(5, 5, 3, 0), setup({{1, 1}, {2, 1}, {2, 2}}));
  f.step({E, W, S});
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(f.env.crashed_last_step(i)) << i;
  // UAV 0 fits (c) and (d) and is named by (c); UAV 1 only swapped.
  EXPECT_EQ(f.env.crash_rule_last_step(0), CrashRule::SameTarget);
  EXPECT_EQ(f.env.crash_rule_last_step(1), CrashRule::Swap);
  EXPECT_EQ(f.env.crash_rule_last_step(2), CrashRule::SameTarget);
}

TEST(Crash, TheRuleIsClearedByTheNextStepAndByReset) {
  Fixture f(make_scenario(5, 5, 2, 0), setup({{0, 0}, {4, 4}}));
  f.step({W, S});
  ASSERT_EQ(f.env.crash_rule_last_step(0), CrashRule::OutsideGrid);
  f.step({N, S});  // UAV 0 is inactive: it neither acts nor crashes again
  EXPECT_EQ(f.env.crash_rule_last_step(0), CrashRule::None);
  f.step({N, E});
  ASSERT_EQ(f.env.crash_rule_last_step(1), CrashRule::OutsideGrid);
  f.env.reset(setup({{0, 0}, {4, 4}}), f.obs.data());
  EXPECT_EQ(f.env.crash_rule_last_step(1), CrashRule::None);
}

TEST(Crash, CrashedUavIsIgnoredAfterwards) {
  Fixture f(make_scenario(5, 5, 2, 0), setup({{0, 0}, {2, 2}}));
  f.step({W, N});
  ASSERT_FALSE(f.env.active(0));
  f.step({99, N});  // the inactive UAV's action is ignored, even if invalid
  EXPECT_FALSE(f.env.acted_last_step(0));
  EXPECT_FLOAT_EQ(f.rewards[0], 0.0f);
  EXPECT_EQ(f.env.last_action(0), -1);
}

TEST(Step, InvalidActionThrows) {
  Fixture f(make_scenario(5, 5, 1, 0), setup({{2, 2}}));
  EXPECT_THROW(f.step({4}), std::invalid_argument);
  EXPECT_THROW(f.step({-1}), std::invalid_argument);
}

TEST(Step, AfterTheEndThrows) {
  Fixture f(make_scenario(5, 5, 1, 0), setup({{0, 0}}));
  f.step({W});
  ASSERT_TRUE(f.env.done());
  EXPECT_THROW(f.step({N}), std::logic_error);
}

// ---- Rewards (step rule 5 and the usage table) ----

struct RewardCase {
  double condition;
  int action;  // wind is east: E tail, W head, N/S cross
  bool revisit;
  bool two_active;
  double expected;
};

TEST(Reward, Table) {
  const RewardCase cases[] = {
      // good (>= 0.5), aligned (+1) / cross (-5)
      {0.9, E, false, false, 1 + 1},
      {0.9, W, false, false, 1 + 1},
      {0.9, N, false, false, 1 - 5},
      {0.5, S, false, false, 1 - 5},  // exactly good_condition counts as good
      // bad, aligned (-1) / cross (+5)
      {0.49, E, false, false, 1 - 1},
      {0.1, W, false, false, 1 - 1},
      {0.3, N, false, false, 1 + 5},
      // revisit
      {0.9, E, true, false, -1 + 1},
      {0.3, N, true, false, -1 + 5},
      // coop when A > 1
      {0.9, E, false, true, 1 + 1 + 1},
      {0.3, S, true, true, -1 + 5 + 1},
  };
  constexpr int kOpposite[4] = {S, W, N, E};
  for (const auto& c : cases) {
    const int uavs = c.two_active ? 2 : 1;
    const Scenario s = make_scenario(6, 6, uavs, 0);
    const std::pair<int, int> target = {2 + kActionDx[c.action], 2 + kActionDy[c.action]};
    std::vector<std::pair<int, int>> starts = {c.revisit ? target : std::make_pair(2, 2)};
    if (uavs == 2) starts.push_back({5, 5});
    Fixture f(s, setup(starts, {}, std::vector<double>(uavs, c.condition)));
    if (c.revisit) {
      // Leave the (visited) start cell and come back to it.
      f.step(uavs == 2 ? std::vector<std::int32_t>{kOpposite[c.action], W}
                       : std::vector<std::int32_t>{kOpposite[c.action]});
      ASSERT_EQ(f.env.position(0), std::make_pair(2, 2));
    }
    f.step(uavs == 2 ? std::vector<std::int32_t>{c.action, S}
                     : std::vector<std::int32_t>{c.action});
    ASSERT_FALSE(f.env.crashed_last_step(0));
    ASSERT_EQ(f.env.position(0), target);
    EXPECT_EQ(f.env.visits(target.second * 6 + target.first), c.revisit ? 2 : 1);
    EXPECT_DOUBLE_EQ(f.env.last_reward(0), c.expected)
        << "condition " << c.condition << " action " << c.action << " revisit " << c.revisit
        << " two_active " << c.two_active;
    EXPECT_FLOAT_EQ(f.rewards[0], static_cast<float>(c.expected));
  }
}

TEST(Reward, UsageFollowsTheWindDirection) {
  // Wind north: N tail, S head (aligned), E/W cross. A bad UAV going east
  // gets the cross bonus +5.
  Fixture f(make_scenario(6, 6, 1, 0), setup({{2, 2}}, {}, {0.2}, {0, 1}));
  f.step({E});
  EXPECT_DOUBLE_EQ(f.env.last_reward(0), 1 + 5);
  f.step({N});
  EXPECT_DOUBLE_EQ(f.env.last_reward(0), 1 - 1);
  EXPECT_EQ(f.env.load_class(N), LoadClass::Tail);
  EXPECT_EQ(f.env.load_class(S), LoadClass::Head);
  EXPECT_EQ(f.env.load_class(E), LoadClass::Cross);
  EXPECT_DOUBLE_EQ(f.env.energy_cost(N), 0.0);
  EXPECT_DOUBLE_EQ(f.env.energy_cost(E), 0.5);
  EXPECT_DOUBLE_EQ(f.env.energy_cost(S), 1.0);
}

TEST(Reward, ContinuousWindLoadClassBoundaries) {
  // EC = (1 - cos)/2: CROSS iff 0.25 <= EC <= 0.75, i.e. |cos| <= 0.5.
  const double c60 = 0.5, s60 = std::sqrt(3.0) / 2;  // 60 degrees off east
  Fixture f(make_scenario(6, 6, 1, 0), setup({{2, 2}}, {}, {0.9}, {c60, s60}));
  EXPECT_NEAR(f.env.energy_cost(E), 0.25, 1e-12);
  EXPECT_EQ(f.env.load_class(N), LoadClass::Tail);  // cos 30 deg: EC 0.067
  EXPECT_EQ(f.env.load_class(W), f.env.energy_cost(W) > 0.75 ? LoadClass::Head : LoadClass::Cross);
  EXPECT_EQ(f.env.load_class(S), LoadClass::Head);
}

TEST(Reward, CrashedUavGetsOnlyTheFailPenalty) {
  pb::EnvConfig c;
  c.set_width(4);
  c.set_height(4);
  c.set_num_obstacles(0);
  c.set_r_fail_base(-30);
  c.set_r_coop(7);
  Fixture f(Scenario::from_config(c), setup({{0, 0}, {3, 3}}, {}, {0.9, 0.9}));
  f.step({W, S});
  EXPECT_DOUBLE_EQ(f.env.last_reward(0), -30 - 13);
  EXPECT_DOUBLE_EQ(f.env.last_reward(1), 1 - 5);  // A = 1 after the crash: no coop
  EXPECT_DOUBLE_EQ(f.env.episode_return(), -43 - 4);
}

// ---- End of the episode (step rule 7) ----

TEST(End, CompleteGivesRComplete) {
  pb::EnvConfig c;
  c.set_width(2);
  c.set_height(2);
  c.set_num_obstacles(0);
  c.set_r_complete(50);
  Fixture g(Scenario::from_config(c), setup({{0, 0}, {1, 1}}, {}, {0.9, 0.9}));
  const StepResult r = g.step({E, W});  // to (1,0) and (0,1): all 4 cells visited
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.reason, EndReason::Complete);
  EXPECT_EQ(g.env.end_reason(), EndReason::Complete);
  // new +1, good aligned +1 (wind east: E tail, W head), coop +1, r_complete 50.
  EXPECT_DOUBLE_EQ(g.env.last_reward(0), 1 + 1 + 1 + 50);
  EXPECT_DOUBLE_EQ(g.env.last_reward(1), 1 + 1 + 1 + 50);
  EXPECT_DOUBLE_EQ(g.env.coverage(), 1.0);
}

TEST(End, CompleteBeatsInefficient) {
  // max_visits 1: the revisit that completes the map also over-visits a cell.
  Fixture f(make_scenario(3, 1, 2, 0, /*max_visits=*/1), setup({{0, 0}, {1, 0}}));
  // UAV 1 moves to (2, 0) (last unvisited), UAV 0 to (1, 0) (count 2 > 1).
  const StepResult r = f.step({E, E});
  EXPECT_EQ(r.reason, EndReason::Complete);
  EXPECT_TRUE(r.terminated);
  EXPECT_DOUBLE_EQ(f.env.last_reward(0), -1 + 1 + 1);  // no INEFFICIENT penalty
}

TEST(End, InefficientPenalisesEveryActiveUav) {
  // max_visits 2 on 5x1: UAV 0 bounces on cells 0/1 until a count reaches 3.
  Fixture f(make_scenario(5, 1, 2, 0, /*max_visits=*/2), setup({{0, 0}, {4, 0}}));
  f.step({E, W});                       // (1,0) new, (3,0) new;   counts: c0=1 c1=1 c3=1 c4=1
  f.step({W, E});                       // (0,0) 2,  (4,0) 2
  f.step({E, W});                       // (1,0) 2,  (3,0) 2
  const StepResult r = f.step({W, E});  // (0,0) 3 > 2 -> INEFFICIENT; U = 1 (cell 2)
  EXPECT_EQ(r.reason, EndReason::Inefficient);
  EXPECT_TRUE(r.terminated);
  // revisit -1, E/W with east wind aligned +1 (good), coop +1, then -100 - 1.
  EXPECT_DOUBLE_EQ(f.env.last_reward(0), -1 + 1 + 1 - 101);
  EXPECT_DOUBLE_EQ(f.env.last_reward(1), -1 + 1 + 1 - 101);
}

TEST(End, InefficientDoesNotAddToACrashedUav) {
  Fixture f(make_scenario(4, 1, 2, 0, /*max_visits=*/1), setup({{0, 0}, {3, 0}}));
  f.step({E, E});  // UAV 1 crashes (a); UAV 0 -> (1,0) new
  ASSERT_FALSE(f.env.active(1));
  const StepResult r = f.step({W});  // (0,0) count 2 > 1
  EXPECT_EQ(r.reason, EndReason::Inefficient);
  EXPECT_DOUBLE_EQ(f.env.last_reward(0), -1 + 1 - 100 - 1);
  EXPECT_DOUBLE_EQ(f.env.last_reward(1), 0.0);

  Fixture g(make_scenario(4, 1, 2, 0, /*max_visits=*/1), setup({{1, 0}, {3, 0}}));
  const StepResult r2 = g.step({W, E});  // UAV 0 -> (0,0) new; UAV 1 crashes
  EXPECT_EQ(r2.reason, EndReason::None);
  EXPECT_DOUBLE_EQ(g.env.last_reward(1), -100 - 1);
}

TEST(End, InefficientBeatsMaxSteps) {
  Fixture f(make_scenario(4, 1, 1, 0, /*max_visits=*/1, /*max_steps=*/2), setup({{0, 0}}));
  f.step({E});
  const StepResult r = f.step({W});
  EXPECT_EQ(r.reason, EndReason::Inefficient);
}

TEST(End, AllCrashed) {
  Fixture f(make_scenario(4, 4, 2, 0), setup({{0, 0}, {3, 3}}));
  const StepResult r = f.step({W, N});
  EXPECT_EQ(r.reason, EndReason::AllCrashed);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
}

TEST(End, AllCrashedBeatsMaxSteps) {
  Fixture f(make_scenario(4, 4, 1, 0, 10, /*max_steps=*/1), setup({{0, 0}}));
  EXPECT_EQ(f.step({W}).reason, EndReason::AllCrashed);
}

TEST(End, CompleteBeatsMaxSteps) {
  Fixture f(make_scenario(2, 1, 1, 0, 10, /*max_steps=*/1), setup({{0, 0}}));
  EXPECT_EQ(f.step({E}).reason, EndReason::Complete);
}

TEST(End, MaxStepsTruncatesWithoutPenalty) {
  Fixture f(make_scenario(5, 5, 1, 0, 10, /*max_steps=*/3), setup({{0, 0}}));
  EXPECT_EQ(f.step({E}).reason, EndReason::None);
  EXPECT_EQ(f.step({E}).reason, EndReason::None);
  const StepResult r = f.step({E});
  EXPECT_EQ(r.reason, EndReason::MaxSteps);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_DOUBLE_EQ(f.env.last_reward(0), 1 + 1);  // new + good aligned, nothing else
  EXPECT_EQ(f.env.steps(), 3);
}

TEST(End, DefaultMaxStepsIsTwiceTheCells) {
  // A UAV bouncing in a 2x3 grid (6 cells): max_steps 12, max_visits high.
  Fixture f(make_scenario(3, 2, 1, 0, /*max_visits=*/100), setup({{0, 0}}));
  StepResult r;
  for (int t = 0; t < 12; ++t) {
    ASSERT_FALSE(f.env.done()) << t;
    r = f.step({t % 2 == 0 ? N : S});
  }
  EXPECT_EQ(r.reason, EndReason::MaxSteps);
}

TEST(End, VisitHistogramAndCoverage) {
  Fixture f(make_scenario(4, 1, 1, 0, /*max_visits=*/2), setup({{0, 0}}));
  f.step({E});
  f.step({W});
  // counts: 2, 1, 0, 0
  const std::vector<int> expected = {2, 1, 1, 0};
  EXPECT_EQ(f.env.visit_histogram(), expected);
  EXPECT_DOUBLE_EQ(f.env.coverage(), 0.5);
}

// ---- Movement history (step rule 6) ----

TEST(History, MostRecentFirstLengthFive) {
  Fixture f(make_scenario(8, 8, 1, 0, 100), setup({{0, 0}}));
  const std::vector<int> moves = {N, E, N, E, E, S};
  for (int a : moves) f.step({a});
  const auto& h = f.env.history(0);
  EXPECT_EQ(h[0], S);
  EXPECT_EQ(h[1], E);
  EXPECT_EQ(h[2], E);
  EXPECT_EQ(h[3], N);
  EXPECT_EQ(h[4], E);  // the first N dropped
}

// ---- Observations ----

// 4x3 grid, obstacle (2,1), max_visits 2, three UAVs; wind north.
// Cell indices: y*4 + x.
struct ObsWorld {
  ObsWorld()
      : f(make_scenario(4, 3, 3, 1, /*max_visits=*/2),
          setup({{0, 0}, {3, 2}, {0, 2}}, {{2, 1}}, {0.3, 0.8, 0.55}, {0, 1})) {}
  Fixture f;
};

TEST(Observation, SizeFormula) {
  EXPECT_EQ(make_scenario(4, 3, 3, 1).obs_size(), 12 + 31 + 8);
  EXPECT_EQ(make_scenario(10, 10, 1, 3).obs_size(), 131);
  EXPECT_EQ(make_scenario(10, 10, 4, 3).obs_size(), 143);
}

TEST(Observation, EverySectionAfterAStepWithActiveOthers) {
  ObsWorld w;
  // UAV 0 E -> (1,0); UAV 1 S -> (3,1); UAV 2 N -> outside: crash.
  w.f.step({E, S, N});
  ASSERT_FALSE(w.f.env.active(2));
  // UAV 1 at (3,1).
  const float t = 1.0f / 3, h = 0.5f;
  const std::vector<float> expected = {
      // 1. map: counts c0=1 c1=1(UAV 0 -> 1.0) c6 obstacle c7=1 (own) c8=1 c11=1; mv 2
      0.5f, 1.0f, 0.0f, 0.0f,  //
      0.0f, 0.0f, 1.0f, 0.5f,  //
      0.5f, 0.0f, 0.0f, 0.5f,  //
      // 2. own position (3/3, 1/2)
      1.0f, 0.5f,
      // 3. offsets: UAV 0 at (1,0): (-2/3, -1/2); UAV 2 inactive: 0, 0
      static_cast<float>(-2.0 / 3), -h, 0.0f, 0.0f,
      // 4. closest unvisited from (3,1): (3,0) at distance 1
      0.0f, -h,
      // 5. surroundings N (3,2)=0.5, E outside 1, S (3,0)=0, W obstacle 1
      0.5f, 1.0f, 0.0f, 1.0f,
      // 6. history: S, then empty
      0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
      // 7-9. own condition, others' conditions, others' active flags
      0.8f, 0.3f, 0.55f, 1.0f, 0.0f,
      // 10. wind
      0.0f, 1.0f};
  ASSERT_EQ(static_cast<int>(expected.size()), w.f.env.obs_size());
  const std::vector<float> got(w.f.uav_obs(1), w.f.uav_obs(1) + w.f.env.obs_size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_EQ(got[k], expected[k]) << "entry " << k;
  (void)t;
}

TEST(Observation, EverySectionWithInactiveOthersAndHistory) {
  ObsWorld w;
  w.f.step({E, S, N});  // UAV 2 crashes
  w.f.step({N, W, 0});  // UAV 0 -> (1,1); UAV 1 into the obstacle: crash
  w.f.step({S, 0, 0});  // UAV 0 -> (1,0) again: count 2
  ASSERT_TRUE(w.f.env.active(0));
  ASSERT_FALSE(w.f.env.active(1));
  const float t = static_cast<float>(1.0 / 3);
  const std::vector<float> expected = {
      // 1. map (no other active UAV): c0=1 c1=2 c5=1 c6 obstacle c7=1 c8=1 c11=1
      0.5f, 1.0f, 0.0f, 0.0f,  //
      0.0f, 0.5f, 1.0f, 0.5f,  //
      0.5f, 0.0f, 0.0f, 0.5f,  //
      // 2. own position (1/3, 0)
      t, 0.0f,
      // 3. both others inactive
      0.0f, 0.0f, 0.0f, 0.0f,
      // 4. closest unvisited from (1,0): (2,0) at distance 1
      t, 0.0f,
      // 5. surroundings N (1,1)=0.5, E (2,0)=0, S outside 1, W (0,0)=0.5
      0.5f, 0.0f, 1.0f, 0.5f,
      // 6. history S, N, E, empty, empty
      0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
      // 7-9.
      0.3f, 0.8f, 0.55f, 0.0f, 0.0f,
      // 10.
      0.0f, 1.0f};
  const std::vector<float> got(w.f.uav_obs(0), w.f.uav_obs(0) + w.f.env.obs_size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_EQ(got[k], expected[k]) << "entry " << k;
}

TEST(Observation, ResetObservation) {
  ObsWorld w;
  // UAV 2 at (0,2), others at (0,0) and (3,2) active; empty history.
  const float* o = w.f.uav_obs(2);
  const std::vector<float> map = {1.0f, 0, 0, 0, 0, 0, 1.0f, 0, 0.5f, 0, 0, 1.0f};
  for (int c = 0; c < 12; ++c) EXPECT_EQ(o[c], map[c]) << c;
  EXPECT_EQ(o[12], 0.0f);   // x 0
  EXPECT_EQ(o[13], 1.0f);   // y 2/2
  EXPECT_EQ(o[14], 0.0f);   // UAV 0 dx 0
  EXPECT_EQ(o[15], -1.0f);  // UAV 0 dy -2/2
  EXPECT_EQ(o[16], 1.0f);   // UAV 1 dx 3/3
  EXPECT_EQ(o[17], 0.0f);
  // closest unvisited from (0,2): (1,2) idx 9 and (0,1) idx 4 at distance 1: lowest index 4.
  EXPECT_EQ(o[18], 0.0f);
  EXPECT_EQ(o[19], -0.5f);
  for (int k = 24; k < 44; ++k) EXPECT_EQ(o[k], 0.0f) << k;  // empty history
  EXPECT_EQ(o[44], 0.55f);
  EXPECT_EQ(o[47], 1.0f);
  EXPECT_EQ(o[48], 1.0f);
}

TEST(Observation, ClosestUnvisitedTiesGoToTheLowestIndex) {
  // 5x5, UAV at the centre; unvisited cells at distance 1 in every direction:
  // the lowest index is the south neighbour (2,1) = 7.
  Fixture f(make_scenario(5, 5, 1, 0), setup({{2, 2}}));
  const float* o = f.uav_obs(0);
  EXPECT_EQ(o[25 + 2], 0.0f);
  EXPECT_EQ(o[25 + 3], -0.25f);
  // After moving S to (2,1), ties at distance 1: (2,0)=2, (1,1)=6, (3,1)=8 -> 2.
  f.step({S});
  EXPECT_EQ(o[25 + 2], 0.0f);
  EXPECT_EQ(o[25 + 3], -0.25f);
}

TEST(Observation, ClosestUnvisitedNoneLeftIsZero) {
  Fixture f(make_scenario(3, 1, 2, 0), setup({{0, 0}, {2, 0}}));
  // Only (1,0) unvisited; UAV 0 sees it at +1/2.
  EXPECT_EQ(f.uav_obs(0)[3 + 2 + 2], 0.5f);  // map 3, pos 2, other 2, closest
  EXPECT_EQ(f.uav_obs(1)[3 + 2 + 2], -0.5f);
  Fixture g(make_scenario(2, 1, 2, 0), setup({{0, 0}, {1, 0}}));
  EXPECT_EQ(g.uav_obs(0)[2 + 2 + 2], 0.0f);  // map 2, pos 2, other 2, closest 2
  EXPECT_EQ(g.uav_obs(0)[2 + 2 + 2 + 1], 0.0f);
}

TEST(Observation, SurroundingsMarkActiveNeighboursAndTheBorder) {
  Fixture f(make_scenario(3, 3, 2, 0), setup({{0, 0}, {1, 0}}));
  const float* o = f.uav_obs(0);
  const int base = 9 + 2 + 2 + 2;
  EXPECT_EQ(o[base + 0], 0.0f);  // N (0,1)
  EXPECT_EQ(o[base + 1], 1.0f);  // E holds UAV 1
  EXPECT_EQ(o[base + 2], 1.0f);  // S outside
  EXPECT_EQ(o[base + 3], 1.0f);  // W outside
  EXPECT_EQ(o[1], 1.0f);         // map: UAV 1's cell
  EXPECT_EQ(o[0], 0.1f);         // own cell: count 1 / 10
}

TEST(Observation, DimensionOneDividesByOne) {
  Fixture f(make_scenario(1, 4, 1, 0), setup({{0, 1}}));
  const float* o = f.uav_obs(0);
  EXPECT_EQ(o[4], 0.0f);                         // x / 1
  EXPECT_EQ(o[5], static_cast<float>(1.0 / 3));  // y / 3
  EXPECT_EQ(o[6], 0.0f);                         // closest (0,0): dx 0
  EXPECT_EQ(o[7], static_cast<float>(-1.0 / 3));
}

TEST(Observation, MapSaturatesAtMaxVisits) {
  Fixture f(make_scenario(3, 1, 1, 0, /*max_visits=*/3), setup({{0, 0}}));
  f.step({E});
  f.step({W});
  f.step({E});
  f.step({W});  // (0,0): 3 visits
  EXPECT_EQ(f.uav_obs(0)[0], 1.0f);
  EXPECT_EQ(f.uav_obs(0)[1], static_cast<float>(2.0 / 3));
}

}  // namespace
}  // namespace swarmrl::env

namespace swarmrl::env {
namespace {

TEST(Observation, ObserveInactiveOffLeavesRowsOfUavsInactiveBeforeTheStep) {
  const Scenario s = make_scenario(5, 5, 2, 0);
  for (bool observe : {true, false}) {
    Fixture f(s, setup({{0, 0}, {2, 2}}));
    f.env.set_observe_inactive(observe);
    f.step({W, N});  // UAV 0 crashes: its row is still written (its final observation)
    std::vector<float> crashed_row(f.uav_obs(0), f.uav_obs(0) + s.obs_size());
    std::vector<float> expected(s.obs_size());
    f.env.write_observation(0, expected.data());
    EXPECT_EQ(crashed_row, expected);
    f.step({0, N});  // UAV 0 already inactive
    f.env.write_observation(0, expected.data());
    const std::vector<float> row(f.uav_obs(0), f.uav_obs(0) + s.obs_size());
    if (observe) {
      EXPECT_EQ(row, expected);
    } else {
      EXPECT_EQ(row, crashed_row);
      EXPECT_NE(row, expected);  // the map changed under it
    }
  }
}

}  // namespace
}  // namespace swarmrl::env
