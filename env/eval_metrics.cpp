#include "env/eval_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace swarmrl::env {
namespace {

// EvalReport::crashed_uavs[k] counts the rule k + 1 (None has no slot).
int crash_slot(CrashRule rule) { return static_cast<int>(rule) - 1; }
const char* crash_slot_name(int k) { return crash_rule_name(static_cast<CrashRule>(k + 1)); }

}  // namespace

void EvalMetrics::on_step(const CoverageEnv& env, const StepResult& /*result*/,
                          const float* /*obs*/) {
  wind_load_.add_step(env);
  for (int i = 0; i < env.num_uavs(); ++i) {
    if (env.crashed_last_step(i)) {
      crashed_this_mission_ = true;
      ++crashed_uavs_[crash_slot(env.crash_rule_last_step(i))];
    }
    if (!env.acted_last_step(i) || env.crashed_last_step(i)) continue;  // no move
    const bool good = env.good_at_step_start(i);
    (good ? energy_good_ : energy_bad_) += env.move_energy_cost(i);
    (good ? moves_good_ : moves_bad_) += 1;
  }
}

void EvalMetrics::on_end(const CoverageEnv& env, int /*episode*/) {
  ++missions_;
  const EndReason r = env.end_reason();
  if (r == EndReason::Complete) {
    ++complete_;
    complete_steps_ += env.steps();
  }
  inefficient_ += r == EndReason::Inefficient;
  crashed_missions_ += crashed_this_mission_;
  crashed_this_mission_ = false;
  return_sum_ += env.episode_return();
  histograms_.push_back(env.visit_histogram());

  // Dynamics.
  const int n = env.num_uavs();
  int available = 0;
  bool failed = false, wore_out = false;
  for (int i = 0; i < n; ++i) {
    available += env.active(i);
    failed |= env.failed(i);
    wore_out |= env.failure(i) == FailureCause::Wearout;
    const double loss = env.start_condition(i) - env.condition(i);
    if (env.start_condition(i) >= env.scenario().good_condition) {
      loss_good_ += loss;
      ++uavs_good_;
    } else {
      loss_bad_ += loss;
      ++uavs_bad_;
    }
  }
  available_sum_ += static_cast<double>(available) / n;
  failed_missions_ += failed;
  wearout_missions_ += wore_out;
  complete_after_failure_ += failed && r == EndReason::Complete;
}

std::array<double, 2> wilson_ci95(int successes, int trials) {
  if (trials <= 0) return {0.0, 0.0};
  constexpr double z = 1.96;
  const double n = trials, p = successes / n, z2n = z * z / n;
  const double center = (p + z2n / 2) / (1 + z2n);
  const double half = z / (1 + z2n) * std::sqrt(p * (1 - p) / n + z2n / (4 * n));
  return {std::max(0.0, center - half), std::min(1.0, center + half)};
}

EvalReport EvalMetrics::report() const {
  EvalReport rep;
  rep.missions = missions_;
  if (missions_ == 0) return rep;
  const double m = missions_;
  rep.full_coverage_rate = complete_ / m;
  rep.inefficient_rate = inefficient_ / m;
  rep.crash_rate = crashed_missions_ / m;
  rep.full_coverage_ci95 = wilson_ci95(complete_, missions_);
  rep.crash_ci95 = wilson_ci95(crashed_missions_, missions_);
  rep.crashed_uavs = crashed_uavs_;
  rep.mean_return = return_sum_ / m;
  if (complete_ > 0) rep.mean_steps_complete = static_cast<double>(complete_steps_) / complete_;
  const std::size_t bins = histograms_.front().size();
  rep.visit_histogram_mean.assign(bins, 0);
  rep.visit_histogram_std.assign(bins, 0);
  for (const auto& h : histograms_) {
    for (std::size_t v = 0; v < bins; ++v) rep.visit_histogram_mean[v] += h[v] / m;
  }
  for (const auto& h : histograms_) {
    for (std::size_t v = 0; v < bins; ++v) {
      const double d = h[v] - rep.visit_histogram_mean[v];
      rep.visit_histogram_std[v] += d * d / m;
    }
  }
  for (auto& s : rep.visit_histogram_std) s = std::sqrt(s);
  const auto normalise = [](const std::array<long long, 3>& counts) {
    const double total = static_cast<double>(counts[0] + counts[1] + counts[2]);
    std::array<double, 3> shares{};
    if (total > 0) {
      for (int k = 0; k < 3; ++k) shares[k] = counts[k] / total;
    }
    return shares;
  };
  rep.wind_load_bad = normalise(wind_load_.bad);
  rep.wind_load_good = normalise(wind_load_.good);
  if (moves_good_ > 0) rep.mean_energy_cost_good = energy_good_ / moves_good_;
  if (moves_bad_ > 0) rep.mean_energy_cost_bad = energy_bad_ / moves_bad_;
  rep.availability = available_sum_ / m;
  rep.failure_rate = failed_missions_ / m;
  rep.wearout_rate = wearout_missions_ / m;
  if (failed_missions_ > 0) {
    rep.full_coverage_rate_after_failure =
        static_cast<double>(complete_after_failure_) / failed_missions_;
  }
  if (uavs_bad_ > 0) rep.mean_condition_loss_bad = loss_bad_ / static_cast<double>(uavs_bad_);
  if (uavs_good_ > 0) rep.mean_condition_loss_good = loss_good_ / static_cast<double>(uavs_good_);
  return rep;
}

