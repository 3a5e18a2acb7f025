// The re-planner on hand-made views: a UAV became inactive, the wind or a
// condition changed, cells are already visited. Every plan must keep the
// UAVs apart, plan every unvisited cell, and cover what is left.
#include "env/replan_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <string>
#include <vector>

#include "env/region_partition.h"
#include "env/rng.h"
#include "tests/common/grid_fill.h"

namespace swarmrl::env {
namespace {

SwarmView make_view(int width, int height, std::vector<int> positions) {
  SwarmView v;
  v.width = width;
  v.height = height;
  v.obstacle.assign(width * height, 0);
  v.visited.assign(width * height, 0);
  v.position = std::move(positions);
  v.active.assign(v.position.size(), 1);
  v.good.assign(v.position.size(), 1);
  for (int p : v.position) v.visited[p] = 1;
  return v;
}

bool adjacent(int width, int a, int b) {
  return std::abs(a % width - b % width) + std::abs(a / width - b / width) == 1;
}

// Is every cell of region r reachable from `from` inside it?
bool region_connected(const SwarmView& v, const std::vector<int>& region, int r, int from) {
  const int height = static_cast<int>(region.size()) / v.width;
  return testing::reachable_cells(v.width, height, from, [&](int c) { return region[c] == r; }) ==
         std::count(region.begin(), region.end(), r);
}

// The plan's promises: regions partition the free cells among the active
// UAVs, each contiguous and holding its UAV; each walk starts at its UAV,
// steps to a neighbour every step, stays in its region and visits every
// unvisited cell of it; followed together, no two walks meet or swap.
void expect_valid(const SwarmView& v, const SwarmPlan& plan, const std::string& what) {
  SCOPED_TRACE(what);
  const int n = v.num_uavs(), cells = v.width * v.height;
  ASSERT_EQ(plan.region.size(), static_cast<std::size_t>(cells));
  ASSERT_EQ(plan.walk.size(), static_cast<std::size_t>(n));
  for (int c = 0; c < cells; ++c) {
    if (v.obstacle[c]) {
      EXPECT_EQ(plan.region[c], -1) << "obstacle " << c;
      continue;
    }
    ASSERT_GE(plan.region[c], 0) << "free cell " << c << " in no region";
    EXPECT_TRUE(v.active[plan.region[c]]) << "cell " << c << " given to inactive UAV";
  }
  std::vector<bool> covered(cells, false);
  for (int i = 0; i < n; ++i) {
    if (!v.active[i]) {
      EXPECT_TRUE(plan.walk[i].empty()) << "inactive UAV " << i << " has a walk";
      continue;
    }
    EXPECT_EQ(plan.region[v.position[i]], i);
    EXPECT_TRUE(region_connected(v, plan.region, i, v.position[i])) << "region " << i;
    const auto& walk = plan.walk[i];
    ASSERT_FALSE(walk.empty());
    EXPECT_EQ(walk[0], v.position[i]);
    for (std::size_t k = 0; k < walk.size(); ++k) {
      EXPECT_EQ(plan.region[walk[k]], i) << "UAV " << i << " leaves its region at step " << k;
      covered[walk[k]] = true;
      if (k > 0) {
        EXPECT_TRUE(adjacent(v.width, walk[k - 1], walk[k])) << "UAV " << i << " step " << k;
      }
    }
  }
  for (int c = 0; c < cells; ++c) {
    if (!v.obstacle[c] && !v.visited[c]) {
      EXPECT_TRUE(covered[c]) << "unvisited cell " << c << " unplanned";
    }
  }
  // Followed together (each UAV staying at its walk's end), no two UAVs share
  // a cell or swap.
  std::size_t horizon = 0;
  for (const auto& w : plan.walk) horizon = std::max(horizon, w.size());
  const auto at = [&](int i, std::size_t t) {
    return plan.walk[i][std::min(t, plan.walk[i].size() - 1)];
  };
  for (std::size_t t = 1; t < horizon; ++t) {
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (!v.active[i] || !v.active[j]) continue;
        EXPECT_NE(at(i, t), at(j, t)) << "UAVs " << i << "," << j << " meet at t=" << t;
        EXPECT_FALSE(at(i, t) == at(j, t - 1) && at(j, t) == at(i, t - 1)) << "swap at t=" << t;
      }
    }
  }
}

int cell(int width, int x, int y) { return y * width + x; }

