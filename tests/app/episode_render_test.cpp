// The renderer's reading of the dynamics in an episode log and what its
// gnuplot scripts draw for them (docs/environment.md "Dynamics"), on a
// hand-made log: UAV 1 wears out in step 2, the wind turns after step 1.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>

#include "app/render/episode_render.h"
#include "app/render/frame_layout.h"

namespace {

using swarmrl::cli::EpisodeTrace;

// 3x3, obstacle in the middle; UAV 0 (good) from (0,0), UAV 1 (bad) from (2,2).
const char* kLog =
    R"({"type":"episode","episode":0,"seed":7,"scenario":{"width":3,"height":3,"num_uavs":2,"good_condition":0.5},)"
    R"("obstacles":[[1,1]],"starts":[[0,0],[2,2]],"conditions":[0.9,0.3],"wind":[1,0],)"
    R"("thresholds":[0,0.25],"sudden_failure":[],"wind_shift":[1,0,1]})"
    "\n"
    R"({"type":"step","t":1,"actions":[0,3],"positions":[[0,1],[1,2]],"active":[true,true],)"
    R"("rewards":[0,0],"crashed":[false,false],"conditions":[0.89,0.28],"failed":[false,false]})"
    "\n"
    R"({"type":"step","t":2,"actions":[0,1],"positions":[[0,2],[2,2]],"active":[true,false],)"
    R"("rewards":[0,0],"crashed":[false,false],"conditions":[0.88,0.24],"failed":[false,true]})"
    "\n"
    R"({"type":"step","t":3,"actions":[1,-1],"positions":[[1,2],[2,2]],"active":[true,false],)"
    R"("rewards":[0,0],"crashed":[false,false],"conditions":[0.87,0.24],"failed":[false,false]})"
    "\n"
    R"({"type":"end","reason":"MAX_STEPS","steps":3,"return":0,"coverage":0.75,"failed":[false,true]})"
    "\n";

EpisodeTrace trace(const std::string& text = kLog) {
  std::istringstream in(text);
  return swarmrl::cli::read_episode(in, 0, "hand.jsonl");
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(EpisodeRender, ReadsTheDynamicsOfALog) {
  const EpisodeTrace t = trace();
  ASSERT_EQ(t.steps.size(), 3u);
  EXPECT_EQ(t.failure_step(0), 0);
  EXPECT_EQ(t.failure_step(1), 2);
  EXPECT_EQ(t.failure_cause(1, 2), "wear-out");  // 0.24 < threshold 0.25
  EXPECT_FALSE(t.wind_shifted(0));
  EXPECT_TRUE(t.wind_shifted(1));
  // The failing UAV moved in its failure step; after it, it does not move.
  EXPECT_TRUE(t.moved(1, 2));
  EXPECT_FALSE(t.moved(1, 3));
  EXPECT_DOUBLE_EQ(t.steps[1].conditions[1], 0.24);
}

TEST(EpisodeRender, MarksTheFailureWhereAndWhenItHappened) {
  const std::string png = swarmrl::cli::png_script(trace(), "/tmp/x.png");
  // The label at the cell it failed in (2,2), the diamond (pt 12) there, no crash marker.
  EXPECT_NE(png.find("UAV 1 failed, step 2 (wear-out)\" at 2,1.38"), std::string::npos) << png;
  EXPECT_NE(png.find("failure (not a crash)"), std::string::npos);
  EXPECT_EQ(count(png, "UAV 1 failed"), 1);
  // Conditions in the legend: start -> now.
  EXPECT_NE(png.find("UAV 1 (condition 0.30 -> 0.24, bad)"), std::string::npos) << png;
  // Its last move counts: cell (2,2) visited twice (start + step 2).
  EXPECT_NE(png.find("set label \"2\" at 2.3,2.28"), std::string::npos) << png;
}

TEST(EpisodeRender, MarksTheWindShiftFromItsStep) {
  const std::string png = swarmrl::cli::png_script(trace(), "/tmp/x.png");
  EXPECT_NE(png.find("title 'wind, steps 1-1'"), std::string::npos) << png;
  EXPECT_NE(png.find("title 'wind from step 2'"), std::string::npos) << png;
  EXPECT_NE(png.find("title 'UAVs at the wind shift'"), std::string::npos) << png;
  // New wind (0,1): the top border's arrows point north (dx 0, dy 0.8).
  EXPECT_NE(png.find("\n0 2.7 0 0.8\n"), std::string::npos) << png;
  // Step by step: frames 1..3 show the new wind, frame 0 does not; the failure from frame 2.
  const std::string gif = swarmrl::cli::gif_script(trace(), "/tmp/x.gif");
  EXPECT_EQ(count(gif, "title 'wind from step 2'"), 3);
  EXPECT_EQ(count(gif, "title 'wind'"), 1);
  EXPECT_EQ(count(gif, "UAV 1 failed, step 2"), 2);
}

TEST(EpisodeRender, AStaticLogDrawsNoDynamics) {
  std::string text = kLog;
  text.replace(text.find("\"wind_shift\":[1,0,1]"), 20, "\"wind_shift\":[]");
  for (auto p = text.find("\"failed\":[false,true]"); p != std::string::npos;
       p = text.find("\"failed\":[false,true]")) {
    text.replace(p, 21, "\"failed\":[false,false]");
  }
  const std::string png = swarmrl::cli::png_script(trace(text), "/tmp/x.png");
  EXPECT_EQ(png.find("failed"), std::string::npos);
  EXPECT_EQ(png.find("wind from step"), std::string::npos);
  EXPECT_NE(png.find("title 'wind'"), std::string::npos);
}

TEST(EpisodeRender, AnExternalFailureIsNamedAndMovesNothing) {
  std::string text = kLog;
  text.replace(text.find("\"actions\":[0,1]"), 15, "\"actions\":[0,-1]");
  text.replace(text.find("\"positions\":[[0,2],[2,2]]"), 25, "\"positions\":[[0,2],[1,2]]");
  const EpisodeTrace t = trace(text);
  EXPECT_FALSE(t.moved(1, 2));
  EXPECT_EQ(t.failure_cause(1, 2), "external");
}

// A hand-made log of `n` UAVs on a side x side grid, one step: UAV k starts at
// (k, 0) and moves north; UAV 0 is bad and fails in the step.
std::string swarm_log(int side, int n) {
  std::string starts, conditions, actions, positions, active, crashed, failed;
  for (int k = 0; k < n; ++k) {
    const std::string sep = k == 0 ? "" : ",";
    starts += sep + "[" + std::to_string(k) + ",0]";
    conditions += sep + (k == 0 ? "0.3" : "0.9");
    actions += sep + "0";
    positions += sep + "[" + std::to_string(k) + ",1]";
    active += sep + (k == 0 ? "false" : "true");
    crashed += sep + "false";
    failed += sep + (k == 0 ? "true" : "false");
  }
  const std::string s = std::to_string(side);
  return R"({"type":"episode","episode":0,"seed":1,"scenario":{"width":)" + s + R"(,"height":)" +
         s + R"(,"num_uavs":)" + std::to_string(n) +
         R"(,"good_condition":0.5},"obstacles":[],"starts":[)" + starts + R"(],"conditions":[)" +
         conditions + R"(],"wind":[1,0]})" + "\n" + R"({"type":"step","t":1,"actions":[)" +
         actions + R"(],"positions":[)" + positions + R"(],"active":[)" + active +
         R"(],"crashed":[)" + crashed + R"(],"failed":[)" + failed + "]}\n" +
         R"({"type":"end","reason":"MAX_STEPS","steps":1,"return":0,"coverage":0.1})" + "\n";
}

TEST(EpisodeRender, ALargeSwarmOnALargeGridStaysLegible) {
  const std::string png = swarmrl::cli::png_script(trace(swarm_log(64, 64)), "/tmp/x.png");
  // The legend below the map in columns, each UAV's number at its start.
  EXPECT_NE(png.find("set key below center vertical maxrows 22 "), std::string::npos) << png;
  EXPECT_NE(png.find("set label \"63\" at 63,0 center offset 0,0.9"), std::string::npos);
  // Cells too small for counts: none written; a label every 5 cells.
  EXPECT_EQ(png.find("tc rgb '#6a4a20'"), std::string::npos);
  EXPECT_NE(png.find("set xtics 0,5,63 scale 0"), std::string::npos);
  // The failure in UAV 0's short legend entry, not as a label on the map.
  EXPECT_NE(png.find("title '0 bad 0.30, failed 1 failure'"), std::string::npos) << png;
  EXPECT_EQ(png.find("UAV 0 failed"), std::string::npos);
  // Bad UAVs dashed, good ones solid.
  EXPECT_NE(png.find("dt 2 pt 5"), std::string::npos);
  EXPECT_NE(png.find("dt 1 pt 7"), std::string::npos);
  std::smatch size;
  ASSERT_TRUE(std::regex_search(png, size, std::regex("pngcairo size (\\d+),(\\d+)")));
  EXPECT_GE(std::stoi(size[1]), 3 * 440);  // three legend columns
  EXPECT_GT(std::stoi(size[2]), 1200);
}

TEST(EpisodeRender, TheFrameScalesBetweenItsBounds) {
  using swarmrl::cli::FrameLayout;
  const FrameLayout small = swarmrl::cli::frame_layout(10, 10, 2, 1, 1.0);
  EXPECT_EQ(small.cell_px, FrameLayout::kMaxCellPx);
  EXPECT_TRUE(small.counts);
  EXPECT_FALSE(small.compact);
  EXPECT_EQ(small.tic_step, 1);
  EXPECT_EQ(small.width_px, 1000);  // the paper-sized picture, as before
  EXPECT_EQ(small.height_px, 820);
  const FrameLayout large = swarmrl::cli::frame_layout(64, 64, 64, 1, 1.0);
  EXPECT_GE(large.cell_px, FrameLayout::kMinCellPx);
  EXPECT_LT(large.cell_px, FrameLayout::kCountsCellPx);
  EXPECT_FALSE(large.counts);
  EXPECT_TRUE(large.compact);
  EXPECT_GT(large.margin, small.margin);  // room for visible wind arrows
  EXPECT_LT(large.line_width, small.line_width);
  // A 1x64 strip: cells by its long side; 9 UAVs is already a large swarm.
  const FrameLayout strip = swarmrl::cli::frame_layout(1, 64, 9, 1, 1.0);
  EXPECT_EQ(strip.cell_px, large.cell_px);
  EXPECT_TRUE(strip.compact);
  EXPECT_EQ(strip.key_rows, 10);
  const FrameLayout gif = swarmrl::cli::frame_layout(64, 64, 64, 1, 0.9);
  EXPECT_LT(gif.width_px, large.width_px);
}

}  // namespace