std::string report_json(const EvalReport& r) {
  using Json = nlohmann::ordered_json;
  const auto optional = [](const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); };
  const auto load = [](const std::array<double, 3>& shares) {
    Json j = Json::object();
    j["HEAD"] = shares[0];
    j["CROSS"] = shares[1];
    j["TAIL"] = shares[2];
    return j;
  };
  Json j = Json::object();
  j["missions"] = r.missions;
  j["full_coverage_rate"] = r.full_coverage_rate;
  j["full_coverage_rate_ci95"] = r.full_coverage_ci95;
  j["visit_histogram_mean"] = r.visit_histogram_mean;
  j["visit_histogram_std"] = r.visit_histogram_std;
  j["wind_load"] = Json{{"bad", load(r.wind_load_bad)}, {"good", load(r.wind_load_good)}};
  j["mean_steps_complete"] = optional(r.mean_steps_complete);
  j["crash_rate"] = r.crash_rate;
  j["crash_rate_ci95"] = r.crash_ci95;
  Json crashed = Json::object();
  for (int k = 0; k < kCrashRules; ++k) crashed[crash_slot_name(k)] = r.crashed_uavs[k];
  j["crashed_uavs"] = crashed;
  j["inefficient_rate"] = r.inefficient_rate;
  j["mean_energy_cost_good"] = optional(r.mean_energy_cost_good);
  j["mean_energy_cost_bad"] = optional(r.mean_energy_cost_bad);
  j["mean_return"] = r.mean_return;
  j["availability"] = r.availability;
  j["failure_rate"] = r.failure_rate;
  j["wearout_rate"] = r.wearout_rate;
  j["full_coverage_rate_after_failure"] = optional(r.full_coverage_rate_after_failure);
  j["mean_condition_loss_bad"] = optional(r.mean_condition_loss_bad);
  j["mean_condition_loss_good"] = optional(r.mean_condition_loss_good);
  return j.dump(2) + "\n";
}

std::string report_table(const EvalReport& r) {
  std::string out;
  char line[256];
  const auto row = [&](const char* name, const std::string& value) {
    std::snprintf(line, sizeof line, "%-33s %s\n", name, value.c_str());
    out += line;
  };
  const auto num = [](double v, const char* fmt = "%.4f") {
    char b[64];
    std::snprintf(b, sizeof b, fmt, v);
    return std::string(b);
  };
  const auto opt = [&](const std::optional<double>& v) { return v ? num(*v) : std::string("n/a"); };
  row("missions", std::to_string(r.missions));
  const auto ci = [&](const std::array<double, 2>& c) {
    return " (95%: " + num(c[0], "%.3f") + " to " + num(c[1], "%.3f") + ")";
  };
  row("full_coverage_rate", num(r.full_coverage_rate) + ci(r.full_coverage_ci95));
  row("mean_steps_complete", r.mean_steps_complete ? num(*r.mean_steps_complete, "%.2f") : "n/a");
  row("crash_rate", num(r.crash_rate) + ci(r.crash_ci95));
  for (int k = 0; k < kCrashRules; ++k) {
    const std::string name = std::string("crashed_uavs ") + crash_slot_name(k);
    row(name.c_str(), std::to_string(r.crashed_uavs[k]));
  }
  row("inefficient_rate", num(r.inefficient_rate));
  row("mean_return", num(r.mean_return, "%.2f"));
  row("mean_energy_cost_good", opt(r.mean_energy_cost_good));
  row("mean_energy_cost_bad", opt(r.mean_energy_cost_bad));
  row("availability", num(r.availability));
  row("failure_rate", num(r.failure_rate));
  row("wearout_rate", num(r.wearout_rate));
  row("full_coverage_rate_after_failure", opt(r.full_coverage_rate_after_failure));
  row("mean_condition_loss_bad", opt(r.mean_condition_loss_bad));
  row("mean_condition_loss_good", opt(r.mean_condition_loss_good));
  out += "\nwind load (share of moves)   HEAD    CROSS   TAIL\n";
  std::snprintf(line, sizeof line, "  bad UAVs                  %6.3f  %6.3f  %6.3f\n",
                r.wind_load_bad[0], r.wind_load_bad[1], r.wind_load_bad[2]);
  out += line;
  std::snprintf(line, sizeof line, "  good UAVs                 %6.3f  %6.3f  %6.3f\n",
                r.wind_load_good[0], r.wind_load_good[1], r.wind_load_good[2]);
  out += line;
  out += "\ncell visits   mean      std\n";
  for (std::size_t v = 0; v < r.visit_histogram_mean.size(); ++v) {
    std::snprintf(line, sizeof line, "  %-10s %7.2f  %7.2f\n", std::to_string(v).c_str(),
                  r.visit_histogram_mean[v], r.visit_histogram_std[v]);
    out += line;
  }
  return out;
}

}  // namespace swarmrl::env
