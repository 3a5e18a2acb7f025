// The evaluation metrics of docs/environment.md ("Evaluation metrics", paper section
// 2.3), accumulated from the same episodes a rollout logs.
//
// Definitions where the spec leaves a choice:
// - a move is a step of a UAV that survives it (crashed UAVs do not move);
// - wind load: env/wind_load.h's rule (the one the training metrics use);
// - visit_histogram_std is the population standard deviation (divide by N);
// - crash_rate: share of missions in which at least one UAV crashed;
// - *_ci95: Wilson score interval (95%) of a rate over the missions, so
//   that a figure of 100 missions says how far it can be trusted (3 of 100
//   is 0.010 to 0.085);
// - crashed_uavs: crashed UAVs of all missions, counted by the part of step
//   rule 2 that crashed them (CrashRule; a UAV fitting c and d counts under c);
// - mean_steps_complete, mean_energy_cost_*: null (nullopt) without any
//   COMPLETE mission / move of that group;
// - good/bad of a move and the energy cost and load class of a move are
//   those of the step's start (its usage reward's test and the wind it flew);
// Dynamics (ENV_SPEC.md "Dynamics", "Evaluation adds"):
// - a failure is a wear-out, sudden or external failure, not a crash;
// - availability: mean over missions of the share of UAVs still active at
//   the end (neither crashed nor failed);
// - mean_condition_loss_bad/good: mean over all UAVs of all missions that
//   started bad/good of start condition - end condition; null without any.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "env/rollout.h"
#include "env/wind_load.h"

namespace swarmrl::env {

struct EvalReport {
  int missions = 0;
  double full_coverage_rate = 0;
  std::array<double, 2> full_coverage_ci95{};                     // low, high
  std::vector<double> visit_histogram_mean, visit_histogram_std;  // v = 0..max_visits+1
  std::array<double, 3> wind_load_bad{}, wind_load_good{};  // HEAD, CROSS, TAIL; sum 1 (or all 0)
  std::optional<double> mean_steps_complete;
  double crash_rate = 0;
  std::array<double, 2> crash_ci95{};
  std::array<int, kCrashRules> crashed_uavs{};  // by CrashRule, OutsideGrid first
  double inefficient_rate = 0;
  std::optional<double> mean_energy_cost_good, mean_energy_cost_bad;
  double mean_return = 0;
  // Dynamics; zero (loss) or null (after-failure rate) on static missions.
  double availability = 0;
  double failure_rate = 0;
  double wearout_rate = 0;
  std::optional<double> full_coverage_rate_after_failure;  // null: no mission had a failure
  std::optional<double> mean_condition_loss_bad, mean_condition_loss_good;  // null: no such UAV
};

class EvalMetrics final : public EpisodeSink {
 public:
  void on_step(const CoverageEnv& env, const StepResult& result, const float* obs) override;
  void on_end(const CoverageEnv& env, int episode) override;

  EvalReport report() const;

 private:
  int missions_ = 0, complete_ = 0, inefficient_ = 0, crashed_missions_ = 0;
  long long complete_steps_ = 0;
  double return_sum_ = 0;
  bool crashed_this_mission_ = false;
  std::array<int, kCrashRules> crashed_uavs_{};
  std::vector<std::vector<int>> histograms_;
  WindLoadCounts wind_load_;
  double energy_good_ = 0, energy_bad_ = 0;
  long long moves_good_ = 0, moves_bad_ = 0;
  double available_sum_ = 0;
  int failed_missions_ = 0, wearout_missions_ = 0, complete_after_failure_ = 0;
  double loss_bad_ = 0, loss_good_ = 0;
  long long uavs_bad_ = 0, uavs_good_ = 0;
};

// Wilson score interval at 95% (z = 1.96) of `successes` out of `trials`
// ({0, 0} without trials).
std::array<double, 2> wilson_ci95(int successes, int trials);

// report.json: keys missions, full_coverage_rate, full_coverage_rate_ci95
// [low, high], crash_rate_ci95, visit_histogram_mean,
// visit_histogram_std, wind_load {bad, good: {HEAD, CROSS, TAIL}},
// mean_steps_complete, crash_rate, crashed_uavs {outside_grid, obstacle,
// same_target, swap}, inefficient_rate, mean_energy_cost_good,
// mean_energy_cost_bad, mean_return, availability, failure_rate, wearout_rate,
// full_coverage_rate_after_failure, mean_condition_loss_bad,
// mean_condition_loss_good.
std::string report_json(const EvalReport& report);
// A readable table of the same numbers.
std::string report_table(const EvalReport& report);

}  // namespace swarmrl::env
