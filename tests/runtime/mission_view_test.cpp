// runtime/monitor/mission_view.h: the grid `swarmrl monitor --mission` draws
// from a mission state.
#include "runtime/monitor/mission_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

namespace swarmrl::process {
namespace {

// A 4 x 3 field (index y * 4 + x), two obstacles, four of ten free cells
// visited; UAV 0 active at (3,0), UAV 1 lost at (1,1), UAV 2 crashed
// (inactive, not lost) at (2,2).
transport::MissionState state(const std::string& mission) {
  transport::MissionState s;
  s.run_id = mission;
  s.episode = 3;
  s.step = 12;
  s.width = 4;
  s.height = 3;
  s.visits = {1,  0, -1, 2,   // y = 0
              0,  3, 0,  0,   // y = 1
              -1, 0, 1,  0};  // y = 2
  s.x = {3, 1, 2};
  s.y = {0, 1, 2};
  s.active = {1, 0, 0};
  s.conditions = {83, 40, 100};
  s.lost = {0, 1, 0};
  s.wind_x = 0.5;
  s.wind_y = -1.0;
  s.phase = transport::MissionPhase::flying;
  return s;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(MissionViewTest, DrawsObstaclesVisitedCellsAndUavsNorthOnTop) {
  MissionView v("m1");
  v.on_state(state("m1"));
  ASSERT_TRUE(v.has_state());
  EXPECT_EQ(v.visited_cells(), 4);
  EXPECT_EQ(v.free_cells(), 10);
  const std::string text = v.render();
  EXPECT_TRUE(has(text,
                  "mission m1: episode 3, step 12, flying, coverage 0.40 (4/10 free cells), "
                  "wind (0.50, -1.00)\n"))
      << text;
  // Rows from y = 2 down to y = 0, a space before each cell, x under them.
  EXPECT_TRUE(has(text,
                  "   2  # . x .\n"
                  "   1  . x . .\n"
                  "   0  : . # 0\n"
                  "      0 1 2 3\n"))
      << text;
  EXPECT_TRUE(has(text, "  uav 0  at (3,0)  condition 0.83  active\n")) << text;
  EXPECT_TRUE(has(text, "  uav 1  at (1,1)  condition 0.40  lost\n")) << text;
  EXPECT_TRUE(has(text, "  uav 2  at (2,2)  condition 1.00  inactive\n")) << text;
  EXPECT_FALSE(has(text, "ignored")) << text;
}

TEST(MissionViewTest, WaitsForItsMissionAndIgnoresOthersAndBrokenStates) {
  MissionView v("m1");
  EXPECT_EQ(v.render(), "waiting for mission 'm1' (no mission state yet)\n");
  v.on_state(state("m2"));  // another mission's
  EXPECT_FALSE(v.has_state());
  EXPECT_TRUE(has(v.render(), "waiting for mission 'm1'")) << v.render();

  v.on_state(state("m1"));
  auto broken = state("m1");
  broken.visits.pop_back();  // 11 cells for a 4 x 3 field
  broken.step = 13;
  v.on_state(broken);
  auto short_uavs = state("m1");
  short_uavs.conditions.pop_back();  // 2 conditions for 3 UAVs
  short_uavs.step = 14;
  v.on_state(short_uavs);
  EXPECT_EQ(v.ignored(), 3u);
  const std::string text = v.render();
  EXPECT_TRUE(has(text, "step 12,")) << text;  // the last good state stays
  EXPECT_TRUE(has(text, "3 state(s) ignored")) << text;
}

TEST(MissionViewTest, AnActiveUavIsDrawnOverALostOnesLastCell) {
  MissionView v("m1");
  auto s = state("m1");
  s.x = {1, 1, 2};  // UAV 0 flies where UAV 1 was lost
  s.y = {1, 1, 2};
  s.lost.clear();  // no lost flags: none lost, UAV 1 merely inactive
  s.phase = transport::MissionPhase::finished;
  v.on_state(s);
  const std::string text = v.render();
  EXPECT_TRUE(has(text, "   1  . 0 . .\n")) << text;
  EXPECT_TRUE(has(text, "   0  : . # :\n")) << text;  // (3,0) is visited, no UAV there now
  EXPECT_TRUE(has(text, "  uav 1  at (1,1)  condition 0.40  inactive\n")) << text;
  EXPECT_TRUE(has(text, ", finished, coverage 0.40")) << text;
}

TEST(MissionViewTest, NoFreeCellsGiveCoverageZeroNotNaN) {
  MissionView v("m1");
  auto s = state("m1");
  s.visits.assign(12, -1);
  s.x = {0};
  s.y = {0};
  s.active = {1};
  s.conditions = {50};
  s.lost = {0};
  v.on_state(s);
  const std::string text = v.render();
  EXPECT_TRUE(has(text, "coverage 0.00 (0/0 free cells)")) << text;
  EXPECT_TRUE(has(text, "   0  0 # # #\n")) << text;
}

// The largest swarm on the largest grid: every UAV drawn with a character of
// its own (none of them a cell marker), named in the list under the grid.
TEST(MissionViewTest, SixtyFourUavsEachDrawnWithItsOwnCharacter) {
  transport::MissionState s;
  s.run_id = "big";
  s.width = 64;
  s.height = 64;
  s.visits.assign(64 * 64, 0);
  for (int i = 0; i < 64; ++i) {
    s.x.push_back(i);  // UAV i on the diagonal (i, i)
    s.y.push_back(i);
    s.active.push_back(1);
    s.conditions.push_back(50);
  }
  s.lost.assign(64, 0);
  MissionView v("big");
  v.on_state(s);
  const std::string text = v.render();
  // Row y holds one UAV at column y: the character after "y " + 2 * x spaces.
  std::string seen;
  std::istringstream rows(text);
  std::string row;
  std::getline(rows, row);  // the heading
  for (int y = 63; y >= 0; --y) {
    ASSERT_TRUE(std::getline(rows, row)) << y;
    const char c = row.at(5 + 2 * static_cast<std::size_t>(y) + 1);
    EXPECT_EQ(std::string("#.:x").find(c), std::string::npos) << "UAV " << y << " drawn as " << c;
    seen += c;
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(std::unique(seen.begin(), seen.end()), seen.end()) << "two UAVs share a character";
  EXPECT_TRUE(has(text, "  uav 9  at (9,9)  condition 0.50  active\n")) << text;
  EXPECT_TRUE(has(text, "  uav 10 (A)  at (10,10)  condition 0.50  active\n")) << text;
  EXPECT_TRUE(has(text, "  uav 63 (@)  at (63,63)  condition 0.50  active\n")) << text;
  EXPECT_TRUE(has(text, "0-9 A-Z a-z + = @ UAV (list below)")) << text;
}

}  // namespace
}  // namespace swarmrl::process
