// The renderer's reading of the dynamics in an episode log and what its
// gnuplot scripts draw for them (docs/environment.md "Dynamics"), on a
// hand-made log: UAV 1 wears out in step 2, the wind turns after step 1.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "app/render/episode_render.h"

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

}  // namespace
