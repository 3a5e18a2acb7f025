// The re-planner of `baseline-replan`: from what the UAVs observe at some step
// (obstacles, which free cells are visited, the active UAVs' cells, which of
// them are good, the wind), a fresh pre-divided plan for the rest of the
// mission. The free cells are split into one contiguous region per active UAV
// holding its current cell (region_partition.h, weighted so that unvisited
// cells count more than visited ones); each UAV covers the unvisited cells of
// its region in lanes (lane_planner.h): good UAVs along the wind axis, bad ones
// across it, as baseline-wind does. Boundary cells then move between regions
// while that shortens the longest walk (the mission ends when the last walk
// does). Regions are disjoint and walks never leave their region, so two UAVs
// following their walks never meet.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "env/lane_planner.h"

namespace swarmrl::env {

// What the plan is made from: only observable quantities, never the env's
// hidden wear-out thresholds or failure and wind-shift schedules.
struct SwarmView {
  int width = 0, height = 0;
  std::vector<std::uint8_t> obstacle;  // per cell
  std::vector<std::uint8_t> visited;   // per cell: visit count >= 1
  std::vector<int> position;           // cell per UAV
  std::vector<std::uint8_t> active;    // per UAV
  std::vector<std::uint8_t> good;      // per UAV: condition >= good_condition
  std::array<double, 2> wind{1.0, 0.0};

  int num_uavs() const { return static_cast<int>(position.size()); }
};

// The axis of lanes along the wind (the larger wind component's axis) and
// across it.
LaneAxis wind_axis(std::array<double, 2> wind);
LaneAxis cross_axis(std::array<double, 2> wind);

struct SwarmPlan {
  std::vector<int> region;             // per cell: UAV index, -1 obstacle
  std::vector<std::vector<int>> walk;  // per UAV: its cell first; empty if inactive
  std::vector<LaneAxis> axis;          // per UAV
  std::vector<std::uint8_t> patrol;    // per UAV: no unvisited cell in its region;
                                       // the walk tours the whole region instead
  // Steps until the last unvisited cell is reached if every UAV follows its walk.
  int makespan() const;
};

// Plans the rest of the mission. Each active UAV's walk starts at its cell,
// moves one 4-neighbour a step, stays in its region and visits every
// unvisited cell of it; every unvisited free cell reachable from an active
// UAV is in some active UAV's region. A region of a single cell (a UAV walled
// in by others) gets the walk {cell}: it cannot be followed.
SwarmPlan plan_swarm(const SwarmView& view);

}  // namespace swarmrl::env
