// The coverage mission of docs/environment.md: reset(seed) and step(actions), writing
// observations straight into caller-owned float buffers. Every rule has one
// home: reset rules in reset() and LayoutSampler, crashes in
// resolve_crashes(), end reasons in decide_end(), rewards in
// assign_rewards(), observations in write_observation(); the "Dynamics" in
// draw_dynamics() (reset 7), begin_step() (external failures), apply_wear(),
// apply_failures() and the wind shift at the end of step().
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "env/field_state.h"
#include "env/layout.h"
#include "env/obs_layout.h"
#include "env/rng.h"
#include "env/scenario.h"

namespace swarmrl::env {

enum class EndReason { None, Complete, Inefficient, AllCrashed, MaxSteps };
const char* end_reason_name(EndReason reason);  // "NONE", "COMPLETE", ...

// Load class of a move against the wind (docs/environment.md "Geometry").
enum class LoadClass { Head, Cross, Tail };
const char* load_class_name(LoadClass load);  // "HEAD", "CROSS", "TAIL"

// Which part of step rule 2 crashed a UAV (ENV_SPEC.md "Step"): a target
// outside the grid, an obstacle, a target shared with another UAV, a swap of
// cells. A UAV that fits c and d counts under c, the rule checked first.
enum class CrashRule : std::uint8_t { None, OutsideGrid, Obstacle, SameTarget, Swap };
constexpr int kCrashRules = 4;                // the rules after None
const char* crash_rule_name(CrashRule rule);  // "none", "outside_grid", ...

// Why a UAV failed (ENV_SPEC.md "Dynamics"); crashes are not failures.
enum class FailureCause : std::uint8_t { None, Wearout, Sudden, External };

// The dynamics' schedule of a mission (reset rule 7), hidden from the UAVs.
struct SuddenFailure {
  int uav = 0;
  int step = 1;  // T, 1-based
};
struct WindShift {
  int step = 1;                      // T: step T still flies the old wind
  std::array<double, 2> wind{1, 0};  // the new wind, a unit vector
};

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
  std::vector<double> conditions;              // per UAV, whole hundredths from 0 to 1
  std::array<double, 2> wind{1.0, 0.0};        // unit vector
  // Dynamics: wear-out thresholds per UAV (whole hundredths; empty: all 0,
  // never), the sudden failure and the wind shift (none if unset).
  std::vector<double> thresholds;
  std::optional<SuddenFailure> sudden_failure;
  std::optional<WindShift> wind_shift;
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

  // ENV_SPEC.md "External failures": fails active UAV `uav` from outside (a
  // lost process or link). It takes effect at the start of the next step():
  // the UAV is inactive for that whole step (action -1, no move, no reward,
  // not in A for r_coop) and failed_last_step(uav) is true after it. Throws
  // std::out_of_range for a bad index, std::logic_error if the episode has
  // ended or the UAV is no longer active. Calling it twice before the step
  // is one failure. No draw: the mission stays deterministic.
  void fail_externally(int uav);
  bool external_failure_pending(int uav) const { return external_pending_[uav] != 0; }

  // The observation of every UAV (also of inactive ones: from its last
  // position) for the current state.
  void write_observations(float* obs) const;
  // With false, step() leaves the observation rows of UAVs that were already
  // inactive before the step untouched (no transition uses them; EnvBatch
  // sets this for speed). Default true: every row is written.
  void set_observe_inactive(bool observe) { observe_inactive_ = observe; }
  void write_observation(int uav, float* obs) const;

  // A fielded mission (env/field_state.h): the observable state, and setting
  // it on this env so that write_observation() sees what the mission's env
  // sees. restore_field() throws std::invalid_argument for sizes or values
  // that do not fit the scenario; it is not an episode start (step() after
  // it is not supported: rewards and dynamics are not restored).
  void field_state(FieldState& out) const;
  void restore_field(const FieldState& field);

  const Scenario& scenario() const { return scenario_; }
  int num_uavs() const { return scenario_.num_uavs; }
  int obs_size() const { return obs_size_; }
  int num_cells() const { return cells_; }
  int free_cells() const { return free_cells_; }
  std::uint64_t seed() const { return seed_; }

