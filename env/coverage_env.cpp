#include "env/coverage_env.h"

#include "env/obs_layout.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

namespace swarmrl::env {

// Names as the episode log and the reports spell them, in enum order.
const char* end_reason_name(EndReason reason) {
  static constexpr const char* kNames[] = {"NONE", "COMPLETE", "INEFFICIENT", "ALL_CRASHED",
                                           "MAX_STEPS"};
  return kNames[static_cast<int>(reason)];
}

const char* load_class_name(LoadClass load) {
  static constexpr const char* kNames[] = {"HEAD", "CROSS", "TAIL"};
  return kNames[static_cast<int>(load)];
}

const char* crash_rule_name(CrashRule rule) {
  static constexpr const char* kNames[] = {"none", "outside_grid", "obstacle", "same_target",
                                           "swap"};
  return kNames[static_cast<int>(rule)];
}

CoverageEnv::CoverageEnv(const Scenario& scenario)
    : scenario_(scenario),
      cells_(scenario.width * scenario.height),
      obs_size_(scenario.obs_size()),
      sampler_(scenario.width, scenario.height, scenario.num_uavs, scenario.num_obstacles),
      obstacle_(cells_),
      count_(cells_),
      base_map_(cells_),
      unvisited_x_(cells_),
      unvisited_y_(cells_),
      unvisited_cell_(cells_),
      unvisited_slot_(cells_),
      all_x_(cells_),
      all_y_(cells_),
      all_cells_(cells_),
      x_(scenario.num_uavs),
      y_(scenario.num_uavs),
      start_(scenario.num_uavs),
      active_(scenario.num_uavs),
      condition_h_(scenario.num_uavs),
      start_condition_h_(scenario.num_uavs),
      step_start_condition_h_(scenario.num_uavs),
      condition_f_(scenario.num_uavs),
      history_(scenario.num_uavs),
      threshold_h_(scenario.num_uavs),
      failure_(scenario.num_uavs, FailureCause::None),
      external_pending_(scenario.num_uavs),
      acted_(scenario.num_uavs),
      failed_(scenario.num_uavs),
      crash_rule_(scenario.num_uavs, CrashRule::None),
      move_energy_cost_(scenario.num_uavs),
      move_load_class_(scenario.num_uavs, LoadClass::Tail),
      last_action_(scenario.num_uavs, -1),
      reward_(scenario.num_uavs),
      uav_return_(scenario.num_uavs),
      tx_(scenario.num_uavs),
      ty_(scenario.num_uavs),
      candidate_(scenario.num_uavs),
      cell_owner_(cells_, -1),
      flying_(scenario.num_uavs),
      touched_(scenario.num_uavs),
      changed_(scenario.num_uavs),
      layout_(ObsLayout::of(scenario)),
      occupants_(cells_),
      field_pad_(scenario.observation == ObservationKind::Local ? scenario.view_radius : 0),
      field_stride_(scenario.width + 2 * field_pad_),
      field_map_(static_cast<std::size_t>(scenario.height + 2 * field_pad_) * field_stride_, 1.0f),
      placed_cell_(scenario.num_uavs, -1),
      placed_field_(scenario.num_uavs, 0),
      swarm_x_(scenario.num_uavs),
      swarm_y_(scenario.num_uavs),
      swarm_id_(scenario.num_uavs),
      neighbour_keys_(scenario.num_uavs) {
  for (auto& h : history_) h.fill(-1);
  if (scenario.observation == ObservationKind::Local) {
    const int g = scenario.coarse_blocks;
    block_of_.resize(cells_);
    block_free_.resize(static_cast<std::size_t>(g) * g);
    block_unvisited_.resize(block_free_.size());
    coverage_map_.resize(block_free_.size());
    for (int c = 0; c < cells_; ++c) {
      const int bx = (c % scenario.width) * g / scenario.width;
      const int by = (c / scenario.width) * g / scenario.height;
      block_of_[c] = by * g + bx;
    }
  }
  others_share_.resize(scenario.num_uavs);
  for (int a = 0; a < scenario.num_uavs; ++a) {
    others_share_[a] = scenario.num_uavs > 1
                           ? static_cast<float>(static_cast<double>(a) / (scenario.num_uavs - 1))
                           : 0.0f;
  }
  for (int c = 0; c < cells_; ++c) {
    all_x_[c] = c % scenario_.width;
    all_y_[c] = c / scenario_.width;
    all_cells_[c] = c;
  }
  const int mv = scenario_.max_visits;
  map_value_.resize(mv + 1);
  for (int c = 0; c <= mv; ++c) map_value_[c] = static_cast<float>(static_cast<double>(c) / mv);
  const int w = scenario_.width, h = scenario_.height;
  const double dx = layout_.x_divisor(), dy = layout_.y_divisor();
  pos_x_.resize(w);
  pos_y_.resize(h);
  for (int x = 0; x < w; ++x) pos_x_[x] = static_cast<float>(x / dx);
  for (int y = 0; y < h; ++y) pos_y_[y] = static_cast<float>(y / dy);
  off_x_.resize(2 * w - 1);
  off_y_.resize(2 * h - 1);
  for (int d = -(w - 1); d <= w - 1; ++d) off_x_[d + w - 1] = static_cast<float>(d / dx);
  for (int d = -(h - 1); d <= h - 1; ++d) off_y_[d + h - 1] = static_cast<float>(d / dy);
}

void CoverageEnv::reset(std::uint64_t seed, float* obs) {
  const Scenario& s = scenario_;
  seed_ = seed;
  rng_.reseed(seed);

  // 1-2. Obstacles and start cells.
  if (!sampler_.draw(rng_, kResetAttemptFactor * layout_probe_attempts(cells_))) {
    throw std::runtime_error("CoverageEnv::reset: no valid layout found for seed " +
                             std::to_string(seed) + " (env.num_obstacles too high?)");
  }
  std::copy(sampler_.obstacle().begin(), sampler_.obstacle().end(), obstacle_.begin());
  for (int i = 0; i < s.num_uavs; ++i) start_[i] = sampler_.start()[i];

  // 3. Conditions, uniform in [condition_min, condition_max], 2 decimals
  // (kept in whole hundredths).
  for (int i = 0; i < s.num_uavs; ++i) {
    const double c = rng_.uniform(s.condition_min, s.condition_max);
    condition_h_[i] = static_cast<int>(std::round(c * 100.0));
  }

  // 4. Wind.
  set_wind(draw_wind());
  // 7. Dynamics: after draws 1-4, so a static config draws what it always did.
  draw_dynamics();
  begin_episode(obs);
}

// Reset rule 4 (and the wind shift's new wind): a unit vector where the air
// moves to, drawn as the `wind` parameter says.
std::array<double, 2> CoverageEnv::draw_wind() {
  if (scenario_.wind == WindMode::Cardinal) {
    const auto k = rng_.uniform_int(4);
    return {static_cast<double>(kActionDx[k]), static_cast<double>(kActionDy[k])};
  }
  const double angle = 2.0 * std::numbers::pi * rng_.uniform01();
  return {std::cos(angle), std::sin(angle)};
}

// Reset rule 7 (ENV_SPEC.md "Dynamics"), draws only for the parts that are
// on, in this order: wear-out thresholds (UAV 0 first), the sudden failure
// (does it happen, which UAV, which step), the wind shift (does it happen,
// which step, the new wind, redrawn until it differs from the first).
void CoverageEnv::draw_dynamics() {
  const Scenario& s = scenario_;
  std::fill(threshold_h_.begin(), threshold_h_.end(), 0);
  if (s.wearout_on()) {
    for (int i = 0; i < s.num_uavs; ++i) {
      const int hi = std::min(s.wearout_max, condition_h_[i]);
      threshold_h_[i] = static_cast<int>(rng_.uniform_int(static_cast<std::uint64_t>(hi) + 1));
    }
  }
  sudden_failure_.reset();
  if (s.sudden_failure_on() && rng_.uniform01() < s.sudden_failure_prob) {
    SuddenFailure f;
    f.uav = static_cast<int>(rng_.uniform_int(static_cast<std::uint64_t>(s.num_uavs)));
    f.step = 1 + static_cast<int>(
                     rng_.uniform_int(static_cast<std::uint64_t>(s.sudden_failure_last_step)));
    sudden_failure_ = f;
  }
  wind_shift_.reset();
  if (s.wind_shift_on() && rng_.uniform01() < s.wind_shift_prob) {
    WindShift shift;
    shift.step =
        1 + static_cast<int>(rng_.uniform_int(static_cast<std::uint64_t>(s.wind_shift_last_step)));
    do {
      shift.wind = draw_wind();
    } while (shift.wind == wind_);
    wind_shift_ = shift;
  }
}

void CoverageEnv::reset(const EpisodeSetup& setup, float* obs) {
  const Scenario& s = scenario_;
  const auto bad = [](const std::string& what) {
    throw std::invalid_argument("CoverageEnv::reset(setup): " + what);
  };
  const auto cell_of = [&](std::pair<int, int> p, const char* what) {
    if (p.first < 0 || p.first >= s.width || p.second < 0 || p.second >= s.height) {
      bad(std::string(what) + " (" + std::to_string(p.first) + "," + std::to_string(p.second) +
          ") is outside the grid");
    }
    return p.second * s.width + p.first;
  };
  if (static_cast<int>(setup.obstacles.size()) != s.num_obstacles)
    bad("expected num_obstacles obstacles");
  if (static_cast<int>(setup.starts.size()) != s.num_uavs) bad("expected num_uavs starts");
  if (static_cast<int>(setup.conditions.size()) != s.num_uavs) bad("expected num_uavs conditions");
  if (!setup.thresholds.empty() && static_cast<int>(setup.thresholds.size()) != s.num_uavs) {
    bad("expected num_uavs thresholds (or none)");
  }
  // Conditions and thresholds are whole hundredths from 0 to 1.
  const auto hundredths = [&](double value, const char* what) {
    const double scaled = std::round(value * 100.0);
    if (!(value >= 0 && value <= 1) || std::abs(scaled - value * 100.0) > 1e-6) {
      bad(std::string(what) + " " + std::to_string(value) + " is not whole hundredths from 0 to 1");
    }
    return static_cast<int>(scaled);
  };
  std::fill(obstacle_.begin(), obstacle_.end(), 0);
  for (const auto& p : setup.obstacles) {
    const int c = cell_of(p, "obstacle");
    if (obstacle_[c]) bad("repeated obstacle");
    obstacle_[c] = 1;
  }
  for (int i = 0; i < s.num_uavs; ++i) {
    start_[i] = cell_of(setup.starts[i], "start");
    if (obstacle_[start_[i]]) bad("start on an obstacle");
    for (int j = 0; j < i; ++j) {
      if (start_[j] == start_[i]) bad("two UAVs share a start cell");
    }
    condition_h_[i] = hundredths(setup.conditions[i], "condition");
    threshold_h_[i] = setup.thresholds.empty() ? 0 : hundredths(setup.thresholds[i], "threshold");
  }
  const auto unit = [](const std::array<double, 2>& w) {
    return std::abs(std::hypot(w[0], w[1]) - 1.0) < 1e-6;
  };
  if (!unit(setup.wind)) bad("wind is not a unit vector");
  if (setup.sudden_failure) {
    const SuddenFailure& f = *setup.sudden_failure;
    if (f.uav < 0 || f.uav >= s.num_uavs) bad("sudden failure of a UAV that does not exist");
    if (f.step < 1) bad("sudden failure step must be at least 1");
  }
  if (setup.wind_shift) {
    if (setup.wind_shift->step < 1) bad("wind shift step must be at least 1");
    if (!unit(setup.wind_shift->wind)) bad("wind shift's wind is not a unit vector");
  }
  sudden_failure_ = setup.sudden_failure;
  wind_shift_ = setup.wind_shift;
  seed_ = 0;
  set_wind(setup.wind);
  begin_episode(obs);
}

void CoverageEnv::set_wind(std::array<double, 2> wind) {
  wind_ = wind;
  wind_f_ = {static_cast<float>(wind_[0]), static_cast<float>(wind_[1])};
  for (int a = 0; a < kNumActions; ++a) {
    // cos(angle(w, m)) = w . m for unit vectors.
    const double ec = (1.0 - (wind_[0] * kActionDx[a] + wind_[1] * kActionDy[a])) / 2.0;
    energy_cost_[a] = ec;
    load_class_[a] = ec < 0.25 ? LoadClass::Tail : (ec > 0.75 ? LoadClass::Head : LoadClass::Cross);
  }
}

void CoverageEnv::begin_episode(float* obs) {
  const Scenario& s = scenario_;
  free_cells_ = cells_ - s.num_obstacles;
  // 5. Visit counts: free cells 0, start cells 1. Obstacles are removed from
  // the unvisited list.
  clear_grid();
  for (int c = 0; c < cells_; ++c) {
    if (obstacle_[c]) {
      base_map_[c] = 1.0f;
      remove_unvisited(c);
    }
  }
  count_blocks();
  // 6. UAVs active, histories empty.
  for (int i = 0; i < s.num_uavs; ++i) {
    active_[i] = 1;
    acted_[i] = failed_[i] = external_pending_[i] = 0;
    crash_rule_[i] = CrashRule::None;
    failure_[i] = FailureCause::None;
    last_action_[i] = -1;
    reward_[i] = uav_return_[i] = 0;
    history_[i].fill(-1);
    start_condition_h_[i] = step_start_condition_h_[i] = condition_h_[i];
    condition_f_[i] = static_cast<float>(condition(i));
    x_[i] = start_[i] % s.width;
    y_[i] = start_[i] / s.width;
    visit(start_[i]);
  }
  touch_all();
  rebuild_field_map();
  refresh_swarm(touched_.data(), num_touched_);
  episode_return_ = 0;
  steps_ = 0;
  reason_ = EndReason::None;
  if (obs) write_observations(obs);
}

// The unvisited list starts as every cell (copied from templates).
void CoverageEnv::clear_grid() {
  std::fill(count_.begin(), count_.end(), 0);
  std::fill(base_map_.begin(), base_map_.end(), map_value_[0]);
  std::copy(all_x_.begin(), all_x_.end(), unvisited_x_.begin());
  std::copy(all_y_.begin(), all_y_.end(), unvisited_y_.begin());
  std::copy(all_cells_.begin(), all_cells_.end(), unvisited_cell_.begin());
  std::copy(all_cells_.begin(), all_cells_.end(), unvisited_slot_.begin());
  unvisited_size_ = cells_;
}

void CoverageEnv::field_state(FieldState& out) const {
  const int n = scenario_.num_uavs;
  out.steps = steps_;
  out.visits.resize(cells_);
  for (int c = 0; c < cells_; ++c)
    out.visits[c] = obstacle_[c] ? FieldState::kObstacleCell : count_[c];
  out.x.resize(n);
  out.y.resize(n);
  out.active.resize(n);
  out.conditions.resize(n);
  out.history.resize(static_cast<std::size_t>(n) * kHistoryLength);
  for (int i = 0; i < n; ++i) {
    out.x[i] = x_[i];
    out.y[i] = y_[i];
    out.active[i] = active_[i];
    out.conditions[i] = condition_h_[i];
    for (int k = 0; k < kHistoryLength; ++k) out.history[i * kHistoryLength + k] = history_[i][k];
  }
  out.wind = wind_;
}

void CoverageEnv::restore_field(const FieldState& f) {
  const Scenario& s = scenario_;
  const int n = s.num_uavs;
  const auto bad = [](const std::string& what) {
    throw std::invalid_argument("CoverageEnv::restore_field: " + what);
  };
  const auto sized = [&](std::size_t size, std::size_t expected, const char* what) {
    if (size != expected) {
      bad(std::string(what) + " has " + std::to_string(size) + " entries, expected " +
          std::to_string(expected));
    }
  };
  sized(f.visits.size(), cells_, "visits");
  sized(f.x.size(), n, "x");
  sized(f.y.size(), n, "y");
  sized(f.active.size(), n, "active");
  sized(f.conditions.size(), n, "conditions");
  sized(f.history.size(), static_cast<std::size_t>(n) * kHistoryLength, "history");
  if (f.steps < 0) bad("negative step count");
  if (std::abs(std::hypot(f.wind[0], f.wind[1]) - 1.0) > 1e-6) bad("wind is not a unit vector");
  clear_grid();
  int obstacles = 0;
  for (int c = 0; c < cells_; ++c) {
    const std::int32_t v = f.visits[c];
    if (v < FieldState::kObstacleCell)
      bad("visit count " + std::to_string(v) + " of cell " + std::to_string(c));
    obstacle_[c] = v == FieldState::kObstacleCell;
    count_[c] = std::max(v, 0);
    if (obstacle_[c]) {
      ++obstacles;
      base_map_[c] = 1.0f;
      remove_unvisited(c);
    } else if (v > 0) {
      base_map_[c] = map_value_[std::min<int>(v, s.max_visits)];
      remove_unvisited(c);
    }
  }
  free_cells_ = cells_ - obstacles;
  for (int i = 0; i < n; ++i) {
    if (f.x[i] < 0 || f.x[i] >= s.width || f.y[i] < 0 || f.y[i] >= s.height) {
      bad("UAV " + std::to_string(i) + " is outside the grid");
    }
    if (f.conditions[i] < 0 || f.conditions[i] > 100)
      bad("condition of UAV " + std::to_string(i) + " is not 0..100");
    x_[i] = f.x[i];
    y_[i] = f.y[i];
    active_[i] = f.active[i] != 0;
    condition_h_[i] = f.conditions[i];
    condition_f_[i] = static_cast<float>(condition(i));
    for (int k = 0; k < kHistoryLength; ++k) {
      const std::int32_t a = f.history[i * kHistoryLength + k];
      if (a < -1 || a >= kNumActions)
        bad("history entry " + std::to_string(a) + " of UAV " + std::to_string(i));
      history_[i][k] = static_cast<std::int8_t>(a);
    }
  }
  set_wind(f.wind);
  count_blocks();
  touch_all();
  rebuild_field_map();
  refresh_swarm(touched_.data(), num_touched_);
  steps_ = f.steps;
  reason_ = EndReason::None;
}

void CoverageEnv::visit(int cell) {
  const int count = ++count_[cell];
  base_map_[cell] = map_value_[std::min(count, scenario_.max_visits)];
  field_map_[field_index(cell)] = occupants_[cell] ? 1.0f : base_map_[cell];
  if (count == 1) {
    remove_unvisited(cell);
    if (!block_of_.empty()) {  // LOCAL's coverage map, one block per visit
      const int b = block_of_[cell];
      --block_unvisited_[b];
      coverage_map_[b] =
          static_cast<float>(static_cast<double>(block_unvisited_[b]) / block_free_[b]);
    }
  }
}

void CoverageEnv::remove_unvisited(int cell) {
  const int slot = unvisited_slot_[cell];
  const int last = --unvisited_size_;
  unvisited_x_[slot] = unvisited_x_[last];
  unvisited_y_[slot] = unvisited_y_[last];
  unvisited_cell_[slot] = unvisited_cell_[last];
  unvisited_slot_[unvisited_cell_[slot]] = slot;
  unvisited_slot_[cell] = -1;
}

StepResult CoverageEnv::step(const std::int32_t* actions, float* obs, float* rewards) {
  if (done()) {
    throw std::logic_error("CoverageEnv::step: the episode has ended (" +
                           std::string(end_reason_name(reason_)) + "); call reset() first");
  }
  const Scenario& s = scenario_;
  const int n = s.num_uavs;
  // Every UAV active now is in touched_ (it acted in the last step, or the
  // episode just began); loops below visit those, not the whole swarm, so a
  // step costs in proportion to the UAVs still flying.
  for (int k = 0; k < num_touched_; ++k) {
    const int i = touched_[k];
    if (!active_[i] || external_pending_[i]) continue;  // their entries are ignored, not read
    const std::int32_t a = actions[i];
    if (a < 0 || a >= kNumActions) {
      throw std::invalid_argument("CoverageEnv::step: action " + std::to_string(a) + " of UAV " +
                                  std::to_string(i) + ": expected 0 (N), 1 (E), 2 (S) or 3 (W)");
    }
  }
  begin_step();  // clears the last step's flags, applies external failures

  // 1. Targets.
  std::vector<int>& tx = tx_;
  std::vector<int>& ty = ty_;
  for (int k = 0; k < num_flying_; ++k) {
    const int i = flying_[k];
    acted_[i] = 1;
    const std::int32_t a = actions[i];
    last_action_[i] = a;
    move_energy_cost_[i] = energy_cost_[a];
    move_load_class_[i] = load_class_[a];
    tx[i] = x_[i] + kActionDx[a];
    ty[i] = y_[i] + kActionDy[a];
  }

  // 2. Crashes.
  resolve_crashes();

  // 3. Survivors move and mark their target visited.
  bool over_visited = false;
  int num_active = 0;
  for (int k = 0; k < num_flying_; ++k) {
    const int i = flying_[k];
    if (crashed_last_step(i)) {
      active_[i] = 0;
      continue;
    }
    x_[i] = tx[i];
    y_[i] = ty[i];
    const int cell = ty[i] * s.width + tx[i];
    visit(cell);
    over_visited |= count_[cell] > s.max_visits;
    ++num_active;
  }
  ++steps_;

  // Dynamics, after the moves: wear, then failures. The failed UAVs still
  // count in A for r_coop (num_flying), not in the end checks.
  apply_wear();
  const int num_flying = num_active;
  num_active -= apply_failures();

  // 4-7. Rewards and the end of the episode.
  const int unvisited = unvisited_size_;
  reason_ = decide_end(unvisited, num_active, over_visited);
  assign_rewards(unvisited, num_flying, reason_);

  // 6. Movement histories of the survivors of the crash rule (a UAV that
  // failed after its move flew that move).
  for (int k = 0; k < num_flying_; ++k) {
    const int i = flying_[k];
    if (crashed_last_step(i)) continue;
    auto& h = history_[i];
    for (int m = kHistoryLength - 1; m > 0; --m) h[m] = h[m - 1];
    h[0] = static_cast<std::int8_t>(last_action_[i]);
  }

  // Dynamics "Wind shift": step T flew the old wind; the observation after it
  // and every later step see the new one.
  if (wind_shift_ && steps_ == wind_shift_->step) set_wind(wind_shift_->wind);
  place_uavs(touched_.data(), num_touched_);
  refresh_swarm(touched_.data(), num_touched_);

  if (rewards) {
    for (int i = 0; i < n; ++i) rewards[i] = static_cast<float>(reward_[i]);
  }
  if (obs) {
    if (observe_inactive_) {
      for (int i = 0; i < n; ++i) write_observation(i, obs + i * obs_size_);
    } else {
      for (int k = 0; k < num_flying_; ++k) {
        write_observation(flying_[k], obs + flying_[k] * obs_size_);
      }
    }
  }

  StepResult result;
  result.reason = reason_;
  result.terminated = reason_ == EndReason::Complete || reason_ == EndReason::Inefficient ||
                      reason_ == EndReason::AllCrashed;
  result.truncated = reason_ == EndReason::MaxSteps;
  return result;
}

// The start of a step: the last step's per-UAV flags are cleared (only the
// UAVs it touched have any set), pending external failures take effect
// (ENV_SPEC.md "Dynamics", "External failures": before rule 1 the UAV becomes
// inactive for the whole step), and the lists of this step are made:
// flying_ (active at the start, in index order) and touched_ (those and the
// externally failed), both subsequences of the last step's touched_.
void CoverageEnv::begin_step() {
  int touched = 0;
  num_flying_ = 0;
  num_changed_ = num_touched_;
  for (int k = 0; k < num_touched_; ++k) {
    const int i = touched_[k];
    changed_[k] = i;
    acted_[i] = failed_[i] = 0;
    crash_rule_[i] = CrashRule::None;
    reward_[i] = 0;
    last_action_[i] = -1;
    step_start_condition_h_[i] = condition_h_[i];
    if (!active_[i]) continue;
    touched_[touched++] = i;
    if (external_pending_[i]) {
      external_pending_[i] = 0;
      active_[i] = 0;
      failed_[i] = 1;
      failure_[i] = FailureCause::External;
      continue;
    }
    flying_[num_flying_++] = i;
  }
  num_touched_ = touched;
}

void CoverageEnv::fail_externally(int uav) {
  if (uav < 0 || uav >= scenario_.num_uavs) {
    throw std::out_of_range("CoverageEnv::fail_externally: UAV " + std::to_string(uav) +
                            " does not exist; expected 0 to " +
                            std::to_string(scenario_.num_uavs - 1));
  }
  if (done()) throw std::logic_error("CoverageEnv::fail_externally: the episode has ended");
  if (!active_[uav]) {
    throw std::logic_error("CoverageEnv::fail_externally: UAV " + std::to_string(uav) +
                           " is no longer active (crashed or failed)");
  }
  external_pending_[uav] = 1;
}

// ENV_SPEC.md "Dynamics", "Wear": after the move (rule 3), each UAV that
// moved loses wear_<class> hundredths for the load class of its move, never
// going below 0.
void CoverageEnv::apply_wear() {
  const Scenario& s = scenario_;
  if (!s.wear_on()) return;
  for (int k = 0; k < num_flying_; ++k) {
    const int i = flying_[k];
    if (crashed_last_step(i)) continue;
    const LoadClass load = move_load_class_[i];
    const int wear = load == LoadClass::Head
                         ? s.wear_head
                         : (load == LoadClass::Cross ? s.wear_cross : s.wear_tail);
    condition_h_[i] = std::max(0, condition_h_[i] - wear);
    condition_f_[i] = static_cast<float>(condition(i));
  }
}

// ENV_SPEC.md "Dynamics", "Wear-out failures" then "Sudden failures", after
// the wear: a UAV that moved fails by wear-out if its condition is now below
// its threshold; the scheduled UAV fails in step T if it is still active and
// moved. A failed UAV becomes inactive at once. Returns how many failed.
int CoverageEnv::apply_failures() {
  int count = 0;
  const auto fail = [&](int i, FailureCause cause) {
    active_[i] = 0;
    failed_[i] = 1;
    failure_[i] = cause;
    ++count;
  };
  if (scenario_.wearout_on()) {
    for (int k = 0; k < num_flying_; ++k) {
      const int i = flying_[k];
      if (!crashed_last_step(i) && condition_h_[i] < threshold_h_[i])
        fail(i, FailureCause::Wearout);
    }
  }
  if (sudden_failure_ && steps_ == sudden_failure_->step) {
    const int i = sudden_failure_->uav;
    if (acted_[i] && !crashed_last_step(i) && active_[i]) fail(i, FailureCause::Sudden);
  }
  return count;
}

// Step rule 2, decided for all UAVs at once from the targets and the positions
// before the move. (a) outside the grid, (b) into an obstacle; then among the
// UAVs not crashed by (a) or (b): (c) a shared target, (d) a swap. Crashes do
// not cascade: (c) and (d) look only at the targets of the (a)/(b) survivors.
// Up to this many UAVs flying, crash rules c and d compare all pairs (cheaper
// than the per-cell table for a few).
constexpr int kPairwiseCrashCheck = 6;

void CoverageEnv::resolve_crashes() {
  const Scenario& s = scenario_;
  const int* flying = flying_.data();
  const int m = num_flying_;
  for (int k = 0; k < m; ++k) {
    const int i = flying[k];
    candidate_[i] = 0;  // active and not crashed by (a) or (b)
    const bool outside = tx_[i] < 0 || tx_[i] >= s.width || ty_[i] < 0 || ty_[i] >= s.height;
    if (outside) {
      crash_rule_[i] = CrashRule::OutsideGrid;
    } else if (obstacle_[ty_[i] * s.width + tx_[i]]) {
      crash_rule_[i] = CrashRule::Obstacle;
    } else {
      candidate_[i] = 1;
    }
  }
  // (c) before (d), so that a UAV fitting both is named by (c); the set of
  // crashed UAVs does not depend on the order. A few UAVs: all pairs; more:
  // cell_owner_, O(UAVs flying), left all -1 again.
  if (m <= kPairwiseCrashCheck) {
    for (int a = 0; a < m; ++a) {
      const int i = flying[a];
      for (int b = a + 1; b < m; ++b) {
        const int j = flying[b];
        if (candidate_[i] && candidate_[j] && tx_[i] == tx_[j] && ty_[i] == ty_[j])
          crash_rule_[i] = crash_rule_[j] = CrashRule::SameTarget;
      }
    }
    for (int a = 0; a < m; ++a) {
      const int i = flying[a];
      for (int b = a + 1; b < m; ++b) {
        const int j = flying[b];
        const bool swap = tx_[i] == x_[j] && ty_[i] == y_[j] && tx_[j] == x_[i] && ty_[j] == y_[i];
        if (!candidate_[i] || !candidate_[j] || !swap) continue;
        if (crash_rule_[i] == CrashRule::None) crash_rule_[i] = CrashRule::Swap;
        if (crash_rule_[j] == CrashRule::None) crash_rule_[j] = CrashRule::Swap;
      }
    }
    return;
  }
  for (int k = 0; k < m; ++k) {
    const int i = flying[k];
    if (!candidate_[i]) continue;
    std::int32_t& owner = cell_owner_[ty_[i] * s.width + tx_[i]];
    if (owner < 0) {
      owner = i;  // the first UAV with this target
    } else {
      crash_rule_[i] = crash_rule_[owner] = CrashRule::SameTarget;
    }
  }
  for (int k = 0; k < m; ++k) {
    const int i = flying[k];
    if (candidate_[i]) cell_owner_[ty_[i] * s.width + tx_[i]] = -1;
  }
  // (d): the candidate standing on i's target, if it targets i's cell.
  for (int k = 0; k < m; ++k) {
    const int j = flying[k];
    if (candidate_[j]) cell_owner_[y_[j] * s.width + x_[j]] = j;
  }
  for (int k = 0; k < m; ++k) {
    const int i = flying[k];
    if (!candidate_[i]) continue;
    const int j = cell_owner_[ty_[i] * s.width + tx_[i]];
    if (j < 0 || j == i || tx_[j] != x_[i] || ty_[j] != y_[i]) continue;
    if (crash_rule_[i] == CrashRule::None) crash_rule_[i] = CrashRule::Swap;
    if (crash_rule_[j] == CrashRule::None) crash_rule_[j] = CrashRule::Swap;
  }
  for (int k = 0; k < m; ++k) {
    const int j = flying[k];
    if (candidate_[j]) cell_owner_[y_[j] * s.width + x_[j]] = -1;
  }
}

// Step rule 7, in its order.
EndReason CoverageEnv::decide_end(int unvisited, int num_active, bool over_visited) const {
  if (unvisited == 0) return EndReason::Complete;
  if (over_visited) return EndReason::Inefficient;
  if (num_active == 0) return EndReason::AllCrashed;
  if (steps_ >= scenario_.max_steps) return EndReason::MaxSteps;
  return EndReason::None;
}

// Step rule 5 (and the sparse end rewards of rule 7): U = unvisited free
// cells after the move, A = num_flying = active UAVs after the crashes and
// before the failures. The usage reward's good/bad test uses the condition
// at the step's start ("Wear"). A UAV that failed after its move gets its
// step reward, plus r_wearout for a wear-out; the end rewards of rule 7 go
// to the still-active UAVs only, so not to it.
void CoverageEnv::assign_rewards(int unvisited, int num_flying, EndReason reason) {
  const Scenario& s = scenario_;
  const double fail = s.r_fail_base - unvisited;
  for (int k = 0; k < num_flying_; ++k) {
    const int i = flying_[k];
    double r;
    if (crashed_last_step(i)) {
      r = fail;
    } else {
      r = count_[y_[i] * s.width + x_[i]] == 1 ? s.r_new : s.r_revisit;
      const bool cross = move_load_class_[i] == LoadClass::Cross;
      if (good_at_step_start(i)) {
        r += cross ? s.r_usage_good_cross : s.r_usage_good_aligned;
      } else {
        r += cross ? s.r_usage_bad_cross : s.r_usage_bad_aligned;
      }
      if (num_flying > 1) r += s.r_coop;
      if (failure_[i] == FailureCause::Wearout && failed_[i]) r += s.r_wearout;
      if (active_[i] && reason == EndReason::Complete) r += s.r_complete;
      if (active_[i] && reason == EndReason::Inefficient) r += fail;
    }
    reward_[i] = r;
    uav_return_[i] += r;
    episode_return_ += r;
  }
}

double CoverageEnv::coverage() const {
  return free_cells_ == 0 ? 1.0 : static_cast<double>(free_cells_ - unvisited_size_) / free_cells_;
}

std::vector<int> CoverageEnv::visit_histogram() const {
  std::vector<int> histogram(scenario_.max_visits + 2, 0);
  for (int c = 0; c < cells_; ++c) {
    if (obstacle_[c]) continue;
    histogram[std::min(count_[c], scenario_.max_visits + 1)] += 1;
  }
  return histogram;
}

}  // namespace swarmrl::env
