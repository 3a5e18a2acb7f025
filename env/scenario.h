// The scenario parameters of docs/environment.md's table, read from the protobuf
// config and validated once, so the environment never sees a bad value.
#pragma once

#include <stdexcept>
#include <string>

#include "idl/swarmrl.pb.h"

namespace swarmrl::env {

// Actions: 0 = N (0,+1), 1 = E (+1,0), 2 = S (0,-1), 3 = W (-1,0).
constexpr int kNumActions = 4;
// The largest swarm (docs/environment.md "Parameters"): every check of
// num_uavs cites this constant.
constexpr int kMaxUavs = 64;
constexpr int kHistoryLength = 5;
// Start sides (N, E, S, W): UAV k starts on side order[k mod kSides].
constexpr int kSides = 4;

// Ranges of the LOCAL observation's sizes (docs/environment.md "Local observation").
constexpr int kMaxViewRadius = 15;
constexpr int kMaxCoarseBlocks = 16;
constexpr int kMaxNeighbours = kMaxUavs - 1;

enum class WindMode { Cardinal, Continuous };
// docs/environment.md "Observation of UAV i" (Paper) and "Local observation" (Local).
enum class ObservationKind { Paper, Local };

// A config value outside its valid range; the message names the field
// (env.<name>=<value>) and what was expected.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Scenario {
  int width = 10;
  int height = 10;
  int num_uavs = 2;
  int num_obstacles = 3;
  int max_visits = 10;
  int max_steps = 200;  // resolved: never 0 here
  double condition_min = 0.1;
  double condition_max = 1.0;
  double good_condition = 0.5;
  WindMode wind = WindMode::Cardinal;
  double r_new = 1;
  double r_revisit = -1;
  double r_coop = 1;
  double r_usage_good_aligned = 1;
  double r_usage_good_cross = -5;
  double r_usage_bad_aligned = -1;
  double r_usage_bad_cross = 5;
  double r_fail_base = -100;
  double r_complete = 0;

  // ENV_SPEC.md "Dynamics"; defaults are off. Wear and wearout_max are in
  // hundredths of condition, as condition is kept.
  int wear_head = 0, wear_cross = 0, wear_tail = 0;
  int wearout_max = 0;
  double r_wearout = 0;
  double sudden_failure_prob = 0;
  int sudden_failure_last_step = 50;  // resolved: never 0 here
  double wind_shift_prob = 0;
  int wind_shift_last_step = 50;  // resolved: never 0 here

  // What each UAV observes; the last three size LOCAL's parts only.
  ObservationKind observation = ObservationKind::Paper;
  int view_radius = 5;
  int coarse_blocks = 8;
  int neighbours = 3;

  // Parts of the dynamics that are on (each draws at reset only if on).
  bool wear_on() const { return wear_head > 0 || wear_cross > 0 || wear_tail > 0; }
  bool wearout_on() const { return wearout_max > 0; }
  bool sudden_failure_on() const { return sudden_failure_prob > 0; }
  bool wind_shift_on() const { return wind_shift_prob > 0; }
  bool dynamics_on() const {
    return wear_on() || wearout_on() || sudden_failure_on() || wind_shift_on();
  }

  // Validates every field (throws ScenarioError) and resolves max_steps 0 to
  // 2 * width * height and the *_last_step 0 to width * height / num_uavs (at
  // least 1). Also checks that a layout exists: obstacles must leave
  // a connected free space with start cells for every UAV.
  static Scenario from_config(const pb::EnvConfig& config);
  // The `paper` scenario (all defaults).
  static Scenario paper();

  int num_cells() const { return width * height; }
  // Floats per UAV observation: the sum of its parts (ObsLayout, env/obs_layout.h).
  int obs_size() const;
};

const char* wind_mode_name(WindMode mode);                // "CARDINAL" | "CONTINUOUS"
const char* observation_kind_name(ObservationKind kind);  // "PAPER" | "LOCAL"

}  // namespace swarmrl::env
