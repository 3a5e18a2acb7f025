#include "env/episode_log.h"

namespace swarmrl::env {
void write_scenario(JsonWriter& j, const Scenario& s) {
  j.key("scenario").begin_object();
  j.field("width", s.width).field("height", s.height).field("num_uavs", s.num_uavs);
  j.field("num_obstacles", s.num_obstacles).field("max_visits", s.max_visits);
  j.field("condition_min", s.condition_min).field("condition_max", s.condition_max);
  j.field("good_condition", s.good_condition).field("wind", wind_mode_name(s.wind));
  j.field("max_steps", s.max_steps);
  j.field("r_new", s.r_new).field("r_revisit", s.r_revisit).field("r_coop", s.r_coop);
  j.field("r_usage_good_aligned", s.r_usage_good_aligned);
  j.field("r_usage_good_cross", s.r_usage_good_cross);
  j.field("r_usage_bad_aligned", s.r_usage_bad_aligned);
  j.field("r_usage_bad_cross", s.r_usage_bad_cross);
  j.field("r_fail_base", s.r_fail_base).field("r_complete", s.r_complete);
  j.field("wear_head", s.wear_head)
      .field("wear_cross", s.wear_cross)
      .field("wear_tail", s.wear_tail);
  j.field("wearout_max", s.wearout_max / 100.0).field("r_wearout", s.r_wearout);
  j.field("sudden_failure_prob", s.sudden_failure_prob);
  j.field("sudden_failure_last_step", s.sudden_failure_last_step);
  j.field("wind_shift_prob", s.wind_shift_prob)
      .field("wind_shift_last_step", s.wind_shift_last_step);
  j.field("observation", observation_kind_name(s.observation));
  j.field("view_radius", s.view_radius)
      .field("coarse_blocks", s.coarse_blocks)
      .field("neighbours", s.neighbours);
  j.end_object();
}

namespace {

void write_xy(JsonWriter& j, std::pair<int, int> p) {
  j.begin_array().value(p.first).value(p.second).end_array();
}

}  // namespace

void EpisodeLogWriter::flush_line() {
  out_ << json_.str() << '\n';
  json_.clear();
}

void EpisodeLogWriter::write_obs(const CoverageEnv& env, const float* obs) {
  json_.key("obs").begin_array();
  for (int i = 0; i < env.num_uavs(); ++i) {
    json_.begin_array();
    for (int k = 0; k < env.obs_size(); ++k) json_.value(obs[i * env.obs_size() + k]);
    json_.end_array();
  }
  json_.end_array();
}

void EpisodeLogWriter::on_begin(const CoverageEnv& env, int episode, const float* obs) {
  const Scenario& s = env.scenario();
  JsonWriter& j = json_;
  j.begin_object().field("type", "episode").field("episode", episode).field("seed", env.seed());
  write_scenario(j, s);
  j.key("obstacles").begin_array();
  for (int c = 0; c < s.num_cells(); ++c) {
    if (env.obstacle(c)) write_xy(j, {c % s.width, c / s.width});
  }
  j.end_array();
  j.key("starts").begin_array();
  for (int i = 0; i < s.num_uavs; ++i) write_xy(j, env.start(i));
  j.end_array();
  j.key("conditions").begin_array();
  for (int i = 0; i < s.num_uavs; ++i) j.value(env.condition(i));
  j.end_array();
  j.key("wind").begin_array().value(env.wind()[0]).value(env.wind()[1]).end_array();
  // Dynamics (always present; empty or 0 when off). Thresholds in the unit of
  // conditions (hundredths / 100).
  j.key("thresholds").begin_array();
  for (int i = 0; i < s.num_uavs; ++i) j.value(env.threshold(i));
  j.end_array();
  j.key("sudden_failure").begin_array();
  if (const auto& f = env.sudden_failure()) j.value(f->uav).value(f->step);
  j.end_array();
  j.key("wind_shift").begin_array();
  if (const auto& w = env.wind_shift()) j.value(w->step).value(w->wind[0]).value(w->wind[1]);
  j.end_array();
  if (log_obs_) write_obs(env, obs);
  j.end_object();
  flush_line();
}

void EpisodeLogWriter::on_step(const CoverageEnv& env, const StepResult& result, const float* obs) {
  const int n = env.num_uavs();
  JsonWriter& j = json_;
  j.begin_object().field("type", "step").field("t", env.steps());
  j.key("actions").begin_array();
  for (int i = 0; i < n; ++i) j.value(env.last_action(i));
  j.end_array();
  j.key("positions").begin_array();
  for (int i = 0; i < n; ++i) write_xy(j, env.position(i));
  j.end_array();
  j.key("active").begin_array();
  for (int i = 0; i < n; ++i) j.value(env.active(i));
  j.end_array();
  j.key("rewards").begin_array();
  for (int i = 0; i < n; ++i) j.value(env.last_reward(i));
  j.end_array();
  j.key("crashed").begin_array();
  for (int i = 0; i < n; ++i) j.value(env.crashed_last_step(i));
  j.end_array();
  j.key("conditions").begin_array();  // after the step's wear
  for (int i = 0; i < n; ++i) j.value(env.condition(i));
  j.end_array();
  j.key("failed").begin_array();
  for (int i = 0; i < n; ++i) j.value(env.failed_last_step(i));
  j.end_array();
  j.field("terminated", result.terminated).field("truncated", result.truncated);
  j.field("reason", end_reason_name(result.reason));
  if (log_obs_) write_obs(env, obs);
  j.end_object();
  flush_line();
}

void EpisodeLogWriter::on_end(const CoverageEnv& env, int /*episode*/) {
  JsonWriter& j = json_;
  j.begin_object().field("type", "end").field("reason", end_reason_name(env.end_reason()));
  j.field("steps", env.steps())
      .field("return", env.episode_return())
      .field("coverage", env.coverage());
  j.key("visit_histogram").begin_array();
  for (int v : env.visit_histogram()) j.value(v);
  j.end_array();
  j.key("failed").begin_array();  // at some point in the mission
  for (int i = 0; i < env.num_uavs(); ++i) j.value(env.failed(i));
  j.end_array();
  j.end_object();
  flush_line();
}

}  // namespace swarmrl::env
