// env::replay_log (docs/environment.md "Replaying a log"): rollout logs and a
// mission-style log with a UAV failed from outside replay exactly; one number
// changed is refused naming its field; garbled and cut logs are reported.
#include "env/log_replay.h"

#include <google/protobuf/text_format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "env/baseline_policy.h"
#include "env/episode_log.h"
#include "env/random_policy.h"
#include "env/rollout.h"

namespace swarmrl::env {
namespace {

Scenario scenario_of(const std::string& text) {
  pb::EnvConfig c;
  if (!google::protobuf::TextFormat::ParseFromString(text, &c)) throw std::invalid_argument(text);
  return Scenario::from_config(c);
}

const char* kDynamic =
    "num_uavs: 3 wear_head: 6 wear_cross: 2 wear_tail: 4 wearout_max: 0.6 r_wearout: -50 "
    "sudden_failure_prob: 0.7 wind_shift_prob: 0.7";

std::string rollout_log(const Scenario& s, int episodes, bool obs) {
  BaselinePolicy policy(BaselinePolicy::Variant::Wind);
  std::ostringstream out;
  EpisodeLogWriter writer(out, obs);
  run_episodes(s, policy, episodes, 11, {&writer});
  return out.str();
}

// As runtime/mission/mission_process.cpp flies: UAV `lost` is failed from
// outside before step `at` of episode 0 and before step 1 of every later one.
std::string mission_log(const Scenario& s, int episodes, int lost, int at) {
  CoverageEnv env(s);
  RandomPolicy policy(3);
  std::vector<float> obs(static_cast<std::size_t>(s.num_uavs) * s.obs_size());
  std::vector<std::int32_t> actions(s.num_uavs);
  std::ostringstream out;
  EpisodeLogWriter writer(out, true);
  for (int k = 0; k < episodes; ++k) {
    env.reset(rollout_seed(5, k), obs.data());
    if (k > 0 && env.active(lost)) env.fail_externally(lost);
    writer.on_begin(env, k, obs.data());
    policy.begin_episode(env);
    while (!env.done()) {
      if (k == 0 && env.steps() + 1 == at && env.active(lost)) env.fail_externally(lost);
      policy.act(env, obs.data(), actions.data());
      const StepResult r = env.step(actions.data(), obs.data(), nullptr);
      writer.on_step(env, r, obs.data());
    }
    writer.on_end(env, k);
  }
  return out.str();
}

LogReplay replay(const std::string& text, const Scenario* s = nullptr) {
  std::istringstream in(text);
  return replay_log(in, s);
}

using Json = nlohmann::json;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The log with the value at `pointer` of its first line of `type` after line
// `from` (0-based) set to `value`; returns the line's index in *at.
std::string with(const std::string& text, const std::string& type, std::size_t from,
                 const std::string& pointer, const Json& value, std::size_t* at = nullptr) {
  std::vector<std::string> ls = lines(text);
  std::size_t k = from;
  while (k < ls.size() && Json::parse(ls[k])["type"] != type) ++k;
  EXPECT_LT(k, ls.size()) << type;
  if (k >= ls.size()) return text;
  Json j = Json::parse(ls[k]);
  j[Json::json_pointer(pointer)] = value;
  ls[k] = j.dump();
  if (at != nullptr) *at = k;
  std::string out;
  for (const auto& l : ls) out += l + "\n";
  return out;
}

// The first occurrence of `from` after `after` replaced by `to`.
std::string changed(std::string text, const std::string& after, const std::string& from,
                    const std::string& to) {
  const std::size_t at = text.find(from, text.find(after));
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(LogReplay, ARolloutLogReplaysExactly) {
  const Scenario s = scenario_of(kDynamic);
  const LogReplay r = replay(rollout_log(s, 12, true));
  ASSERT_TRUE(r.exact()) << r.error << (r.mismatch ? r.mismatch->field : "");
  EXPECT_FALSE(r.cut);
  ASSERT_EQ(r.episodes.size(), 12u);
  for (const auto& e : r.episodes) {
    EXPECT_TRUE(e.ended);
    EXPECT_GT(e.steps, 0);
    EXPECT_TRUE(e.lost.empty());
  }
  // Given the same rules explicitly, the same.
  EXPECT_TRUE(replay(rollout_log(s, 2, false), &s).exact());
}

TEST(LogReplay, AUavFailedFromOutsideReplaysAndStaysLost) {
  const Scenario s = scenario_of(kDynamic);
  const std::string text = mission_log(s, 4, 1, 3);
  const LogReplay r = replay(text);
  ASSERT_TRUE(r.exact()) << r.error << (r.mismatch ? r.mismatch->field : "");
  ASSERT_EQ(r.episodes.size(), 4u);
  for (const auto& e : r.episodes) EXPECT_EQ(e.lost, std::vector<int>{1}) << e.episode;
  // Episode 0's step 3 logs it: action -1, failed.
  const Json step3 = Json::parse(lines(text)[3]);
  EXPECT_EQ(step3["t"], 3);
  EXPECT_EQ(step3["actions"][1], -1);
  EXPECT_EQ(step3["failed"][1], true);
  // A lost UAV that flies again in a later episode is refused.
  const std::size_t episode1 = text.substr(0, text.find("\"episode\":1,")).size();
  const std::size_t from =
      static_cast<std::size_t>(std::count(text.begin(), text.begin() + episode1, '\n'));
  std::size_t at = 0;
  const LogReplay refused = replay(with(text, "step", from, "/actions/1", 0, &at));
  ASSERT_TRUE(refused.mismatch);
  EXPECT_EQ(refused.mismatch->episode, 1);
  EXPECT_EQ(refused.mismatch->step, 1);
  EXPECT_EQ(refused.mismatch->line, static_cast<int>(at) + 1);
  EXPECT_EQ(refused.mismatch->field, "actions[1]");
}

TEST(LogReplay, OneNumberChangedIsRefusedNamingTheField) {
  const Scenario s = scenario_of("num_uavs: 2");
  const std::string text = rollout_log(s, 3, false);
  struct Case {
    std::string type;
    std::size_t from;
    std::string pointer;
    Json value;
    std::string field;
    int step;
  };
  const std::size_t end0 = lines(text).size();  // searched from the top: episode 0's end
  for (const Case& c : {Case{"step", 4, "/rewards/0", 7.25, "rewards[0]", 4},
                        Case{"step", 2, "/positions/1/0", -3, "positions[1]", 2},
                        Case{"step", 5, "/conditions/0", 0.335, "conditions[0]", 5},
                        Case{"end", 0, "/coverage", 0.5, "end.coverage", -1},
                        Case{"end", 0, "/visit_histogram/0", 55, "end.visit_histogram[0]", -1},
                        Case{"episode", 0, "/conditions/1", 0.12, "seed: conditions[1]", 0},
                        Case{"episode", 0, "/scenario/r_new", 2, "scenario.r_new", 0}}) {
    const std::string bad = with(text, c.type, c.from, c.pointer, c.value);
    ASSERT_NE(bad, text);
    // scenario.r_new against given rules; unchecked otherwise (the log's own).
    const LogReplay r = replay(bad, c.field == "scenario.r_new" ? &s : nullptr);
    ASSERT_TRUE(r.mismatch) << c.field << " " << r.error;
    EXPECT_EQ(r.mismatch->field, c.field);
    EXPECT_EQ(r.mismatch->episode, 0);
    if (c.step >= 0) {
      EXPECT_EQ(r.mismatch->step, c.step) << c.field;
    }
    EXPECT_NE(r.mismatch->logged, r.mismatch->replayed);
  }
  EXPECT_GT(end0, 3u);
}

TEST(LogReplay, GarbledLinesAreErrorsNamingTheLine) {
  const Scenario s = scenario_of("num_uavs: 2");
  const std::string text = rollout_log(s, 2, false);
  const std::size_t second = text.find('\n') + 1;
  for (const auto& [bad, says] : std::vector<std::pair<std::string, std::string>>{
           {text.substr(0, second) + "not json\n" + text.substr(second), "line 2: not JSON"},
           {changed(text, "\"t\":3,", "\"actions\":[", "\"actions\":[9,"), "line 4: "},
           {changed(text, "\"t\":3,", "\"rewards\":[", "\"rewards\":[1,"), "\"rewards\" has 3"},
           {changed(text, "\"t\":3,", "\"type\":\"step\"", "\"type\":\"stop\""),
            "unknown line type"},
           {changed(text, "", "\"num_uavs\":2", "\"num_uavs\":-2"), "line 1: the logged scenario"},
           {"{\"type\":\"step\"}\n", "line 1: a step line outside an episode"},
           {"[1,2]\n", "line 1: not a JSON object"}}) {
    const LogReplay r = replay(bad);
    EXPECT_FALSE(r.exact());
    EXPECT_NE(r.error.find(says), std::string::npos) << r.error;
  }
}

TEST(LogReplay, ACutLogIsReportedAfterItsWholeEpisodes) {
  const Scenario s = scenario_of("num_uavs: 2");
  const std::string text = rollout_log(s, 3, false);
  const std::size_t third = text.find("{\"type\":\"episode\",\"episode\":2");
  // Mid-line in episode 2's fourth step: episodes 0 and 1 checked, 2 cut.
  const std::size_t mid = text.find("\"t\":4,", third) + 20;
  LogReplay r = replay(text.substr(0, mid));
  ASSERT_TRUE(r.exact()) << r.error;
  ASSERT_TRUE(r.cut);
  EXPECT_EQ(r.ended_episodes(), 2);
  EXPECT_EQ(r.episodes.back().steps, 3);
  EXPECT_NE(r.cut_detail.find("cut after episode 1"), std::string::npos) << r.cut_detail;
  // At a line boundary inside an episode, and mid-line after an end line.
  r = replay(text.substr(0, text.find('\n', mid) + 1));
  EXPECT_TRUE(r.cut && r.exact() && r.episodes.back().steps == 4) << r.cut_detail;
  r = replay(text.substr(0, third + 10));
  EXPECT_TRUE(r.cut && r.exact() && r.ended_episodes() == 2) << r.cut_detail;
  EXPECT_TRUE(replay("").cut);
  EXPECT_FALSE(replay(text).cut);
  // A mismatch before the cut still counts.
  EXPECT_TRUE(replay(with(text, "step", 1, "/rewards/1", 3.5).substr(0, mid)).mismatch);
}

}  // namespace
}  // namespace swarmrl::env
