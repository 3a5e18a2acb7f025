// plan_lanes on hand-made regions: the walk starts at the start cell, steps
// between 4-adjacent cells, never leaves the region, covers all of it, and is
// the shortest of the four lane orders.
#include "env/lane_planner.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <string>
#include <vector>

namespace swarmrl::env {
namespace {

// A region drawn row by row, top row (largest y) first: '#' in the region,
// '.' outside (obstacle or another UAV's region).
struct Region {
  int width = 0, height = 0;
  std::vector<bool> cells;
};

Region draw(const std::vector<std::string>& rows) {
  Region r{static_cast<int>(rows[0].size()), static_cast<int>(rows.size()), {}};
  r.cells.assign(static_cast<std::size_t>(r.width * r.height), false);
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) r.cells[y * r.width + x] = rows[r.height - 1 - y][x] == '#';
  }
  return r;
}

int cell(const Region& r, int x, int y) { return y * r.width + x; }

// The properties every walk must have.
void expect_valid_walk(const Region& r, int start, const std::vector<int>& walk) {
  ASSERT_FALSE(walk.empty());
  EXPECT_EQ(walk.front(), start);
  std::set<int> covered;
  for (std::size_t k = 0; k < walk.size(); ++k) {
    const int c = walk[k];
    ASSERT_GE(c, 0);
    ASSERT_LT(c, r.width * r.height);
    EXPECT_TRUE(r.cells[c]) << "step " << k << " leaves the region at cell " << c;
    covered.insert(c);
    if (k > 0) {
      const int p = walk[k - 1];
      const int manhattan =
          std::abs(c % r.width - p % r.width) + std::abs(c / r.width - p / r.width);
      EXPECT_EQ(manhattan, 1) << "step " << k << ": " << p << " -> " << c;
    }
  }
  for (int c = 0; c < r.width * r.height; ++c) {
    if (r.cells[c]) {
      EXPECT_EQ(covered.count(c), 1u) << "cell " << c << " never visited";
    }
  }
}

TEST(LanePlanner, OpenRectangleIsOneBoustrophedonWithoutRevisits) {
  const Region r = draw({"####", "####", "####"});
  for (const LaneAxis axis : {LaneAxis::AlongX, LaneAxis::AlongY}) {
    const std::vector<int> walk = plan_lanes(r.width, r.height, r.cells, cell(r, 0, 0), axis);
    expect_valid_walk(r, cell(r, 0, 0), walk);
    EXPECT_EQ(walk.size(), 12u) << "a corner start covers a rectangle visiting each cell once";
  }
}

TEST(LanePlanner, LanesRunAlongTheChosenAxis) {
  const Region r = draw({"###", "###"});
  // From (0, 0): row y=0 eastwards, then row y=1 westwards.
  EXPECT_EQ(plan_lanes(r.width, r.height, r.cells, 0, LaneAxis::AlongX),
            (std::vector<int>{0, 1, 2, 5, 4, 3}));
  // From (0, 0): column x=0 northwards, x=1 southwards, x=2 northwards.
  EXPECT_EQ(plan_lanes(r.width, r.height, r.cells, 0, LaneAxis::AlongY),
            (std::vector<int>{0, 3, 4, 1, 2, 5}));
}

TEST(LanePlanner, ChoosesTheShortestOfTheFourOrders) {
  // 3x3 open, start (1, 2), the middle of the north row. By hand, rows as
  // lanes (cells y*3+x):
  //   south row first, eastwards: 7 4 1 0 1 2 5 4 3 6 7 8   (12 cells)
  //   south row first, westwards: 7 4 1 2 1 0 3 4 5 8 7 6   (12)
  //   north row first, eastwards: 7 6 7 8 5 4 3 0 1 2       (10)
  //   north row first, westwards: 7 8 7 6 3 4 5 2 1 0       (10, found later)
  // 10 is the least any walk can do: 3x3 has 5 cells of the corners' colour
  // and 4 of the start's, so a 9-cell walk from the start cannot exist.
  const Region r = draw({"###", "###", "###"});
  const std::vector<int> walk =
      plan_lanes(r.width, r.height, r.cells, cell(r, 1, 2), LaneAxis::AlongX);
  expect_valid_walk(r, cell(r, 1, 2), walk);
  EXPECT_EQ(walk, (std::vector<int>{7, 6, 7, 8, 5, 4, 3, 0, 1, 2}));
  // Columns as lanes: the first order (west column first, northwards) already
  // walks 10 cells, 7 4 1 0 3 6 7 8 5 2, and no later order is shorter.
  const std::vector<int> columns =
      plan_lanes(r.width, r.height, r.cells, cell(r, 1, 2), LaneAxis::AlongY);
  expect_valid_walk(r, cell(r, 1, 2), columns);
  EXPECT_EQ(columns, (std::vector<int>{7, 4, 1, 0, 3, 6, 7, 8, 5, 2}));
}

