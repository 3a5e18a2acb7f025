// The episode log: format, byte-identical for a seed, and an exact replay of
// every logged step under the rules (CoverageEnv from the logged setup).
#include "env/episode_log.h"

#include <google/protobuf/text_format.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "env/baseline_policy.h"
#include "env/log_replay.h"
#include "env/random_policy.h"

namespace swarmrl::env {
namespace {

// The scenario of an EnvConfig in protobuf text format ("num_uavs: 4 ...").
Scenario scenario_of(const std::string& text) {
  pb::EnvConfig c;
  if (!google::protobuf::TextFormat::ParseFromString(text, &c)) {
    throw std::invalid_argument("not an EnvConfig: " + text);
  }
  return Scenario::from_config(c);
}

using Json = nlohmann::json;

std::string log_of(const Scenario& s, Policy& policy, int episodes, std::uint64_t seed, bool obs) {
  std::ostringstream out;
  EpisodeLogWriter writer(out, obs);
  run_episodes(s, policy, episodes, seed, {&writer});
  return out.str();
}

std::vector<Json> lines(const std::string& text) {
  std::vector<Json> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(Json::parse(line));
  return out;
}

TEST(EpisodeLog, SameSeedSameBytes) {
  RandomPolicy a(5), b(5);
  const std::string first = log_of(Scenario::paper(), a, 5, 42, true);
  const std::string second = log_of(Scenario::paper(), b, 5, 42, true);
  EXPECT_EQ(first, second);
  RandomPolicy c(5);
  EXPECT_NE(first, log_of(Scenario::paper(), c, 5, 43, true));
}

TEST(EpisodeLog, LineStructureAndKeyOrder) {
  BaselinePolicy policy(BaselinePolicy::Variant::Fixed);
  const std::string text = log_of(Scenario::paper(), policy, 1, 0, false);
  EXPECT_EQ(text.rfind("{\"type\":\"episode\",\"episode\":0,\"seed\":", 0), 0u)
      << text.substr(0, 80);
  EXPECT_NE(
      text.find(
          "\"scenario\":{\"width\":10,\"height\":10,\"num_uavs\":2,\"num_obstacles\":3,"
          "\"max_visits\":10,\"condition_min\":0.1,\"condition_max\":1,\"good_condition\":0.5,"
          "\"wind\":\"CARDINAL\",\"max_steps\":200,\"r_new\":1,\"r_revisit\":-1,\"r_coop\":1,"
          "\"r_usage_good_aligned\":1,\"r_usage_good_cross\":-5,\"r_usage_bad_aligned\":-1,"
          "\"r_usage_bad_cross\":5,\"r_fail_base\":-100,\"r_complete\":0,\"wear_head\":0,"
          "\"wear_cross\":0,\"wear_tail\":0,\"wearout_max\":0,\"r_wearout\":0,"
          "\"sudden_failure_prob\":0,\"sudden_failure_last_step\":50,\"wind_shift_prob\":0,"
          "\"wind_shift_last_step\":50,\"observation\":\"PAPER\",\"view_radius\":5,"
          "\"coarse_blocks\":8,\"neighbours\":3}"),
      std::string::npos);
  EXPECT_EQ(text.find("\"obs\""), std::string::npos);  // only with --log-obs
  const auto js = lines(text);
  ASSERT_GE(js.size(), 3u);
  EXPECT_EQ(js.front()["type"], "episode");
  EXPECT_EQ(js.back()["type"], "end");
  EXPECT_EQ(js.back()["reason"], "COMPLETE");
  EXPECT_EQ(js.back()["steps"].get<int>(), static_cast<int>(js.size()) - 2);
  EXPECT_EQ(js.back()["coverage"].get<double>(), 1.0);
  EXPECT_EQ(js.back()["visit_histogram"].size(), 12u);
  const std::string step = text.substr(text.find('\n') + 1);
  EXPECT_EQ(step.rfind("{\"type\":\"step\",\"t\":1,\"actions\":[", 0), 0u) << step.substr(0, 80);
  for (const char* key :
       {"\"positions\":", "\"active\":", "\"rewards\":", "\"crashed\":", "\"conditions\":",
        "\"failed\":[false,false]", "\"terminated\":", "\"truncated\":", "\"reason\":"}) {
    EXPECT_NE(step.find(key), std::string::npos) << key;
  }
  // The dynamics' keys are always present, empty or 0 when off.
  EXPECT_NE(text.find("\"thresholds\":[0,0],\"sudden_failure\":[],\"wind_shift\":[]"),
            std::string::npos);
  EXPECT_EQ(js.back()["failed"], Json::array({false, false}));
}

TEST(EpisodeLog, FloatsPrintShortestAndRoundTrip) {
  JsonWriter j;
  j.begin_array().value(0.1f).value(1.0f / 3).value(0.55).value(-0.0f).value(2.0).end_array();
  EXPECT_EQ(j.str(), "[0.1,0.33333334,0.55,-0,2]");
}

// Replays every step of the log on a fresh env built from the logged setup
// (env::replay_log: positions, activity, crashes, rewards, ends and
// observations); a rollout fails no UAV from outside.
void replay(const Scenario& s, const std::string& text) {
  std::istringstream in(text);
  const LogReplay r = replay_log(in, &s);
  ASSERT_TRUE(r.exact()) << r.error
                         << (r.mismatch ? r.mismatch->field + " logged " + r.mismatch->logged +
                                              ", replayed " + r.mismatch->replayed
                                        : "");
  EXPECT_FALSE(r.cut) << r.cut_detail;
  EXPECT_GT(r.episodes.size(), 0u);
  for (const auto& e : r.episodes) EXPECT_TRUE(e.lost.empty()) << "episode " << e.episode;
}

TEST(EpisodeLog, RandomPolicyLogReplaysExactly) {
  RandomPolicy policy(1);
  replay(Scenario::paper(), log_of(Scenario::paper(), policy, 30, 7, true));
}

TEST(EpisodeLog, BaselineContinuousWindFourUavsReplaysExactly) {
  const Scenario s = scenario_of("num_uavs: 4 wind: CONTINUOUS width: 7 height: 6");
  BaselinePolicy policy(BaselinePolicy::Variant::Wind);
  replay(s, log_of(s, policy, 5, 3, true));
}

}  // namespace
}  // namespace swarmrl::env

