// A fielded mission across test hosts in network namespaces
// (tests/system/mission_hosts.sh): the mission on h1, `swarmrl uav` 0 and 1
// on h2 and h3. A clean mission over Fast DDS and with UAV 1 on Cyclone DDS,
// each equal to the rollout of the same mission; then h3's link cut
// mid-mission: UAV 1 is lost, UAV 0 flies on, everyone ends by itself.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "tests/system/system_run.h"

namespace swarmrl::system_test {
namespace {

struct MissionRun {
  ScriptResult result;
  std::string out;
  std::string events;
  std::string mission_log;            // the mission's stderr, each line "TIME text"
  std::vector<nlohmann::json> lines;  // the episode log
};

MissionRun run_scenario(const std::string& name) {
  MissionRun r;
  r.out = fresh_output_dir("mission-hosts-" + name);
  r.result = run_script("mission_hosts.sh", name + " " SWARMRL_BINARY_DIR "/bin/swarmrl " + r.out);
  r.events = read_text(r.out + "/events.txt");
  r.mission_log = read_text(r.out + "/mission.log");
  std::istringstream in(read_text(r.out + "/mission.jsonl"));
  for (std::string line; std::getline(in, line);) r.lines.push_back(nlohmann::json::parse(line));
  return r;
}

// The time stamp of the first line of `text` that contains `what`; -1 if none.
double time_of(const std::string& text, const std::string& what) {
  const auto at = text.find(what);
  if (at == std::string::npos) return -1;
  const auto begin = text.rfind('\n', at);
  return std::stod(text.substr(begin == std::string::npos ? 0 : begin + 1));
}

bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

// Both UAVs flew every episode (each acted at step 1) and no one was lost;
// the log is the rollout's, byte for byte; all three processes exited 0.
void expect_clean_mission(const MissionRun& r) {
  EXPECT_EQ(r.result.exit_code, 0) << r.result.output;
  const std::string rollout = read_text(r.out + "/rollout.jsonl");
  ASSERT_FALSE(rollout.empty()) << r.result.output;
  EXPECT_EQ(read_text(r.out + "/mission.jsonl"), rollout) << r.result.output;
  int ends = 0;
  for (const auto& line : r.lines) {
    if (line["type"] == "end") ++ends;
    if (line["type"] != "step" || line["t"] != 1) continue;
    EXPECT_NE(line["actions"][0], -1) << line.dump();
    EXPECT_NE(line["actions"][1], -1) << line.dump();
  }
  EXPECT_EQ(ends, 3);
  EXPECT_TRUE(contains(r.mission_log, "0 UAV(s) lost, 0 deadline(s) missed")) << r.mission_log;
  for (const std::string who : {"mission", "uav 0", "uav 1"})
    EXPECT_TRUE(contains(r.events, who + " exited 0")) << r.events;
  // Three episodes of a 6x6 grid take seconds, not the scripts' 60 s limit.
  EXPECT_LT(time_of(r.events, "mission exited") - time_of(r.events, "mission on h1"), 30)
      << r.events;
}

TEST(MissionHosts, CleanMissionOverFastDdsEqualsRollout) {
  if (!is_root()) GTEST_SKIP() << "network namespaces need root";
  const MissionRun r = run_scenario("clean");
  EXPECT_TRUE(contains(r.events, "uav 1 on h3 10.77.0.3 (fastdds)")) << r.events;
  expect_clean_mission(r);
}

// Mixed vendors across hosts: the mission and UAV 0 on Fast DDS, UAV 1 on
// Cyclone DDS; they meet over UDP.
TEST(MissionHosts, CleanMissionWithUav1OnCycloneDdsEqualsRollout) {
  if (!is_root()) GTEST_SKIP() << "network namespaces need root";
  const MissionRun r = run_scenario("mixed");
  EXPECT_TRUE(contains(r.events, "uav 1 on h3 10.77.0.3 (cyclonedds)")) << r.events;
  expect_clean_mission(r);
}

// After `ip link set down` of h3's cable while the mission flies: the mission
// lost UAV 1 for `reason` within `within` seconds of the cut, at a step after
// it, failed it there (ENV_SPEC "External failures"), flew the remaining
// episodes with UAV 0 and ended by itself; the cut-off UAV 1 ended by itself
// after `silence` of hearing no mission state.
void expect_cut(const MissionRun& r, const std::string& reason, double within,
                const std::string& silence) {
  EXPECT_EQ(r.result.exit_code, 0) << r.result.output;
  const double cut = time_of(r.events, "cut: h3 (uav 1) cable down");
  ASSERT_GT(cut, 0) << r.events;

  const std::string lost = "swarmrl mission: UAV 1 lost in episode ";
  const double lost_at = time_of(r.mission_log, lost);
  ASSERT_GT(lost_at, 0) << r.mission_log;
  EXPECT_GT(lost_at, cut) << r.mission_log << r.events;
  EXPECT_LT(lost_at - cut, within) << "detection took longer than lease / deadlines allow\n"
                                   << r.mission_log << r.events;
  EXPECT_TRUE(contains(r.mission_log, reason)) << r.mission_log;
  int episode = -1, step = -1;
  ASSERT_EQ(std::sscanf(r.mission_log.c_str() + r.mission_log.find(lost) + lost.size(),
                        "%d before step %d", &episode, &step),
            2)
      << r.mission_log;
  EXPECT_GE(episode, 1) << "the cut fell before the mission was under way";
  EXPECT_TRUE(contains(r.mission_log, "1 UAV(s) lost")) << r.mission_log;

  // The episode log: UAV 1 acts at step 1 of every episode before the loss,
  // is failed at (episode, step), inactive (-1) ever after; UAV 0 acts after.
  int current = -1, ends = 0, failed_at = 0, uav0_after = 0, uav1_after = 0;
  for (const auto& line : r.lines) {
    if (line["type"] == "episode") current = line["episode"];
    if (line["type"] == "end") ++ends;
    if (line["type"] != "step") continue;
    const int t = line["t"];
    const bool before = current < episode || (current == episode && t < step);
    if (before) {
      if (t == 1) {
        EXPECT_NE(line["actions"][1], -1) << "episode " << current;
      }
      continue;
    }
    if (current == episode && t == step) {
      failed_at += line["failed"][1] == true && line["actions"][1] == -1;
      continue;
    }
    uav1_after += line["actions"][1] != -1;
    uav0_after += line["actions"][0] != -1;
  }
  EXPECT_EQ(failed_at, 1) << "UAV 1 is failed at episode " << episode << " step " << step;
  EXPECT_EQ(uav1_after, 0);
  EXPECT_GT(uav0_after, 0) << "UAV 0 flies on";
  EXPECT_EQ(ends, 500);
  ASSERT_FALSE(r.lines.empty());
  EXPECT_EQ(r.lines.back()["failed"][1], true);

  EXPECT_TRUE(contains(r.events, "mission exited 0")) << r.events;
  EXPECT_TRUE(contains(r.events, "uav 0 exited 0")) << r.events;
  // UAV 1 ended by itself (the script kills and fails on a UAV still running).
  EXPECT_TRUE(contains(r.events, "uav 1 exited 1")) << r.events;
  EXPECT_TRUE(contains(read_text(r.out + "/uav1.log"),
                       "swarmrl uav 1: no mission state for " + silence + " s"))
      << read_text(r.out + "/uav1.log");
  EXPECT_LT(time_of(r.events, "mission exited") - cut, 30) << r.events;
}

// Both rules armed: 4 missed deadlines of 0.5 s come first (2 s), before the
// 2 s lease of UAV 1's health runs out on the mission's side (about 4 s: the
// participant lease, 2 x the lease); UAV 1 stops after 2.5 s of silence.
TEST(MissionHosts, LinkCutLosesUav1AndTheMissionEndsByItself) {
  if (!is_root()) GTEST_SKIP() << "network namespaces need root";
  expect_cut(run_scenario("cut"), "missed 4 command deadlines", 6.0, "2.5");
}

// Deadlines never lose a UAV here (1000 of them): the lease alone does, and
// UAV 1 stops after 2 x lease + one deadline (4.5 s) of silence.
TEST(MissionHosts, LinkCutLosesUav1ByItsLeaseAlone) {
  if (!is_root()) GTEST_SKIP() << "network namespaces need root";
  expect_cut(run_scenario("cut-lease"), "its health lost liveliness (process or link gone)", 8.0,
             "4.5");
}

}  // namespace
}  // namespace swarmrl::system_test