TEST(LanePlanner, DetoursAroundCellsOutsideTheRegion) {
  // A ring around an excluded centre, cut in the south: every middle lane is
  // interrupted and the walk must go round inside the region.
  const Region r = draw({"#####", "#...#", "#...#", "#...#", "##.##"});
  for (const LaneAxis axis : {LaneAxis::AlongX, LaneAxis::AlongY}) {
    for (const int start : {cell(r, 0, 0), cell(r, 1, 0), cell(r, 4, 4), cell(r, 0, 2)}) {
      SCOPED_TRACE("start " + std::to_string(start));
      expect_valid_walk(r, start, plan_lanes(r.width, r.height, r.cells, start, axis));
    }
  }
}

TEST(LanePlanner, IrregularRegionIsCoveredFromEveryStart) {
  const Region r = draw({"##..##", "######", "#.##.#", "###..#", "..####"});
  for (const LaneAxis axis : {LaneAxis::AlongX, LaneAxis::AlongY}) {
    for (int start = 0; start < r.width * r.height; ++start) {
      if (!r.cells[start]) continue;
      SCOPED_TRACE("start " + std::to_string(start));
      const std::vector<int> walk = plan_lanes(r.width, r.height, r.cells, start, axis);
      expect_valid_walk(r, start, walk);
    }
  }
}

TEST(LanePlanner, SingleCellRegionIsJustTheStart) {
  const Region r = draw({"...", ".#.", "..."});
  EXPECT_EQ(plan_lanes(r.width, r.height, r.cells, 4, LaneAxis::AlongX), (std::vector<int>{4}));
}

// The generalised API the replanning planner uses.
bool adjacent(int width, int a, int b) {
  return std::abs(a % width - b % width) + std::abs(a / width - b / width) == 1;
}

TEST(LanePlanner, TargetsAloneAreCoveredCrossingTheRestOfTheRegion) {
  // 6x6 region = all but column 5; targets: the rows 4 and 5 (north), start
  // at (0,0): the walk must cross the south to reach them.
  std::vector<bool> region(36, true), targets(36, false);
  for (int y = 0; y < 6; ++y) region[y * 6 + 5] = false;
  for (int c = 24; c < 36; ++c) targets[c] = region[c];
  const std::vector<int> walk = plan_lanes(6, 6, region, targets, 0, LaneAxis::AlongX);
  ASSERT_FALSE(walk.empty());
  EXPECT_EQ(walk[0], 0);
  std::vector<bool> seen(36, false);
  for (std::size_t k = 0; k < walk.size(); ++k) {
    EXPECT_TRUE(region[walk[k]]) << walk[k];
    seen[walk[k]] = true;
    if (k > 0) {
      EXPECT_TRUE(adjacent(6, walk[k - 1], walk[k])) << k;
    }
  }
  for (int c = 0; c < 36; ++c) {
    if (targets[c]) {
      EXPECT_TRUE(seen[c]) << c;
    }
  }
  // 4 steps north, then 10 targets in two lanes of 5 (9 more steps) at best.
  EXPECT_EQ(walk.size() - 1, 13u);
  // Covering the whole region instead takes at least its 30 cells.
  EXPECT_GE(plan_lanes(6, 6, region, 0, LaneAxis::AlongX).size(), 30u);
}

TEST(LanePlanner, NoTargetsIsTheStartAlone) {
  const std::vector<bool> region(9, true), targets(9, false);
  EXPECT_EQ(plan_lanes(3, 3, region, targets, 4, LaneAxis::AlongY), std::vector<int>{4});
}

}  // namespace
}  // namespace swarmrl::env
