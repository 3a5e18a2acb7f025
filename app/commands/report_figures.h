// The figures of `swarmrl report` (gnuplot PNGs in RUN/figures/): the paper's
// (learning curve: Fig. 3; cell visits: Fig. 4; wind load: Fig. 5) and, on a
// run with dynamics on (docs/environment.md "Dynamics"), condition over the
// mission and the availability and failure rates of every policy.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/render/episode_render.h"
#include "app/text_file.h"
#include "env/eval_metrics.h"

namespace swarmrl::cli {

struct Evaluated {
  std::string name;  // policy, policy-greedy, baseline, baseline-wind, baseline-replan
  std::string spec;  // --policy spec
  env::EvalReport report;
  std::string log_path;
  bool greedy = false;  // a checkpoint policy takes its most probable action
};

void figure_learning_curve(const std::filesystem::path& run, const std::filesystem::path& figures,
                           const std::vector<Evaluated>& evals);
void figure_visit_histogram(const std::filesystem::path& figures,
                            const std::vector<Evaluated>& evals, int missions);
void figure_wind_load(const std::filesystem::path& figures, const std::vector<Evaluated>& evals);

// Condition of the UAVs that started bad (or good) after each step 0..steps:
// mean and 10 % / 90 % quantiles (nearest rank) over those UAVs of all
// missions. A mission that ended (or a UAV that crashed or failed) keeps its
// last condition, so the last value is the start mean minus the mean
// condition loss. `uavs` 0: no such UAV (all values NaN).
struct ConditionBand {
  int uavs = 0;
  std::vector<double> mean, p10, p90;
};
ConditionBand condition_band(const std::vector<EpisodeTrace>& missions, bool good, int steps);

// condition_over_mission.png: bad and good UAVs side by side, one mean line
// and 10-90 % band per policy; `missions[i]` are evals[i]'s logged missions.
void figure_condition_over_mission(const std::filesystem::path& figures,
                                   const std::vector<Evaluated>& evals,
                                   const std::vector<std::vector<EpisodeTrace>>& missions);
// failure_rates.png: availability, failure_rate, wearout_rate and
// full_coverage_rate_after_failure, one bar per policy.
void figure_failure_rates(const std::filesystem::path& figures,
                          const std::vector<Evaluated>& evals);

// The mission to draw for the dynamics: the first with a failure and a wind
// shift, else the first with a failure, else with a wind shift; nullptr if none.
const EpisodeTrace* dynamic_mission(const std::vector<EpisodeTrace>& missions);

}  // namespace swarmrl::cli
