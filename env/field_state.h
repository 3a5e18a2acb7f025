// What every UAV of a fielded mission sees of the world before a step: the
// observable part of a CoverageEnv (no rewards, no hidden dynamics). The
// mission process takes it from its env (CoverageEnv::field_state) and
// publishes it; each UAV restores it into its own env
// (CoverageEnv::restore_field) and writes its observation there, so the
// observation has one writer: CoverageEnv::write_observation.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace swarmrl::env {

struct FieldState {
  int steps = 0;                         // steps flown
  std::vector<std::int32_t> visits;      // per cell in index order; kObstacleCell for obstacles
  std::vector<std::int32_t> x, y;        // per UAV (last position if inactive)
  std::vector<std::uint8_t> active;      // per UAV, 0 or 1
  std::vector<std::int32_t> conditions;  // per UAV, hundredths
  std::vector<std::int32_t> history;     // kHistoryLength per UAV, most recent first, -1 empty
  std::array<double, 2> wind{1.0, 0.0};

  static constexpr std::int32_t kObstacleCell = -1;
};

}  // namespace swarmrl::env
