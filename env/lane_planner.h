// Boustrophedon coverage of one region: lanes along a fixed axis, visited in
// order with breadth-first shortest-path detours inside the region (around
// obstacles and other regions), starting from the UAV's start cell. The
// re-planner covers only the region's unvisited cells, crossing visited ones.
#pragma once

#include <vector>

namespace swarmrl::env {

enum class LaneAxis { AlongX, AlongY };  // lanes run east-west / north-south

// in_region[width*height]; returns the walk: cells p0 = start, p1, ... with
// consecutive cells 4-adjacent, every cell in the region, covering it all.
// Of the four lane orders (first lane at either end, first pass in either
// direction) the shortest walk is chosen.
std::vector<int> plan_lanes(int width, int height, const std::vector<bool>& in_region, int start,
                            LaneAxis axis);

// The same covering only the cells of `targets` (within the region): lanes are
// laid over the targets alone, the paths between them cross any region cell.
// No targets: the walk is {start}.
std::vector<int> plan_lanes(int width, int height, const std::vector<bool>& in_region,
                            const std::vector<bool>& targets, int start, LaneAxis axis);

}  // namespace swarmrl::env
