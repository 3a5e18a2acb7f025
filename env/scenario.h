// The scenario parameters of ENV_SPEC.md's table, read from the protobuf
// config and validated once, so the environment never sees a bad value.
#pragma once

#include <stdexcept>
#include <string>

#include "swarmrl.pb.h"

namespace swarmrl::env {

// Actions: 0 = N (0,+1), 1 = E (+1,0), 2 = S (0,-1), 3 = W (-1,0).
constexpr int kNumActions = 4;
constexpr int kMaxUavs = 4;
constexpr int kHistoryLength = 5;

enum class WindMode { Cardinal, Continuous };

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

  // Validates every field (throws ScenarioError) and resolves max_steps 0 to
  // 2 * width * height. Also checks that a layout exists: obstacles must leave
  // a connected free space with start cells for every UAV.
  static Scenario from_config(const pb::EnvConfig& config);
  // The `paper` scenario (all defaults).
  static Scenario paper();

  int num_cells() const { return width * height; }
  int obs_size() const { return width * height + 31 + 4 * (num_uavs - 1); }
};

const char* wind_mode_name(WindMode mode);  // "CARDINAL" | "CONTINUOUS"

}  // namespace swarmrl::env
