// Wind load by condition (docs/environment.md "Evaluation metrics"): the moves
// of good and of bad UAVs by load class, counted only in the steps that
// compare them. One rule for `swarmrl eval` and for the training metrics
// (progress.csv's cross_bad / cross_good), so the two cannot drift apart.
//
// A step counts when the UAVs active at its start include a good and a bad
// one and their conditions span >= 0.5 (1e-9 tolerance: conditions have 2
// decimals); a move is a step of a UAV that survives it; good/bad and the
// load class are those of the step's start.
#pragma once

#include <array>

#include "env/coverage_env.h"

namespace swarmrl::env {

struct WindLoadCounts {
  // Moves by LoadClass (HEAD, CROSS, TAIL).
  std::array<long long, 3> bad{}, good{};

  // Adds the moves of the step `env` just took (call after each step()).
  void add_step(const CoverageEnv& env);
  void clear() { *this = WindLoadCounts{}; }
  static long long total(const std::array<long long, 3>& moves) {
    return moves[0] + moves[1] + moves[2];
  }
  static long long cross(const std::array<long long, 3>& moves) {
    return moves[static_cast<int>(LoadClass::Cross)];
  }
};

}  // namespace swarmrl::env
