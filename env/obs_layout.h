// Where each part of a UAV's observation starts (docs/environment.md "Observation of
// UAV i"), for code that reads observations outside the env: the learner's
// action mask. CoverageEnv::write_observation writes the parts in this order.
#pragma once

#include "env/scenario.h"

namespace swarmrl::env {

struct ObsLayout {
  int width = 10;
  int height = 10;
  int num_uavs = 2;

  static ObsLayout of(const Scenario& s) { return ObsLayout{s.width, s.height, s.num_uavs}; }

  // The map comes first (index 0), then:
  int own_position() const { return width * height; }
  int other_offsets() const { return own_position() + 2; }
  int closest_unvisited() const { return other_offsets() + 2 * (num_uavs - 1); }
  int surroundings() const { return closest_unvisited() + 2; }
  int history() const { return surroundings() + kNumActions; }
  int own_condition() const { return history() + kNumActions * kHistoryLength; }
  int other_conditions() const { return own_condition() + 1; }
  int other_active() const { return other_conditions() + num_uavs - 1; }
  int wind() const { return other_active() + num_uavs - 1; }
  int size() const { return wind() + 2; }
  // Divisors of the normalised positions and offsets: a dimension of 1
  // divides by 1, not 0.
  int x_divisor() const { return width > 1 ? width - 1 : 1; }
  int y_divisor() const { return height > 1 ? height - 1 : 1; }
};

}  // namespace swarmrl::env
