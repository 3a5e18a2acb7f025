#include "coverage_env.h"

#include "obs_layout.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

namespace swarmrl::env {

const char* end_reason_name(EndReason reason) {
  switch (reason) {
    case EndReason::None: return "NONE";
    case EndReason::Complete: return "COMPLETE";
    case EndReason::Inefficient: return "INEFFICIENT";
    case EndReason::AllCrashed: return "ALL_CRASHED";
    case EndReason::MaxSteps: return "MAX_STEPS";
  }
  return "NONE";
}

const char* load_class_name(LoadClass load) {
  switch (load) {
    case LoadClass::Head: return "HEAD";
    case LoadClass::Cross: return "CROSS";
    case LoadClass::Tail: return "TAIL";
  }
  return "CROSS";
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
      all_cells_(cells_) {
  for (int c = 0; c < cells_; ++c) {
    all_x_[c] = c % scenario_.width;
    all_y_[c] = c / scenario_.width;
    all_cells_[c] = c;
  }
  const int mv = scenario_.max_visits;
  map_value_.resize(mv + 1);
  for (int c = 0; c <= mv; ++c) map_value_[c] = static_cast<float>(static_cast<double>(c) / mv);
  const int w = scenario_.width, h = scenario_.height;
  const ObsLayout layout = ObsLayout::of(scenario_);
  const double dx = layout.x_divisor(), dy = layout.y_divisor();
  pos_x_.resize(w);
  pos_y_.resize(h);
  for (int x = 0; x < w; ++x) pos_x_[x] = static_cast<float>(x / dx);
  for (int y = 0; y < h; ++y) pos_y_[y] = static_cast<float>(y / dy);
  off_x_.resize(2 * w - 1);
  off_y_.resize(2 * h - 1);
  for (int d = -(w - 1); d <= w - 1; ++d) off_x_[d + w - 1] = static_cast<float>(d / dx);
  for (int d = -(h - 1); d <= h - 1; ++d) off_y_[d + h - 1] = static_cast<float>(d / dy);
  std::fill(last_action_.begin(), last_action_.end(), -1);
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

  // 3. Conditions, uniform in [condition_min, condition_max], 2 decimals.
  for (int i = 0; i < s.num_uavs; ++i) {
    const double c = rng_.uniform(s.condition_min, s.condition_max);
    condition_[i] = std::round(c * 100.0) / 100.0;
  }

  // 4. Wind: a unit vector where the air moves to.
  if (s.wind == WindMode::Cardinal) {
    const auto k = rng_.uniform_int(4);
    set_wind({static_cast<double>(kActionDx[k]), static_cast<double>(kActionDy[k])});
  } else {
    const double angle = 2.0 * std::numbers::pi * rng_.uniform01();
    set_wind({std::cos(angle), std::sin(angle)});
  }
  begin_episode(obs);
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
  if (static_cast<int>(setup.obstacles.size()) != s.num_obstacles) bad("expected num_obstacles obstacles");
  if (static_cast<int>(setup.starts.size()) != s.num_uavs) bad("expected num_uavs starts");
  if (static_cast<int>(setup.conditions.size()) != s.num_uavs) bad("expected num_uavs conditions");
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
    condition_[i] = setup.conditions[i];
  }
  const double norm = std::hypot(setup.wind[0], setup.wind[1]);
  if (!(std::abs(norm - 1.0) < 1e-6)) bad("wind is not a unit vector");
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
  // 5. Visit counts: free cells 0, start cells 1. The unvisited list starts
  // as every cell (copied from templates); obstacles are removed from it.
  std::fill(count_.begin(), count_.end(), 0);
  std::fill(base_map_.begin(), base_map_.end(), map_value_[0]);
  std::copy(all_x_.begin(), all_x_.end(), unvisited_x_.begin());
  std::copy(all_y_.begin(), all_y_.end(), unvisited_y_.begin());
  std::copy(all_cells_.begin(), all_cells_.end(), unvisited_cell_.begin());
  std::copy(all_cells_.begin(), all_cells_.end(), unvisited_slot_.begin());
  unvisited_size_ = cells_;
  for (int c = 0; c < cells_; ++c) {
    if (obstacle_[c]) {
      base_map_[c] = 1.0f;
      remove_unvisited(c);
    }
  }
  // 6. UAVs active, histories empty.
  for (int i = 0; i < kMaxUavs; ++i) {
    const bool exists = i < s.num_uavs;
    active_[i] = exists;
    acted_[i] = crashed_[i] = 0;
    last_action_[i] = -1;
    reward_[i] = uav_return_[i] = 0;
    history_[i].fill(-1);
    if (!exists) continue;
    condition_f_[i] = static_cast<float>(condition_[i]);
    x_[i] = start_[i] % s.width;
    y_[i] = start_[i] / s.width;
    visit(start_[i]);
  }
  episode_return_ = 0;
  steps_ = 0;
  reason_ = EndReason::None;
  if (obs) write_observations(obs);
}

void CoverageEnv::visit(int cell) {
  const int count = ++count_[cell];
  base_map_[cell] = map_value_[std::min(count, scenario_.max_visits)];
  if (count == 1) remove_unvisited(cell);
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

  // 1. Targets.
  std::array<int, 4> tx{}, ty{};
  for (int i = 0; i < n; ++i) {
    acted_[i] = active_[i];
    crashed_[i] = 0;
    reward_[i] = 0;
    last_action_[i] = -1;
    if (!active_[i]) continue;
    const std::int32_t a = actions[i];
    if (a < 0 || a >= kNumActions) {
      throw std::invalid_argument("CoverageEnv::step: action " + std::to_string(a) + " of UAV " +
                                  std::to_string(i) + ": expected 0 (N), 1 (E), 2 (S) or 3 (W)");
    }
    last_action_[i] = a;
    tx[i] = x_[i] + kActionDx[a];
    ty[i] = y_[i] + kActionDy[a];
  }

  // 2. Crashes.
  resolve_crashes(tx, ty);

  // 3. Survivors move and mark their target visited.
  bool over_visited = false;
  int num_active = 0;
  for (int i = 0; i < n; ++i) {
    if (!acted_[i]) continue;
    if (crashed_[i]) {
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

  // 4-7. Rewards and the end of the episode.
  const int unvisited = unvisited_size_;
  reason_ = decide_end(unvisited, num_active, over_visited);
  assign_rewards(unvisited, num_active, reason_);

  // 6. Movement histories of the survivors.
  for (int i = 0; i < n; ++i) {
    if (!acted_[i] || crashed_[i]) continue;
    auto& h = history_[i];
    for (int k = kHistoryLength - 1; k > 0; --k) h[k] = h[k - 1];
    h[0] = static_cast<std::int8_t>(last_action_[i]);
  }

  if (rewards) {
    for (int i = 0; i < n; ++i) rewards[i] = static_cast<float>(reward_[i]);
  }
  if (obs) {
    for (int i = 0; i < n; ++i) {
      if (observe_inactive_ || acted_[i]) write_observation(i, obs + i * obs_size_);
    }
  }

  StepResult result;
  result.reason = reason_;
  result.terminated = reason_ == EndReason::Complete || reason_ == EndReason::Inefficient ||
                      reason_ == EndReason::AllCrashed;
  result.truncated = reason_ == EndReason::MaxSteps;
  return result;
}

// Step rule 2, decided for all UAVs at once from the targets and the positions
// before the move. (a) outside the grid, (b) into an obstacle; then among the
// UAVs not crashed by (a) or (b): (c) a shared target, (d) a swap. Crashes do
// not cascade: (c) and (d) look only at the targets of the (a)/(b) survivors.
void CoverageEnv::resolve_crashes(const std::array<int, 4>& tx, const std::array<int, 4>& ty) {
  const Scenario& s = scenario_;
  const int n = s.num_uavs;
  std::array<bool, 4> candidate{};  // active and not crashed by (a) or (b)
  for (int i = 0; i < n; ++i) {
    if (!acted_[i]) continue;
    const bool outside = tx[i] < 0 || tx[i] >= s.width || ty[i] < 0 || ty[i] >= s.height;
    const bool into_obstacle = !outside && obstacle_[ty[i] * s.width + tx[i]];
    crashed_[i] = outside || into_obstacle;
    candidate[i] = !crashed_[i];
  }
  for (int i = 0; i < n; ++i) {
    if (!candidate[i]) continue;
    for (int j = i + 1; j < n; ++j) {
      if (!candidate[j]) continue;
      const bool same_target = tx[i] == tx[j] && ty[i] == ty[j];
      const bool swap = tx[i] == x_[j] && ty[i] == y_[j] && tx[j] == x_[i] && ty[j] == y_[i];
      if (same_target || swap) crashed_[i] = crashed_[j] = 1;
    }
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
// cells after the move, A = active UAVs after the crashes.
void CoverageEnv::assign_rewards(int unvisited, int num_active, EndReason reason) {
  const Scenario& s = scenario_;
  const double fail = s.r_fail_base - unvisited;
  for (int i = 0; i < s.num_uavs; ++i) {
    if (!acted_[i]) continue;
    double r;
    if (crashed_[i]) {
      r = fail;
    } else {
      const int a = last_action_[i];
      r = count_[y_[i] * s.width + x_[i]] == 1 ? s.r_new : s.r_revisit;
      const bool cross = load_class_[a] == LoadClass::Cross;
      if (good(i)) {
        r += cross ? s.r_usage_good_cross : s.r_usage_good_aligned;
      } else {
        r += cross ? s.r_usage_bad_cross : s.r_usage_bad_aligned;
      }
      if (num_active > 1) r += s.r_coop;
      if (reason == EndReason::Complete) r += s.r_complete;
      if (reason == EndReason::Inefficient) r += fail;
    }
    reward_[i] = r;
    uav_return_[i] += r;
    episode_return_ += r;
  }
}

// Observation section 4: by Manhattan distance, ties to the lowest cell index.
// Early in an episode most cells are unvisited: search rings of growing
// distance around (x, y). Once a ring search would examine more cells than are
// left unvisited, a branch-free minimum over the compact unvisited list
// (vectorises) is cheaper.
int CoverageEnv::closest_unvisited(int x, int y) const {
  const int m = unvisited_size_;
  if (m == 0) return -1;
  const int w = scenario_.width, h = scenario_.height;
  const std::int32_t* slot = unvisited_slot_.data();
  int examined = 0;
  for (int d = 1; examined + 4 * d <= m; ++d) {
    int best = INT32_MAX;
    // Cells at distance d: (x + dx, y +- (d - |dx|)).
    for (int dx = -d; dx <= d; ++dx) {
      const int cx = x + dx;
      if (cx < 0 || cx >= w) continue;
      const int dy = d - std::abs(dx);
      const int low = y - dy, high = y + dy;
      if (low >= 0) {
        const int c = low * w + cx;
        if (slot[c] >= 0) best = std::min(best, c);
      }
      if (dy != 0 && high < h) {
        const int c = high * w + cx;
        if (slot[c] >= 0) best = std::min(best, c);
      }
    }
    if (best != INT32_MAX) return best;
    examined += 4 * d;
  }
  const std::int32_t* ux = unvisited_x_.data();
  const std::int32_t* uy = unvisited_y_.data();
  const std::int32_t* uc = unvisited_cell_.data();
  const std::int32_t cells = cells_;
  std::int32_t best = INT32_MAX;
  for (int k = 0; k < m; ++k) {
    const std::int32_t key = (std::abs(ux[k] - x) + std::abs(uy[k] - y)) * cells + uc[k];
    best = std::min(best, key);
  }
  return best % cells;
}

// Map value (observation section 1) of cell (x, y) as UAV `self` sees it.
float CoverageEnv::map_value(int x, int y, int self) const {
  const Scenario& s = scenario_;
  if (x < 0 || x >= s.width || y < 0 || y >= s.height) return 1.0f;
  for (int j = 0; j < s.num_uavs; ++j) {
    if (j != self && active_[j] && x_[j] == x && y_[j] == y) return 1.0f;
  }
  return base_map_[y * s.width + x];
}

void CoverageEnv::write_observations(float* obs) const {
  for (int i = 0; i < scenario_.num_uavs; ++i) write_observation(i, obs + i * obs_size_);
}

void CoverageEnv::write_observation(int i, float* o) const {
  const Scenario& s = scenario_;
  const int n = s.num_uavs, w = s.width, h = s.height;
  const int xi = x_[i], yi = y_[i];
  // 1. Map; cells holding another active UAV are 1.
  std::memcpy(o, base_map_.data(), sizeof(float) * cells_);
  for (int j = 0; j < n; ++j) {
    if (j != i && active_[j]) o[y_[j] * w + x_[j]] = 1.0f;
  }
  o += cells_;
  // 2. Own position.
  *o++ = pos_x_[xi];
  *o++ = pos_y_[yi];
  // 3. Offsets to the other UAVs (0, 0 if inactive).
  for (int j = 0; j < n; ++j) {
    if (j == i) continue;
    *o++ = active_[j] ? off_x_[x_[j] - xi + w - 1] : 0.0f;
    *o++ = active_[j] ? off_y_[y_[j] - yi + h - 1] : 0.0f;
  }
  // 4. Offset to the closest unvisited free cell (0, 0 if none).
  const int target = closest_unvisited(xi, yi);
  *o++ = target < 0 ? 0.0f : off_x_[target % w - xi + w - 1];
  *o++ = target < 0 ? 0.0f : off_y_[target / w - yi + h - 1];
  // 5. Surroundings N, E, S, W.
  for (int a = 0; a < kNumActions; ++a) *o++ = map_value(xi + kActionDx[a], yi + kActionDy[a], i);
  // 6. Movement history, most recent first, one-hot N, E, S, W.
  std::memset(o, 0, sizeof(float) * 4 * kHistoryLength);
  for (int k = 0; k < kHistoryLength; ++k) {
    if (history_[i][k] >= 0) o[4 * k + history_[i][k]] = 1.0f;
  }
  o += 4 * kHistoryLength;
  // 7-9. Own condition, the others' conditions, the others' active flags.
  *o++ = condition_f_[i];
  for (int j = 0; j < n; ++j) {
    if (j != i) *o++ = condition_f_[j];
  }
  for (int j = 0; j < n; ++j) {
    if (j != i) *o++ = active_[j] ? 1.0f : 0.0f;
  }
  // 10. Wind.
  *o++ = wind_f_[0];
  *o++ = wind_f_[1];
}

double CoverageEnv::coverage() const {
  return free_cells_ == 0 ? 1.0
                          : static_cast<double>(free_cells_ - unvisited_size_) / free_cells_;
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