TEST(ReplanPlanner, LostUavLeavesEveryUnvisitedCellToTheSurvivor) {
  // 10x10, UAV 1 failed at (7,5); the south half is visited.
  SwarmView v = make_view(10, 10, {cell(10, 3, 4), cell(10, 7, 5)});
  for (int c = 0; c < 50; ++c) v.visited[c] = 1;
  v.obstacle[cell(10, 5, 7)] = 1;
  v.active[1] = 0;
  const SwarmPlan plan = plan_swarm(v);
  expect_valid(v, plan, "one survivor");
  for (int c = 0; c < 100; ++c) {
    if (!v.obstacle[c]) {
      EXPECT_EQ(plan.region[c], 0);
    }
  }
  EXPECT_FALSE(plan.patrol[0]);
  // 49 unvisited cells: at least 49 steps, and no long detours.
  EXPECT_GE(plan.makespan(), 49);
  EXPECT_LE(plan.makespan(), 60);
}

TEST(ReplanPlanner, SurvivorsShareTheRestAndFinishSoonerThanOneAlone) {
  // Three UAVs, UAV 0 lost; the west third is visited.
  SwarmView v = make_view(10, 10, {cell(10, 1, 9), cell(10, 9, 2), cell(10, 4, 0)});
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 3; ++x) v.visited[cell(10, x, y)] = 1;
  }
  v.active[0] = 0;
  const SwarmPlan two = plan_swarm(v);
  expect_valid(v, two, "two survivors");
  EXPECT_FALSE(two.patrol[1]);
  EXPECT_FALSE(two.patrol[2]);
  SwarmView alone = v;
  alone.active[2] = 0;
  const SwarmPlan one = plan_swarm(alone);
  expect_valid(alone, one, "one survivor");
  // 68 unvisited cells left: two UAVs need well under one UAV's time.
  EXPECT_GE(one.makespan(), 68);
  EXPECT_LE(two.makespan(), one.makespan() * 6 / 10);
}

TEST(ReplanPlanner, UavInAVisitedAreaStillTakesAShare) {
  // UAV 0 sits in the visited west half, UAV 1 in the unvisited east half:
  // UAV 0 must not be left patrolling while UAV 1 does all the work.
  SwarmView v = make_view(10, 10, {cell(10, 0, 5), cell(10, 9, 5)});
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 5; ++x) v.visited[cell(10, x, y)] = 1;
  }
  const SwarmPlan plan = plan_swarm(v);
  expect_valid(v, plan, "visited west half");
  EXPECT_FALSE(plan.patrol[0]);
  EXPECT_LE(plan.makespan(), 36);  // 49 cells alone would take >= 49 steps
}

TEST(ReplanPlanner, GoodUavsFlyAlongTheWindBadOnesAcrossAndAShiftReorients) {
  SwarmView v = make_view(10, 10, {cell(10, 0, 3), cell(10, 9, 6)});
  v.good = {1, 0};
  v.wind = {1.0, 0.0};  // east: lanes along x are head/tail legs
  SwarmPlan plan = plan_swarm(v);
  expect_valid(v, plan, "east wind");
  EXPECT_EQ(plan.axis[0], LaneAxis::AlongX);
  EXPECT_EQ(plan.axis[1], LaneAxis::AlongY);
  v.wind = {0.0, -1.0};  // the wind turns south
  plan = plan_swarm(v);
  expect_valid(v, plan, "south wind");
  EXPECT_EQ(plan.axis[0], LaneAxis::AlongY);
  EXPECT_EQ(plan.axis[1], LaneAxis::AlongX);
  v.good = {0, 1};  // UAV 0 wore below good_condition, UAV 1 is good now
  plan = plan_swarm(v);
  expect_valid(v, plan, "conditions crossed");
  EXPECT_EQ(plan.axis[0], LaneAxis::AlongX);
  EXPECT_EQ(plan.axis[1], LaneAxis::AlongY);
}

TEST(ReplanPlanner, LanesOfABadUavAreMostlyCrosswindMoves) {
  SwarmView v = make_view(10, 10, {cell(10, 2, 0), cell(10, 7, 9)});
  v.good = {0, 1};
  v.wind = {0.0, 1.0};  // north: crosswind moves are east-west
  const SwarmPlan plan = plan_swarm(v);
  expect_valid(v, plan, "north wind");
  int cross = 0, moves = 0;
  for (std::size_t k = 1; k < plan.walk[0].size(); ++k, ++moves) {
    cross += plan.walk[0][k] / 10 == plan.walk[0][k - 1] / 10;  // same row: east or west
  }
  ASSERT_GT(moves, 30);
  EXPECT_GT(static_cast<double>(cross) / moves, 0.75);
}