  bool active(int i) const { return active_[i] != 0; }
  std::pair<int, int> position(int i) const { return {x_[i], y_[i]}; }
  std::pair<int, int> start(int i) const {
    return {start_[i] % scenario_.width, start_[i] / scenario_.width};
  }
  // Condition now (after the last step's wear), kept in whole hundredths.
  int condition_hundredths(int i) const { return condition_h_[i]; }
  double condition(int i) const { return condition_h_[i] / 100.0; }
  double start_condition(int i) const { return start_condition_h_[i] / 100.0; }  // at reset
  bool good(int i) const { return condition(i) >= scenario_.good_condition; }
  std::array<double, 2> wind() const { return wind_; }  // the wind of the next step
  // The hidden dynamics of this mission (reset rule 7).
  double threshold(int i) const { return threshold_h_[i] / 100.0; }
  const std::optional<SuddenFailure>& sudden_failure() const { return sudden_failure_; }
  const std::optional<WindShift>& wind_shift() const { return wind_shift_; }
  // Why UAV i failed in this mission (None: it did not fail).
  FailureCause failure(int i) const { return failure_[i]; }
  bool failed(int i) const { return failure_[i] != FailureCause::None; }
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

  // The UAVs whose last-step flags (acted, crashed, failed) or activity may
  // differ from those of the step before, in index order: every other UAV
  // was inactive through both steps. EnvBatch updates only these.
  const int* changed_uavs() const { return changed_.data(); }
  int num_changed_uavs() const { return num_changed_; }

  // About the last step:
  bool acted_last_step(int i) const { return acted_[i] != 0; }  // active at its start
  bool crashed_last_step(int i) const { return crash_rule_[i] != CrashRule::None; }
  CrashRule crash_rule_last_step(int i) const { return crash_rule_[i]; }
  // Failed in the last step: by wear-out, suddenly (both after moving) or
  // externally (at the step's start, without acting).
  bool failed_last_step(int i) const { return failed_[i] != 0; }
  // Condition at the start of the last step, and good/bad by it (what the
  // usage reward of the step used): wear comes after the move.
  double step_start_condition(int i) const { return step_start_condition_h_[i] / 100.0; }
  bool good_at_step_start(int i) const {
    return step_start_condition(i) >= scenario_.good_condition;
  }
  // Energy cost and load class of the last step's move under the wind it was
  // flown in (a wind shift after step T changes energy_cost(), not these).
  double move_energy_cost(int i) const { return move_energy_cost_[i]; }
  LoadClass move_load_class(int i) const { return move_load_class_[i]; }
  int last_action(int i) const { return last_action_[i]; }  // -1 if it did not act
  double last_reward(int i) const { return reward_[i]; }
  double uav_return(int i) const { return uav_return_[i]; }
  double episode_return() const { return episode_return_; }  // sum over UAVs

  // Energy cost (1 - cos(angle(wind, move))) / 2 and load class of an action
  // under the current wind.
  double energy_cost(int action) const { return energy_cost_[action]; }
  LoadClass load_class(int action) const { return load_class_[action]; }

 private:
  void begin_episode(float* obs);  // reset rules 5-6 from obstacle_, start_, condition_h_, wind_
  void clear_grid();               // visit counts 0, every cell unvisited
  std::array<double, 2> draw_wind();
  void set_wind(std::array<double, 2> wind);
  void draw_dynamics();
  void apply_wear();
  int apply_failures();
  void visit(int cell);
  void remove_unvisited(int cell);
  void resolve_crashes();  // from tx_, ty_
  EndReason decide_end(int unvisited, int num_active, bool over_visited) const;
  void assign_rewards(int unvisited, int num_flying, EndReason reason);
  int closest_unvisited(int x, int y) const;
  // Observation support (env/observation.cpp): the field map with the
  // active UAVs (occupants_, field_map_) after the UAVs moved or left, the
  // LOCAL coverage map's blocks, the swarm summary.
  void place_uavs(const int* uavs, int count);
  void rebuild_field_map();
  void count_blocks();
  void refresh_swarm(const int* uavs, int count);
  void touch_all();
  void begin_step();
  float own_cell_value(int i) const;
  template <const auto& kParts, std::size_t... I>
  void write_parts(int i, float* o, std::index_sequence<I...>) const;
  template <ObsPart kPart>
  float* write_part(int i, float* o) const;
  float* write_local_view(int i, float* o) const;
  float* write_neighbours(int i, float* o) const;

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

