// partition_regions on hand-made grids: one region per start holding it,
// obstacles in none, every free cell in one, each region 4-connected, sizes
// within one cell of each other where the grid allows it.
#include "env/region_partition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/common/grid_fill.h"

namespace swarmrl::env {
namespace {

// A grid drawn row by row, top row (largest y) first: 'X' an obstacle, '.'
// free, a digit k the start of region k.
struct Grid {
  int width = 0, height = 0;
  std::vector<std::uint8_t> obstacle;
  std::vector<int> starts;
};

Grid draw(const std::vector<std::string>& rows) {
  Grid g{static_cast<int>(rows[0].size()), static_cast<int>(rows.size()), {}, {}};
  g.obstacle.assign(static_cast<std::size_t>(g.width * g.height), 0);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const char ch = rows[g.height - 1 - y][x];
      const int c = y * g.width + x;
      g.obstacle[c] = ch == 'X';
      if (ch >= '0' && ch <= '9') {
        const auto k = static_cast<std::size_t>(ch - '0');
        if (g.starts.size() <= k) g.starts.resize(k + 1, -1);
        g.starts[k] = c;
      }
    }
  }
  return g;
}

// Checks every property; returns the region sizes.
std::vector<int> check_partition(const Grid& g) {
  const std::vector<int> region = partition_regions(g.width, g.height, g.obstacle, g.starts);
  const int k = static_cast<int>(g.starts.size());
  EXPECT_EQ(region.size(), g.obstacle.size());
  std::vector<int> sizes(static_cast<std::size_t>(k), 0);
  for (std::size_t c = 0; c < region.size(); ++c) {
    if (g.obstacle[c]) {
      EXPECT_EQ(region[c], -1) << "obstacle cell " << c;
      continue;
    }
    EXPECT_GE(region[c], 0) << "free cell " << c << " in no region (the free space is connected)";
    EXPECT_LT(region[c], k) << "cell " << c;
    if (region[c] >= 0 && region[c] < k) ++sizes[region[c]];
  }
  for (int r = 0; r < k; ++r) {
    EXPECT_EQ(region[g.starts[r]], r) << "start of region " << r;
    EXPECT_EQ(testing::reachable_cells(g.width, g.height, g.starts[r],
                                       [&](int c) { return region[c] == r; }),
              sizes[r])
        << "region " << r << " is not connected";
  }
  return sizes;
}

void expect_balanced(const std::vector<int>& sizes) {
  const auto [lo, hi] = std::minmax_element(sizes.begin(), sizes.end());
  EXPECT_LE(*hi - *lo, 1) << "sizes " << ::testing::PrintToString(sizes);
}

TEST(RegionPartition, OneStartTakesEveryFreeCell) {
  const Grid g = draw({"..X.", ".XX.", "0..."});
  EXPECT_EQ(check_partition(g), std::vector<int>{9});
}

TEST(RegionPartition, TwoCornersOfAnOpenGridSplitInHalves) {
  const Grid g = draw({"...1", "....", "....", "0..."});
  EXPECT_EQ(check_partition(g), (std::vector<int>{8, 8}));
}

TEST(RegionPartition, FourCornersAroundACentralObstacle) {
  // 24 free cells, 4 regions: 6 each.
  const Grid g = draw({"3...2", ".....", "..X..", ".....", "0...1"});
  EXPECT_EQ(check_partition(g), (std::vector<int>{6, 6, 6, 6}));
}

TEST(RegionPartition, StartsSideBySideStillBalance) {
  // Both starts in one corner: growth alone favours neither, balancing
  // must still end within one cell.
  const Grid g = draw({"......", "..XX..", "..X...", "01...."});
  expect_balanced(check_partition(g));
}

// Five starts crowded along one side, as swarms of many UAVs often start
// (round-robin sides, random cells): greedy growth walls some in and no
// single boundary move frees them (sizes 14 apart before chains of moves and
// the alternative growths existed).
TEST(RegionPartition, StartsCrowdedOnOneSideStillBalance) {
  const Grid g =
      draw({"3.40....", "1...2...", "..X....X", "........", "........", ".....X..", "........"});
  expect_balanced(check_partition(g));
}

