#include "env/eval_metrics.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "env/baseline_policy.h"
#include "env/random_policy.h"

namespace swarmrl::env {
namespace {

constexpr int N = 0, E = 1, S = 2, W = 3;

Scenario small(int width, int height, int uavs) {
  pb::EnvConfig c;
  c.set_width(width);
  c.set_height(height);
  c.set_num_uavs(uavs);
  c.set_num_obstacles(0);
  c.set_max_visits(3);
  return Scenario::from_config(c);
}

// A hand-made start: UAV starts, conditions, wind.
EpisodeSetup mission(std::vector<std::pair<int, int>> starts, std::vector<double> conditions,
                     std::array<double, 2> wind) {
  EpisodeSetup setup;
  setup.starts = std::move(starts);
  setup.conditions = std::move(conditions);
  setup.wind = wind;
  return setup;
}

void play(CoverageEnv& env, EvalMetrics& m, const std::vector<std::vector<std::int32_t>>& steps) {
  for (const auto& a : steps) {
    const StepResult r = env.step(a.data(), nullptr, nullptr);
    m.on_step(env, r, nullptr);
  }
  m.on_end(env, 0);
}

TEST(EvalMetrics, HandComputedTwoMissions) {
  // Wind east. UAV 0 bad (0.2), UAV 1 good (0.8): span 0.6 >= 0.5.
  const Scenario s = small(3, 2, 2);
  CoverageEnv env(s);
  EvalMetrics m;
  const EpisodeSetup setup = mission({{0, 0}, {2, 1}}, {0.2, 0.8}, {1, 0});
  env.reset(setup, nullptr);
  // Mission 1: UAV 0 N (cross), E (tail, following UAV 1), S (cross, following);
  //            UAV 1 W (head), S (cross), E (tail): COMPLETE after 3 steps.
  play(env, m, {{N, W}, {E, S}, {S, E}});
  ASSERT_EQ(env.end_reason(), EndReason::Complete) << env.steps();
  // Mission 2: UAV 0 crashes W at once (no move) while UAV 1 moves S (cross);
  // then UAV 1 alone (not counted for wind load) N (cross), then E out: crash.
  env.reset(setup, nullptr);
  play(env, m, {{W, S}, {0, N}, {0, E}});
  ASSERT_EQ(env.end_reason(), EndReason::AllCrashed);

  const EvalReport r = m.report();
  EXPECT_EQ(r.missions, 2);
  EXPECT_DOUBLE_EQ(r.full_coverage_rate, 0.5);
  EXPECT_DOUBLE_EQ(r.crash_rate, 0.5);
  EXPECT_EQ(r.crashed_uavs, (std::array<int, kCrashRules>{2, 0, 0, 0}));  // both out of the grid
  EXPECT_DOUBLE_EQ(r.inefficient_rate, 0.0);
  ASSERT_TRUE(r.mean_steps_complete.has_value());
  EXPECT_DOUBLE_EQ(*r.mean_steps_complete, 3.0);
  // Bad: cross, tail, cross. Good: head, cross, tail + cross (mission 2, step 1).
  EXPECT_DOUBLE_EQ(r.wind_load_bad[0], 0.0);
  EXPECT_DOUBLE_EQ(r.wind_load_bad[1], 2.0 / 3);
  EXPECT_DOUBLE_EQ(r.wind_load_bad[2], 1.0 / 3);
  EXPECT_DOUBLE_EQ(r.wind_load_good[0], 1.0 / 4);
  EXPECT_DOUBLE_EQ(r.wind_load_good[1], 2.0 / 4);
  EXPECT_DOUBLE_EQ(r.wind_load_good[2], 1.0 / 4);
  // Energy over every move: bad 0.5, 0, 0.5; good 1, 0.5, 0, 0.5, 0.5.
  EXPECT_DOUBLE_EQ(*r.mean_energy_cost_bad, 1.0 / 3);
  EXPECT_DOUBLE_EQ(*r.mean_energy_cost_good, 2.5 / 5);
  // Histograms (6 free cells, v = 0..4): [0,4,2,0,0] and [3,2,1,0,0].
  EXPECT_EQ(r.visit_histogram_mean, (std::vector<double>{1.5, 3, 1.5, 0, 0}));
  EXPECT_EQ(r.visit_histogram_std, (std::vector<double>{1.5, 1, 0.5, 0, 0}));
  // Returns: mission 1: 7 + 3 - 1 - 3 + 5 + 3 = 14; mission 2: -103 - 4 - 6 - 103.
  EXPECT_DOUBLE_EQ(r.mean_return, (14.0 - 216.0) / 2);
}

TEST(EvalMetrics, CrashedUavsAreCountedByTheirRule) {
  const Scenario s = small(4, 4, 3);
  CoverageEnv env(s);
  EvalMetrics m;
  // Mission 1: UAVs 0 and 1 both into (1, 1) (c); UAV 2 east out of the grid (a).
  env.reset(mission({{0, 1}, {1, 2}, {3, 3}}, {0.5, 0.5, 0.5}, {1, 0}), nullptr);
  play(env, m, {{E, S, E}});
  // Mission 2: UAVs 0 and 1 swap (d); UAV 2 north out of the grid (a).
  env.reset(mission({{1, 1}, {2, 1}, {3, 3}}, {0.5, 0.5, 0.5}, {1, 0}), nullptr);
  play(env, m, {{E, W, N}});
  // Mission 3: no crash.
  env.reset(mission({{1, 1}, {2, 1}, {3, 3}}, {0.5, 0.5, 0.5}, {1, 0}), nullptr);
  play(env, m, {{N, N, S}});
  const EvalReport r = m.report();
  EXPECT_DOUBLE_EQ(r.crash_rate, 2.0 / 3);
  EXPECT_EQ(r.crashed_uavs, (std::array<int, kCrashRules>{2, 0, 2, 2}));
  const auto j = nlohmann::json::parse(report_json(r));
  EXPECT_EQ(
      j["crashed_uavs"],
      nlohmann::json({{"outside_grid", 2}, {"obstacle", 0}, {"same_target", 2}, {"swap", 2}}));
  EXPECT_NE(report_table(r).find("crashed_uavs same_target"), std::string::npos);
}

TEST(EvalMetrics, SpanBelowHalfIsNotCountedForWindLoad) {
  const Scenario s = small(4, 4, 2);
  CoverageEnv env(s);
  EvalMetrics m;
  env.reset(mission({{0, 0}, {3, 3}}, {0.3, 0.7}, {1, 0}), nullptr);  // good and bad, but span 0.4
  play(env, m, {{N, S}, {W, E}});
  const EvalReport r = m.report();
  EXPECT_EQ(r.wind_load_bad, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(r.wind_load_good, (std::array<double, 3>{0, 0, 0}));
  EXPECT_TRUE(r.mean_energy_cost_bad.has_value());  // energy counts every move
  EXPECT_FALSE(r.mean_steps_complete.has_value());
}

TEST(EvalMetrics, SpanOfExactlyHalfCounts) {
  // 0.6 - 0.1 is 0.49999999999999994 in doubles; 2-decimal conditions span 0.5.
  const Scenario s = small(4, 4, 2);
  CoverageEnv env(s);
  EvalMetrics m;
  env.reset(mission({{0, 0}, {3, 3}}, {0.1, 0.6}, {1, 0}), nullptr);
  play(env, m, {{N, S}});
  EXPECT_DOUBLE_EQ(m.report().wind_load_bad[1], 1.0);
}

TEST(EvalMetrics, HistogramMeanAndPopulationStd) {
  const Scenario s = small(3, 1, 1);
  CoverageEnv env(s);
  EvalMetrics m;
  const EpisodeSetup setup = mission({{0, 0}}, {0.9}, {1, 0});
  env.reset(setup, nullptr);
  play(env, m, {{E}, {E}});  // counts 1,1,1 -> [0,3,0,0,0]
  env.reset(setup, nullptr);
  play(env, m, {{E}, {W}, {E}, {E}});  // counts 2,2,1 -> [0,1,2,0,0]
  const EvalReport r = m.report();
  EXPECT_EQ(r.visit_histogram_mean, (std::vector<double>{0, 2, 1, 0, 0}));
  EXPECT_EQ(r.visit_histogram_std, (std::vector<double>{0, 1, 1, 0, 0}));
  EXPECT_DOUBLE_EQ(r.full_coverage_rate, 1.0);
  // One good UAV and no dynamics: no bad UAV's loss (null), the good one's 0,
  // no mission with a failure (null).
  EXPECT_FALSE(r.mean_condition_loss_bad.has_value());
  ASSERT_TRUE(r.mean_condition_loss_good.has_value());
  EXPECT_EQ(*r.mean_condition_loss_good, 0.0);
  EXPECT_FALSE(r.full_coverage_rate_after_failure.has_value());
  EXPECT_TRUE(nlohmann::json::parse(report_json(r))["mean_condition_loss_bad"].is_null());
}

// The dynamics' metrics (ENV_SPEC.md "Dynamics", "Evaluation adds") on
// three hand-made missions of a 4x1 grid, wind east (E tail, W head).
TEST(EvalMetrics, DynamicsHandComputedThreeMissions) {
  pb::EnvConfig c;
  c.set_width(4);
  c.set_height(1);
  c.set_num_uavs(2);
  c.set_num_obstacles(0);
  c.set_wear_head(5);
  c.set_wear_tail(2);
  c.set_wearout_max(1);
  const Scenario s = Scenario::from_config(c);
  CoverageEnv env(s);
  EvalMetrics m;
  EpisodeSetup setup = mission({{0, 0}, {3, 0}}, {0.8, 0.3}, {1, 0});  // UAV 0 good, UAV 1 bad
  // Mission 1: UAV 1 (bad) flies W into the wind, 0.30 -> 0.25 < 0.30: fails
  // by wear-out; UAV 0 flies E (0.78); every cell visited: COMPLETE.
  setup.thresholds = {0, 0.3};
  env.reset(setup, nullptr);
  play(env, m, {{E, W}});
  ASSERT_EQ(env.end_reason(), EndReason::Complete);
  ASSERT_EQ(env.failure(1), FailureCause::Wearout);
  // Mission 2: the same without thresholds: nobody fails.
  setup.thresholds = {};
  env.reset(setup, nullptr);
  play(env, m, {{E, W}});
  ASSERT_EQ(env.end_reason(), EndReason::Complete);
  // Mission 3: UAV 0 fails suddenly in step 1, UAV 1 crashes E off the grid:
  // ALL_CRASHED, no UAV available.
  setup.sudden_failure = SuddenFailure{0, 1};
  env.reset(setup, nullptr);
  play(env, m, {{E, E}});
  ASSERT_EQ(env.end_reason(), EndReason::AllCrashed);

  const EvalReport r = m.report();
  EXPECT_DOUBLE_EQ(r.availability, (0.5 + 1 + 0) / 3);
  EXPECT_DOUBLE_EQ(r.failure_rate, 2.0 / 3);
  EXPECT_DOUBLE_EQ(r.wearout_rate, 1.0 / 3);
  ASSERT_TRUE(r.full_coverage_rate_after_failure.has_value());
  EXPECT_DOUBLE_EQ(*r.full_coverage_rate_after_failure, 0.5);  // mission 1 of missions 1 and 3
  // Bad UAV 1: lost 0.05, 0.05, 0 (crashed without moving). Good UAV 0: 0.02 thrice.
  ASSERT_TRUE(r.mean_condition_loss_bad.has_value());
  ASSERT_TRUE(r.mean_condition_loss_good.has_value());
  EXPECT_NEAR(*r.mean_condition_loss_bad, 0.1 / 3, 1e-12);
  EXPECT_NEAR(*r.mean_condition_loss_good, 0.02, 1e-12);
  const auto j = nlohmann::json::parse(report_json(r));
  EXPECT_DOUBLE_EQ(j["failure_rate"].get<double>(), 2.0 / 3);
  EXPECT_DOUBLE_EQ(j["full_coverage_rate_after_failure"].get<double>(), 0.5);
  const std::string table = report_table(r);
  for (const char* key :
       {"availability", "failure_rate", "wearout_rate", "full_coverage_rate_after_failure",
        "mean_condition_loss_bad", "mean_condition_loss_good"}) {
    EXPECT_NE(table.find(key), std::string::npos) << key;
  }
}

// The Wilson intervals against hand-computed ones: 3 of 100 is 0.010254 to
// 0.084521, 100 of 100 is 0.963 to 1, 0 of 10 is 0 to 0.2775.
TEST(EvalMetrics, RatesCarryTheirWilsonInterval) {
  auto c = wilson_ci95(3, 100);
  EXPECT_NEAR(c[0], 0.010254, 1e-6);
  EXPECT_NEAR(c[1], 0.084521, 1e-6);
  c = wilson_ci95(100, 100);
  EXPECT_NEAR(c[0], 0.963005, 1e-6);
  EXPECT_NEAR(c[1], 1.0, 1e-12);
  c = wilson_ci95(0, 10);
  EXPECT_NEAR(c[0], 0.0, 1e-12);
  EXPECT_NEAR(c[1], 0.277540, 1e-6);
  EXPECT_EQ(wilson_ci95(0, 0), (std::array<double, 2>{0.0, 0.0}));
  // In the report: the interval of the missions evaluated.
  BaselinePolicy policy(BaselinePolicy::Variant::Wind);
  EvalMetrics m;
  run_episodes(Scenario::paper(), policy, 20, 1, {&m});
  const EvalReport r = m.report();
  const auto expected = wilson_ci95(static_cast<int>(std::lround(r.full_coverage_rate * 20)), 20);
  EXPECT_EQ(r.full_coverage_ci95, expected);
  EXPECT_LT(r.full_coverage_ci95[0], r.full_coverage_rate);
  const auto j = nlohmann::json::parse(report_json(r));
  EXPECT_DOUBLE_EQ(j["full_coverage_rate_ci95"][0].get<double>(), expected[0]);
  EXPECT_DOUBLE_EQ(j["crash_rate_ci95"][1].get<double>(), r.crash_ci95[1]);
  EXPECT_NE(report_table(r).find("full_coverage_rate                1.0000 (95%: 0.839 to 1.000)"),
            std::string::npos)
      << report_table(r);
}

TEST(EvalMetrics, ReportJsonHasExactlyTheIssueKeys) {
  BaselinePolicy policy(BaselinePolicy::Variant::Wind);
  EvalMetrics m;
  run_episodes(Scenario::paper(), policy, 20, 1, {&m});
  const auto j = nlohmann::json::parse(report_json(m.report()));
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  const std::vector<std::string> expected = {"availability",
                                             "crash_rate",
                                             "crash_rate_ci95",
                                             "crashed_uavs",
                                             "failure_rate",
                                             "full_coverage_rate",
                                             "full_coverage_rate_after_failure",
                                             "full_coverage_rate_ci95",
                                             "inefficient_rate",
                                             "mean_condition_loss_bad",
                                             "mean_condition_loss_good",
                                             "mean_energy_cost_bad",
                                             "mean_energy_cost_good",
                                             "mean_return",
                                             "mean_steps_complete",
                                             "missions",
                                             "visit_histogram_mean",
                                             "visit_histogram_std",
                                             "wearout_rate",
                                             "wind_load"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["missions"], 20);
  EXPECT_EQ(j["full_coverage_rate"], 1.0);
  EXPECT_EQ(j["crash_rate"], 0.0);
  // Static missions: the dynamics' metrics are present, zero or null.
  EXPECT_EQ(j["availability"], 1.0);
  EXPECT_EQ(j["failure_rate"], 0.0);
  EXPECT_EQ(j["wearout_rate"], 0.0);
  EXPECT_TRUE(j["full_coverage_rate_after_failure"].is_null());
  EXPECT_EQ(j["mean_condition_loss_bad"], 0.0);
  EXPECT_EQ(j["mean_condition_loss_good"], 0.0);
  for (const char* group : {"bad", "good"}) {
    double sum = 0;
    for (const char* load : {"HEAD", "CROSS", "TAIL"})
      sum += j["wind_load"][group][load].get<double>();
    EXPECT_NEAR(sum, 1.0, 1e-12) << group;
  }
  // Wind-aware baseline: bad UAVs fly mostly crosswind.
  EXPECT_GT(j["wind_load"]["bad"]["CROSS"].get<double>(), 0.6);
  const std::string table = report_table(m.report());
  EXPECT_NE(table.find("full_coverage_rate"), std::string::npos);
}

}  // namespace
}  // namespace swarmrl::env