  // UAVs: num_uavs entries each, sized in the constructor (step() allocates nothing).
  std::vector<int> x_, y_, start_;
  std::vector<std::uint8_t> active_;
  std::vector<int> condition_h_, start_condition_h_, step_start_condition_h_;
  std::vector<float> condition_f_;
  std::vector<std::array<std::int8_t, kHistoryLength>> history_;
  std::array<double, 2> wind_{};
  std::array<float, 2> wind_f_{};
  std::array<double, kNumActions> energy_cost_{};
  std::array<LoadClass, kNumActions> load_class_{};

  // Dynamics of the mission: thresholds, schedules, failures so far.
  std::vector<int> threshold_h_;
  std::optional<SuddenFailure> sudden_failure_;
  std::optional<WindShift> wind_shift_;
  std::vector<FailureCause> failure_;
  std::vector<std::uint8_t> external_pending_;

  // Last step and episode.
  std::vector<std::uint8_t> acted_, failed_;
  std::vector<CrashRule> crash_rule_;
  std::vector<double> move_energy_cost_;
  std::vector<LoadClass> move_load_class_;
  std::vector<int> last_action_;
  std::vector<double> reward_, uav_return_;
  // Step scratch: targets, crash candidates, and per cell the UAV that
  // targets it or stands on it (-1 between uses).
  std::vector<int> tx_, ty_;
  std::vector<std::uint8_t> candidate_;
  std::vector<std::int32_t> cell_owner_;
  // This step's UAVs, in index order: those active at its start (flying_),
  // and those plus the ones that failed externally at its start (touched_):
  // only they have per-step flags set or stand on a cell.
  std::vector<int> flying_, touched_;
  int num_flying_ = 0, num_touched_ = 0;
  // The UAVs whose flags or activity the last step may have changed: the
  // touched_ of the step before it (all after a reset).
  std::vector<int> changed_;
  int num_changed_ = 0;
  double episode_return_ = 0;
  int steps_ = 0;
  EndReason reason_ = EndReason::None;

  // Observation: the layout of its parts; per cell the active UAVs on it and
  // the map value with them (1.0 where one stands); the cells they were
  // counted on.
  ObsLayout layout_;
  std::vector<std::uint8_t> occupants_;
  // The field map has a border of field_pad_ cells of 1.0 (outside the
  // grid) on every side: view_radius for LOCAL, none for PAPER.
  int field_pad_ = 0, field_stride_ = 0;
  std::vector<float> field_map_;
  int field_index(int cell) const {
    const int w = scenario_.width;
    return (cell / w + field_pad_) * field_stride_ + cell % w + field_pad_;
  }
  std::vector<int> placed_cell_, placed_field_;  // cell and field_map_ index per UAV
  // LOCAL: each cell's block, per block its free and unvisited cells and the
  // coverage map's value (kept up to date by visit()); the swarm summary; a
  // scratch buffer for the nearest-neighbour sort.
  std::vector<std::int32_t> block_of_, block_free_, block_unvisited_;
  std::vector<float> coverage_map_;
  int active_count_ = 0;
  int active_condition_sum_h_ = 0;
  float unvisited_share_ = 1.0f;
  std::vector<float> others_share_;     // [a]: a / (num_uavs - 1), 0 for one UAV
  std::vector<int> swarm_x_, swarm_y_;  // the active UAVs' cells, index order
  std::vector<std::uint32_t> swarm_id_;
  mutable std::vector<std::uint32_t> neighbour_keys_;

  // Normalisation tables: map value per visit count, own position, offsets.
  std::vector<float> map_value_;
  std::vector<float> pos_x_, pos_y_, off_x_, off_y_;  // off_*[d + size-1] = d / divisor
};

}  // namespace swarmrl::env
