// Static configs are unchanged by the dynamics (ENV_SPEC.md "Dynamics": "with
// every parameter of this section at its default, nothing here changes any
// rule above"): every log of tests/data/static_*.jsonl, written by the binary
// before the dynamics existed, is regenerated and compared byte for byte once
// the keys the dynamics added are removed; those keys must hold their "off"
// values (no thresholds, schedules or failures; conditions never change).
// Likewise the observation's keys, added later, must hold their defaults.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "env/baseline_policy.h"
#include "env/episode_log.h"
#include "env/random_policy.h"

namespace swarmrl::env {
namespace {

using Json = nlohmann::json;

// Removes `,"key":value` (value: a number, a string, or a bracketed array)
// from one JSON line. Returns false if the key is missing.
bool strip_key(std::string& line, const std::string& key) {
  const std::string needle = ",\"" + key + "\":";
  const std::size_t at = line.find(needle);
  if (at == std::string::npos) return false;
  std::size_t end = at + needle.size();
  if (line[end] == '[') {
    int depth = 0;
    do {
      if (line[end] == '[') ++depth;
      if (line[end] == ']') --depth;
      ++end;
    } while (depth > 0 && end < line.size());
  } else {
    while (end < line.size() && line[end] != ',' && line[end] != '}') ++end;
  }
  line.erase(at, end - at);
  return true;
}

const char* const kNewScenarioKeys[] = {"wear_head",
                                        "wear_cross",
                                        "wear_tail",
                                        "wearout_max",
                                        "r_wearout",
                                        "sudden_failure_prob",
                                        "sudden_failure_last_step",
                                        "wind_shift_prob",
                                        "wind_shift_last_step"};

// The observation's keys (issue 27), also added after the logs were written:
// their defaults, the paper's observation.
struct DefaultKey {
  const char* key;
  Json value;
};
const DefaultKey kObservationKeys[] = {
    {"observation", "PAPER"}, {"view_radius", 5}, {"coarse_blocks", 8}, {"neighbours", 3}};

// Checks the dynamics' keys of one line of a static mission and removes them.
void check_and_strip(std::string& line, std::vector<double>& conditions) {
  const Json j = Json::parse(line);
  const std::string type = j["type"];
  const auto all_false = [](const Json& a) {
    for (const auto& v : a) {
      if (v.get<bool>()) return false;
    }
    return true;
  };
  if (type == "episode") {
    const Json& sc = j["scenario"];
    // The *_last_step are resolved: 0 means width * height / num_uavs, at least 1.
    const int last_step =
        std::max(1, sc["width"].get<int>() * sc["height"].get<int>() / sc["num_uavs"].get<int>());
    for (const std::string key : kNewScenarioKeys) {
      ASSERT_TRUE(sc.contains(key)) << key;
      const bool is_last_step = key.ends_with("_last_step");
      EXPECT_EQ(sc[key].get<double>(), is_last_step ? last_step : 0.0) << key;
      ASSERT_TRUE(strip_key(line, key)) << key;
    }
    for (const DefaultKey& k : kObservationKeys) {
      EXPECT_EQ(sc[k.key], k.value) << k.key;
      ASSERT_TRUE(strip_key(line, k.key)) << k.key;
    }
    conditions = j["conditions"].get<std::vector<double>>();
    ASSERT_EQ(j["thresholds"].size(), conditions.size());
    for (const auto& t : j["thresholds"]) EXPECT_EQ(t.get<double>(), 0.0);
    EXPECT_EQ(j["sudden_failure"], Json::array());
    EXPECT_EQ(j["wind_shift"], Json::array());
    for (const char* key : {"thresholds", "sudden_failure", "wind_shift"})
      ASSERT_TRUE(strip_key(line, key));
  } else if (type == "step") {
    EXPECT_EQ(j["conditions"].get<std::vector<double>>(), conditions);
    EXPECT_TRUE(all_false(j["failed"]));
    ASSERT_EQ(j["failed"].size(), conditions.size());
    ASSERT_TRUE(strip_key(line, "conditions"));
    ASSERT_TRUE(strip_key(line, "failed"));
  } else {
    EXPECT_TRUE(all_false(j["failed"]));
    ASSERT_EQ(j["failed"].size(), conditions.size());
    ASSERT_TRUE(strip_key(line, "failed"));
  }
}

struct GoldenCase {
  const char* file;
  const char* policy;  // random | baseline | baseline-wind
  std::uint64_t seed;
  int episodes;
  bool log_obs;
  pb::EnvConfig config;
};

pb::EnvConfig config_with(void (*edit)(pb::EnvConfig&)) {
  pb::EnvConfig c;
  if (edit) edit(c);
  return c;
}

// The commands of tests/data/README.md.
std::vector<GoldenCase> golden_cases() {
  return {
      {"static_paper_random_obs.jsonl", "random", 11, 2, true, config_with(nullptr)},
      {"static_paper_baseline_wind.jsonl", "baseline-wind", 5, 6, false, config_with(nullptr)},
      {"static_paper_baseline_wind_obs.jsonl", "baseline-wind", 8, 1, true, config_with(nullptr)},
      {"static_complete_bonus_baseline.jsonl", "baseline", 2, 4, false,
       config_with([](pb::EnvConfig& c) { c.set_r_complete(1000); })},
      {"static_4uav_continuous_random_obs.jsonl", "random", 3, 3, true,
       config_with([](pb::EnvConfig& c) {
         c.set_width(6);
         c.set_height(5);
         c.set_num_uavs(4);
         c.set_num_obstacles(2);
         c.set_wind(pb::CONTINUOUS);
       })},
      {"static_1uav_baseline_obs.jsonl", "baseline", 9, 2, true, config_with([](pb::EnvConfig& c) {
         c.set_width(4);
         c.set_height(3);
         c.set_num_uavs(1);
         c.set_num_obstacles(1);
       })},
  };
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

TEST(StaticGoldenLog, RegeneratedLogsMatchTheStoredOnesByteForByte) {
  for (const GoldenCase& g : golden_cases()) {
    SCOPED_TRACE(g.file);
    const std::string stored = read_file(std::string(SWARMRL_SOURCE_DIR) + "/tests/data/" + g.file);
    ASSERT_FALSE(stored.empty());
    RandomPolicy random(g.seed);
    BaselinePolicy fixed(BaselinePolicy::Variant::Fixed), wind(BaselinePolicy::Variant::Wind);
    const std::string name = g.policy;
    Policy& policy = name == "random" ? static_cast<Policy&>(random)
                                      : (name == "baseline" ? static_cast<Policy&>(fixed) : wind);
    std::ostringstream out;
    EpisodeLogWriter writer(out, g.log_obs);
    run_episodes(Scenario::from_config(g.config), policy, g.episodes, g.seed, {&writer});

    std::istringstream in(out.str());
    std::string line, stripped;
    std::vector<double> conditions;
    while (std::getline(in, line)) {
      check_and_strip(line, conditions);
      if (testing::Test::HasFatalFailure()) return;
      stripped += line + '\n';
    }
    EXPECT_EQ(stripped.size(), stored.size());
    EXPECT_TRUE(stripped == stored)
        << "first difference at byte "
        << std::mismatch(stripped.begin(), stripped.end(), stored.begin(), stored.end()).first -
               stripped.begin();
  }
}

TEST(StaticGoldenLog, StripKeyRemovesExactlyTheKeyAndItsValue) {
  std::string line = R"({"a":1,"b":[[1,2],[3]],"c":"x","d":0.5})";
  EXPECT_TRUE(strip_key(line, "b"));
  EXPECT_EQ(line, R"({"a":1,"c":"x","d":0.5})");
  EXPECT_TRUE(strip_key(line, "d"));
  EXPECT_EQ(line, R"({"a":1,"c":"x"})");
  EXPECT_FALSE(strip_key(line, "e"));
}

}  // namespace
}  // namespace swarmrl::env
