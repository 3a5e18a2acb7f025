// The coverage mission of ENV_SPEC.md: reset(seed) and step(actions), writing
// observations straight into caller-owned float buffers. Every rule has one
// home: reset rules in reset() and LayoutSampler, crashes in
// resolve_crashes(), end reasons in decide_end(), rewards in
// assign_rewards(), observations in write_observation().
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "layout.h"
#include "rng.h"
#include "scenario.h"

namespace swarmrl::env {

enum class EndReason { None, Complete, Inefficient, AllCrashed, MaxSteps };
const char* end_reason_name(EndReason reason);  // "NONE", "COMPLETE", ...

// Load class of a move against the wind (ENV_SPEC.md "Geometry").
enum class LoadClass { Head, Cross, Tail };
const char* load_class_name(LoadClass load);  // "HEAD", "CROSS", "TAIL"

struct StepResult {
  bool terminated = false;  // COMPLETE, INEFFICIENT or ALL_CRASHED
  bool truncated = false;   // MAX_STEPS
  EndReason reason = EndReason::None;
};

// Unit move of each action: N, E, S, W.
constexpr std::array<int, 4> kActionDx = {0, 1, 0, -1};
constexpr std::array<int, 4> kActionDy = {1, 0, -1, 0};

// A fully specified episode start (what an episode log's "episode" line
// holds): for replaying logs and for tests that need a hand-made state.
struct EpisodeSetup {
  std::vector<std::pair<int, int>> obstacles;  // (x, y)
  std::vector<std::pair<int, int>> starts;     // (x, y) per UAV
  std::vector<double> conditions;              // per UAV
  std::array<double, 2> wind{1.0, 0.0};        // unit vector
};

class CoverageEnv {
 public:
  explicit CoverageEnv(const Scenario& scenario);

  // Starts an episode. `obs` (num_uavs * obs_size floats) receives every UAV's
  // observation; nullptr skips writing it.
  void reset(std::uint64_t seed, float* obs);
  // Starts an episode from a given setup (no random draws). Throws
  // std::invalid_argument if it breaks the scenario (sizes, cells, overlaps).
  void reset(const EpisodeSetup& setup, float* obs);

  // One step: actions[num_uavs] (ignored for inactive UAVs, else 0..3; other
  // values throw std::invalid_argument). Writes observations (nullptr: skip)
  // and this step's rewards[num_uavs] (nullptr: skip; 0 for UAVs inactive
  // before the step). Throws std::logic_error once the episode has ended.
  StepResult step(const std::int32_t* actions, float* obs, float* rewards);

  // The observation of every UAV (also of inactive ones: from its last
  // position) for the current state.
  void write_observations(float* obs) const;
  // With false, step() leaves the observation rows of UAVs that were already
  // inactive before the step untouched (no transition uses them; EnvBatch
  // sets this for speed). Default true: every row is written.
  void set_observe_inactive(bool observe) { observe_inactive_ = observe; }
  void write_observation(int uav, float* obs) const;

  const Scenario& scenario() const { return scenario_; }
  int num_uavs() const { return scenario_.num_uavs; }
  int obs_size() const { return obs_size_; }
  int num_cells() const { return cells_; }
  int free_cells() const { return free_cells_; }
  std::uint64_t seed() const { return seed_; }

  bool active(int i) const { return active_[i] != 0; }
  std::pair<int, int> position(int i) const { return {x_[i], y_[i]}; }
  std::pair<int, int> start(int i) const { return {start_[i] % scenario_.width, start_[i] / scenario_.width}; }
  double condition(int i) const { return condition_[i]; }
  bool good(int i) const { return condition_[i] >= scenario_.good_condition; }
  std::array<double, 2> wind() const { return wind_; }
  int visits(int cell) const { return count_[cell]; }
  bool obstacle(int cell) const { return obstacle_[cell] != 0; }
  int unvisited_cells() const { return unvisited_size_; }
  double coverage() const;  // visited free cells / free cells
  // visit_histogram()[v]: free cells with exactly v visits, v = 0..max_visits+1.
  std::vector<int> visit_histogram() const;
  int steps() const { return steps_; }
  bool done() const { return reason_ != EndReason::None; }
  EndReason end_reason() const { return reason_; }
  // Action history of UAV i, most recent first; -1 marks an empty slot.
  const std::array<std::int8_t, kHistoryLength>& history(int i) const { return history_[i]; }

  // About the last step:
  bool acted_last_step(int i) const { return acted_[i] != 0; }   // active at its start
  bool crashed_last_step(int i) const { return crashed_[i] != 0; }
  int last_action(int i) const { return last_action_[i]; }        // -1 if it did not act
  double last_reward(int i) const { return reward_[i]; }
  double uav_return(int i) const { return uav_return_[i]; }
  double episode_return() const { return episode_return_; }       // sum over UAVs

  // Energy cost (1 - cos(angle(wind, move))) / 2 and load class of an action.
  double energy_cost(int action) const { return energy_cost_[action]; }
  LoadClass load_class(int action) const { return load_class_[action]; }

 private:
  void begin_episode(float* obs);  // reset rules 5-6 from obstacle_, start_, condition_, wind_
  void set_wind(std::array<double, 2> wind);
  void visit(int cell);
  void remove_unvisited(int cell);
  void resolve_crashes(const std::array<int, 4>& tx, const std::array<int, 4>& ty);
  EndReason decide_end(int unvisited, int num_active, bool over_visited) const;
  void assign_rewards(int unvisited, int num_active, EndReason reason);
  int closest_unvisited(int x, int y) const;
  float map_value(int x, int y, int self) const;

  Scenario scenario_;
  bool observe_inactive_ = true;
  int cells_, obs_size_, free_cells_ = 0;
  std::uint64_t seed_ = 0;
  Rng rng_;
  LayoutSampler sampler_;

  // Grid state.
  std::vector<std::uint8_t> obstacle_;
  std::vector<std::int32_t> count_;
  std::vector<float> base_map_;  // map value of every cell without the UAVs
  // Unvisited free cells, compact (swap-removed): x, y, index; and each cell's
  // slot in them (-1 if visited or an obstacle).
  std::vector<std::int32_t> unvisited_x_, unvisited_y_, unvisited_cell_, unvisited_slot_;
  int unvisited_size_ = 0;
  std::vector<std::int32_t> all_x_, all_y_, all_cells_;  // every cell, for resets

  // UAVs.
  std::array<int, 4> x_{}, y_{}, start_{};
  std::array<std::uint8_t, 4> active_{};
  std::array<double, 4> condition_{};
  std::array<float, 4> condition_f_{};
  std::array<std::array<std::int8_t, kHistoryLength>, 4> history_{};
  std::array<double, 2> wind_{};
  std::array<float, 2> wind_f_{};
  std::array<double, 4> energy_cost_{};
  std::array<LoadClass, 4> load_class_{};

  // Last step and episode.
  std::array<std::uint8_t, 4> acted_{}, crashed_{};
  std::array<int, 4> last_action_{};
  std::array<double, 4> reward_{}, uav_return_{};
  double episode_return_ = 0;
  int steps_ = 0;
  EndReason reason_ = EndReason::None;

  // Normalisation tables: map value per visit count, own position, offsets.
  std::vector<float> map_value_;
  std::vector<float> pos_x_, pos_y_, off_x_, off_y_;  // off_*[d + size-1] = d / divisor
};

}  // namespace swarmrl::env