TEST(RegionPartition, ObstaclesSplittingTheGridIntoRooms) {
  // Three rooms joined by one-cell doors; odd total (25 free), 3 regions.
  const Grid g = draw({"0..X...", "...X.2.", "..X....", ".......", "XX.XXXX", "1.....X"});
  expect_balanced(check_partition(g));
}

TEST(RegionPartition, ThreeUavsOnANarrowCorridor) {
  const Grid g = draw({"0.......1.2"});
  // Region 2 is walled in by region 1's start: it can hold only x = 9, 10;
  // the nine cells x = 0..8 split between regions 0 and 1 within one cell.
  const std::vector<int> sizes = check_partition(g);
  ASSERT_EQ(sizes.size(), 3u);
  EXPECT_LE(sizes[2], 2);
  EXPECT_LE(std::abs(sizes[0] - sizes[1]), 1) << ::testing::PrintToString(sizes);
}

// The generalised API the replanning planner uses.
long load_of(const std::vector<int>& region, const std::vector<int>& weight, int r) {
  long load = 0;
  for (std::size_t c = 0; c < region.size(); ++c) load += region[c] == r ? weight[c] : 0;
  return load;
}

TEST(RegionPartition, WeightsShiftTheBoundaryTowardsTheHeavyCells) {
  // A 12x1 strip, UAVs at both ends; the west 6 cells weigh 4, the east ones 1.
  const std::vector<std::uint8_t> obstacle(12, 0);
  std::vector<int> weight(12, 1);
  for (int c = 0; c < 6; ++c) weight[c] = 4;
  const std::vector<int> region = partition_regions(12, 1, obstacle, {0, 11}, weight);
  // Unweighted the cut is in the middle; weighted, region 0 holds fewer cells.
  const std::vector<int> even = partition_regions(12, 1, obstacle, {0, 11});
  EXPECT_EQ(std::count(even.begin(), even.end(), 0), 6);
  const long a = load_of(region, weight, 0), b = load_of(region, weight, 1);
  EXPECT_LT(std::count(region.begin(), region.end(), 0), 6);
  // Total 30: no single move lowers the imbalance any more.
  EXPECT_LE(std::abs(a - b), 4) << a << " vs " << b;
  for (int c = 1; c < 12; ++c) EXPECT_GE(region[c], region[c - 1]);  // contiguous
}

TEST(RegionPartition, ZeroWeightCellsStillGetARegion) {
  // 6x6, all cells weigh 0 but a few: every free cell is assigned, regions
  // hold their start, and the loads are balanced.
  std::vector<std::uint8_t> obstacle(36, 0);
  obstacle[14] = 1;
  std::vector<int> weight(36, 0);
  for (int c : {0, 1, 2, 3, 33, 34}) weight[c] = 1;
  const std::vector<int> region = partition_regions(6, 6, obstacle, {5, 30}, weight);
  EXPECT_EQ(region[14], -1);
  EXPECT_EQ(region[5], 0);
  EXPECT_EQ(region[30], 1);
  for (int c = 0; c < 36; ++c) {
    if (!obstacle[c]) {
      EXPECT_GE(region[c], 0) << c;
    }
  }
  EXPECT_LE(std::abs(load_of(region, weight, 0) - load_of(region, weight, 1)), 1);
}

TEST(RegionPartition, ConnectedWithoutFindsCutCells) {
  // Region 0 is a row of three cells (0,1,2) on a 3x2 grid; cell 1 is a cut.
  const std::vector<int> region = {0, 0, 0, 1, 1, 1};
  EXPECT_FALSE(connected_without(3, 2, region, 0, 1, 0));
  EXPECT_TRUE(connected_without(3, 2, region, 0, 2, 0));
  EXPECT_TRUE(connected_without(3, 2, region, 0, 0, 2));
}

}  // namespace
}  // namespace swarmrl::env
