// `baseline-replan`, the strongest classical comparator: baseline-wind's
// pre-divided, wind-aware plan (replan_planner.h), made again from where the
// UAVs are whenever what they observe invalidates it:
//   a UAV is no longer active (crashed or failed): its unvisited cells are
//     divided among the others;
//   the wind's axis changes: lanes are re-oriented;
//   a UAV's condition crosses good_condition: the legs along the wind go to
//     the UAVs that are good now;
//   a UAV reached the end of its walk while cells are left: the rest is
//     re-divided so it takes a share instead of flying back and forth;
//   a UAV is not where its walk says (after a forced move, below).
// It reads only observable state (SwarmView), never the env's hidden
// wear-out thresholds or failure and wind-shift schedules. A UAV whose region
// is one cell (walled in by others) cannot follow a walk; it takes the first
// move that crashes into nothing (a "forced move"), and the plan is made again.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "env/policy.h"
#include "env/replan_planner.h"

namespace swarmrl::env {

enum class ReplanReason { Start, UavLost, WindShift, Condition, WalkDone, OffPlan };
constexpr int kReplanReasons = 6;

// The observable state of the env's swarm, written into `view` (its vectors
// are reused: no allocation once sized).
void observe_swarm(const CoverageEnv& env, SwarmView& view);

class ReplanPolicy final : public Policy {
 public:
  void begin_episode(const CoverageEnv& env) override;
  void act(const CoverageEnv& env, const float* obs, std::int32_t* actions) override;

  // The same from a view (what begin_episode/act observe from the env).
  void begin_episode(const SwarmView& view);
  void act(const SwarmView& view, std::int32_t* actions);

  const SwarmPlan& plan() const { return plan_; }
  // Plans made this episode for `reason` (Start: 1 after begin_episode).
  int replans(ReplanReason reason) const { return replans_[static_cast<int>(reason)]; }
  // Moves this episode that did not follow a walk (walled-in UAVs).
  int forced_moves() const { return forced_moves_; }

 private:
  // The first reason the current plan no longer holds for `view`, or Start
  // if it still holds.
  ReplanReason invalidated(const SwarmView& view) const;
  void replan(const SwarmView& view, ReplanReason reason);

  SwarmView view_;
  SwarmPlan plan_;
  std::vector<int> cursor_;  // per UAV: index of its current cell in its walk
  std::vector<std::uint8_t> planned_active_, planned_good_;
  LaneAxis planned_wind_axis_ = LaneAxis::AlongX;
  std::vector<int> next_;  // per UAV: the cell it moves to this step (-1: none)
  std::array<int, kReplanReasons> replans_{};
  int forced_moves_ = 0;
};

}  // namespace swarmrl::env
