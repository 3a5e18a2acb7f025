// Reset rules 1 and 2 of docs/environment.md: obstacles whose free cells form one
// 4-connected region, and start cells on randomly ordered sides taken in turn.
// Used by CoverageEnv::reset and by Scenario validation (a layout must exist).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "env/rng.h"
#include "env/scenario.h"

namespace swarmrl::env {

// Attempts Scenario validation makes to find one layout: enough that a
// scenario whose layouts are merely rare passes, bounded in work on big grids.
// Reset allows kResetAttemptFactor times as many before it gives up.
inline int layout_probe_attempts(int cells) {
  const int attempts = 10'000'000 / (cells > 0 ? cells : 1);
  return attempts < 50 ? 50 : (attempts > 20'000 ? 20'000 : attempts);
}
constexpr int kResetAttemptFactor = 100;

enum Side { kSideN = 0, kSideE = 1, kSideS = 2, kSideW = 3 };

class LayoutSampler {
 public:
  LayoutSampler(int width, int height, int num_uavs, int num_obstacles);

  // Draws a layout; an attempt whose obstacles disconnect the free space or
  // leave some UAV no free, unused cell on its side is redrawn, up to
  // `max_attempts` attempts. Returns false if none succeeded.
  bool draw(Rng& rng, int max_attempts);

  const std::vector<std::uint8_t>& obstacle() const { return obstacle_; }
  const std::vector<int>& start() const { return start_; }  // cell index per UAV
  const std::vector<int>& side() const { return side_; }    // Side per UAV

 private:
  bool draw_obstacles(Rng& rng);
  bool obstacles_isolated() const;
  bool free_space_connected();
  static constexpr int kMaxIsolatedCheck = 16;
  bool draw_starts(Rng& rng);

  int width_, height_, num_uavs_, num_obstacles_;
  std::vector<std::uint8_t> obstacle_;
  std::vector<int> queue_;
  std::vector<std::uint8_t> seen_;
  std::vector<int> candidates_;
  std::vector<int> placed_;          // obstacle cells in drawing order
  std::vector<std::uint8_t> taken_;  // start cells of the UAVs drawn so far
  std::vector<int> start_;
  std::vector<int> side_;
};

}  // namespace swarmrl::env