TEST(ReplanPlanner, RegionWithNothingLeftToVisitPatrolsAllOfIt) {
  // Everything is visited but one cell next to UAV 1: UAV 0 patrols its region.
  SwarmView v = make_view(6, 6, {cell(6, 0, 0), cell(6, 5, 5)});
  std::fill(v.visited.begin(), v.visited.end(), 1);
  v.visited[cell(6, 5, 4)] = 0;
  const SwarmPlan plan = plan_swarm(v);
  expect_valid(v, plan, "one cell left");
  EXPECT_EQ(plan.region[cell(6, 5, 4)], 1);
  EXPECT_TRUE(plan.patrol[0]);
  EXPECT_FALSE(plan.patrol[1]);
  EXPECT_EQ(plan.makespan(), 1);
  // The patrol tours the whole region, so it spreads its visits.
  std::vector<bool> seen(36, false);
  for (int c : plan.walk[0]) seen[c] = true;
  for (int c = 0; c < 36; ++c) {
    if (plan.region[c] == 0) {
      EXPECT_TRUE(seen[c]) << c;
    }
  }
}

TEST(ReplanPlanner, WalledInUavGetsItsCellAlone) {
  // UAV 0 in the corner, UAVs 1 and 2 on both its neighbours.
  SwarmView v = make_view(5, 5, {cell(5, 0, 0), cell(5, 1, 0), cell(5, 0, 1)});
  const SwarmPlan plan = plan_swarm(v);
  expect_valid(v, plan, "walled in");
  EXPECT_EQ(plan.walk[0].size(), 1u);
}

TEST(ReplanPlanner, NoActiveUavNoPlan) {
  SwarmView v = make_view(4, 4, {0, 15});
  v.active = {0, 0};
  const SwarmPlan plan = plan_swarm(v);
  EXPECT_TRUE(plan.walk[0].empty());
  EXPECT_TRUE(plan.walk[1].empty());
  EXPECT_EQ(plan.makespan(), 0);
}

// Random mid-mission views: obstacles keeping the free space connected,
// visited cells, UAVs anywhere, some inactive, random conditions and winds.
TEST(ReplanPlanner, RandomMidMissionViewsGiveValidPlans) {
  Rng rng(2024);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int w = 4 + static_cast<int>(rng.uniform_int(7)),
              h = 4 + static_cast<int>(rng.uniform_int(7));
    const int n = 1 + static_cast<int>(rng.uniform_int(4));
    SwarmView v = make_view(w, h, {});
    for (int k = 0; k < w * h / 10; ++k) {
      const int c = static_cast<int>(rng.uniform_int(w * h));
      v.obstacle[c] = 1;
      std::vector<int> free_region(w * h, 0);
      for (int d = 0; d < w * h; ++d) free_region[d] = v.obstacle[d] ? -1 : 0;
      int first = 0;
      while (v.obstacle[first]) ++first;
      if (!region_connected(v, free_region, 0, first)) v.obstacle[c] = 0;
    }
    const double visited_share = rng.uniform01();
    for (int c = 0; c < w * h; ++c)
      v.visited[c] = !v.obstacle[c] && rng.uniform01() < visited_share;
    while (static_cast<int>(v.position.size()) < n) {
      const int c = static_cast<int>(rng.uniform_int(w * h));
      if (v.obstacle[c] || std::find(v.position.begin(), v.position.end(), c) != v.position.end())
        continue;
      v.position.push_back(c);
      v.visited[c] = 1;
      v.active.push_back(rng.uniform01() < 0.75);
      v.good.push_back(rng.uniform01() < 0.5);
    }
    if (std::count(v.active.begin(), v.active.end(), 1) == 0)
      v.active[0] = 1;  // see NoActiveUavNoPlan
    const double angle = 6.283185307179586 * rng.uniform01();
    v.wind = {std::cos(angle), std::sin(angle)};
    expect_valid(v, plan_swarm(v), "trial " + std::to_string(trial));
    if (::testing::Test::HasFailure()) break;
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

}  // namespace
}  // namespace swarmrl::env