namespace swarmrl::env {
namespace {

// Dynamics on (wear, wear-out, sudden failures, wind shifts): the log holds
// the hidden schedule, and replaying from it reproduces every step.
TEST(EpisodeLog, DynamicMissionLogReplaysExactly) {
  const Scenario s = scenario_of(
      "wear_head: 6 wear_cross: 2 wear_tail: 4 wearout_max: 0.6 r_wearout: -50 "
      "sudden_failure_prob: 0.7 wind_shift_prob: 0.7");
  BaselinePolicy policy(BaselinePolicy::Variant::Wind);
  const std::string text = log_of(s, policy, 40, 3, true);
  replay(s, text);
  int failures = 0, shifts = 0;
  for (const Json& j : lines(text)) {
    if (j["type"] == "episode") shifts += !j["wind_shift"].empty();
    if (j["type"] == "end") {
      for (const auto& f : j["failed"]) failures += f.get<bool>();
    }
  }
  EXPECT_GT(failures, 5);
  EXPECT_GT(shifts, 10);
}

// --log-obs with LOCAL observations and a swarm: the rows are LOCAL's size,
// the scenario object names the observation, and the log replays.
TEST(EpisodeLog, LocalObservationSwarmReplaysExactly) {
  const Scenario s = scenario_of(
      "num_uavs: 9 width: 12 height: 11 observation: LOCAL view_radius: 2 neighbours: 4");
  BaselinePolicy policy(BaselinePolicy::Variant::Wind);
  const std::string text = log_of(s, policy, 3, 5, true);
  const Json first = lines(text).front();
  EXPECT_EQ(first["scenario"]["observation"], "LOCAL");
  EXPECT_EQ(first["scenario"]["view_radius"], 2);
  EXPECT_EQ(first["scenario"]["neighbours"], 4);
  ASSERT_EQ(first["obs"].size(), 9u);
  EXPECT_EQ(first["obs"][0].size(), static_cast<std::size_t>(25 + 64 + 16 + 30));
  replay(s, text);
}

}  // namespace
}  // namespace swarmrl::env
