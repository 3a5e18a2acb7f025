#include "env/log_replay.h"

#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#include "env/coverage_env.h"
#include "env/episode_log.h"

namespace swarmrl::env {

int LogReplay::ended_episodes() const {
  int n = 0;
  for (const auto& e : episodes) n += e.ended;
  return n;
}

namespace {

using Json = nlohmann::json;

// Thrown inside the replay to stop at the first mismatch or bad line; never
// leaves replay_log.
struct Refused {
  ReplayMismatch mismatch;
};
struct Garbled {
  std::string what;
};

std::string at_index(const std::string& key, int i) { return key + "[" + std::to_string(i) + "]"; }

// The log's scenario object as an EnvConfig: its keys are EnvConfig's field
// names in the config's units (environment.md "Episode log").
pb::EnvConfig env_config_of(const Json& object) {
  if (!object.is_object()) throw Garbled{"\"scenario\" is not an object"};
  pb::EnvConfig config;
  const auto* descriptor = config.GetDescriptor();
  const auto* reflection = config.GetReflection();
  for (const auto& [key, value] : object.items()) {
    const auto* field = descriptor->FindFieldByName(key);
    if (field == nullptr) throw Garbled{"scenario key '" + key + "' is not an env field"};
    using FD = google::protobuf::FieldDescriptor;
    switch (field->cpp_type()) {
      case FD::CPPTYPE_INT32:
        if (!value.is_number_integer()) throw Garbled{"scenario." + key + " is not a whole number"};
        reflection->SetInt32(&config, field, value.get<std::int32_t>());
        break;
      case FD::CPPTYPE_DOUBLE:
        if (!value.is_number()) throw Garbled{"scenario." + key + " is not a number"};
        reflection->SetDouble(&config, field, value.get<double>());
        break;
      case FD::CPPTYPE_ENUM: {
        const auto* v = value.is_string()
                            ? field->enum_type()->FindValueByName(value.get<std::string>())
                            : nullptr;
        if (v == nullptr)
          throw Garbled{"scenario." + key + " = " + value.dump() + " is not a value"};
        reflection->SetEnum(&config, field, v);
        break;
      }
      default:
        throw Garbled{"scenario key '" + key + "' is not a field the log writes"};
    }
  }
  return config;
}

Json scenario_json(const Scenario& s) {
  JsonWriter j;
  j.begin_object();
  write_scenario(j, s);
  j.end_object();
  return Json::parse(j.str())["scenario"];
}

class Replayer {
 public:
  explicit Replayer(const Scenario* given) {
    if (given != nullptr) use(*given);
  }

  void line(const Json& j, int lineno) {
    line_ = lineno;
    if (!j.is_object()) throw Garbled{"not a JSON object"};
    const std::string type = get<std::string>(j, "type");
    if (type == "episode") {
      begin(j);
    } else if (type == "step") {
      step(j);
    } else if (type == "end") {
      end(j);
    } else {
      throw Garbled{"unknown line type '" + type + "'"};
    }
  }

  bool in_episode() const { return in_episode_; }
  std::vector<EpisodeReplay>& episodes() { return episodes_; }

 private:
  void use(const Scenario& s) {
    scenario_ = std::make_unique<Scenario>(s);
    expected_scenario_ = scenario_json(s);
    env_ = std::make_unique<CoverageEnv>(s);
    by_seed_ = std::make_unique<CoverageEnv>(s);
    const std::size_t n = static_cast<std::size_t>(s.num_uavs);
    obs_.assign(n * s.obs_size(), 0.0f);
    seed_obs_.assign(obs_.size(), 0.0f);
    rewards_.assign(n, 0.0f);
    actions_.assign(n, 0);
    lost_in_.assign(n, -1);
  }

  // j[key] as T; a missing key or a wrong type is a garbled line naming it.
  template <class T>
  T get(const Json& j, const std::string& key) {
    try {
      return j.at(key).get<T>();
    } catch (const Json::exception& e) {
      throw Garbled{"key \"" + key + "\": " + e.what()};
    }
  }
  template <class T>
  T get(const Json& j, const std::string& key, int i) {
    try {
      return j.at(key).at(i).get<T>();
    } catch (const Json::exception& e) {
      throw Garbled{"key \"" + at_index(key, i) + "\": " + e.what()};
    }
  }
  // An array of exactly n entries under key.
  const Json& array(const Json& j, const std::string& key, std::size_t n) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_array()) throw Garbled{"key \"" + key + "\" is not an array"};
    if (it->size() != n) {
      throw Garbled{"\"" + key + "\" has " + std::to_string(it->size()) + " entries, not " +
                    std::to_string(n)};
    }
    return *it;
  }
  std::pair<int, int> xy(const Json& j, const std::string& key, int i) {
    try {
      const Json& p = j.at(key).at(i);
      if (p.size() != 2) throw Garbled{"\"" + at_index(key, i) + "\" is not an (x, y) pair"};
      return {p.at(0).get<int>(), p.at(1).get<int>()};
    } catch (const Json::exception& e) {
      throw Garbled{"key \"" + at_index(key, i) + "\": " + e.what()};
    }
  }

  template <class T>
  void check(const std::string& field, const T& logged, const T& replayed) {
    if (logged == replayed) return;
    throw Refused{{line_, episode_, step_, field, Json(logged).dump(), Json(replayed).dump()}};
  }

  void check_obs(const Json& j) {
    if (!j.contains("obs")) return;  // only with --log-obs
    const int n = scenario_->num_uavs, size = scenario_->obs_size();
    const Json& rows = array(j, "obs", static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      if (!rows[i].is_array() || rows[i].size() != static_cast<std::size_t>(size)) {
        throw Garbled{"\"" + at_index("obs", i) + "\" is not " + std::to_string(size) + " numbers"};
      }
      for (int k = 0; k < size; ++k) {
        const float logged = get_number<float>(rows[i], "obs", i, k);
        check(at_index(at_index("obs", i), k), logged, obs_[i * size + k]);
      }
    }
  }
  template <class T>
  T get_number(const Json& row, const std::string& key, int i, int k) {
    if (!row[k].is_number()) {
      throw Garbled{"\"" + at_index(at_index(key, i), k) + "\" is not a number"};
    }
    return row[k].get<T>();
  }

  EpisodeSetup setup_of(const Json& j) {
    const int n = scenario_->num_uavs;
    EpisodeSetup setup;
    const Json& obstacles = j.at("obstacles");
    if (!obstacles.is_array()) throw Garbled{"key \"obstacles\" is not an array"};
    for (int k = 0; k < static_cast<int>(obstacles.size()); ++k)
      setup.obstacles.push_back(xy(j, "obstacles", k));
    array(j, "starts", n);
    for (int i = 0; i < n; ++i) setup.starts.push_back(xy(j, "starts", i));
    array(j, "conditions", n);
    for (int i = 0; i < n; ++i) setup.conditions.push_back(get<double>(j, "conditions", i));
    array(j, "wind", 2);
    setup.wind = {get<double>(j, "wind", 0), get<double>(j, "wind", 1)};
    array(j, "thresholds", n);
    for (int i = 0; i < n; ++i) setup.thresholds.push_back(get<double>(j, "thresholds", i));
    const Json& failure = j.at("sudden_failure");
    if (!failure.empty()) {
      array(j, "sudden_failure", 2);
      setup.sudden_failure =
          SuddenFailure{get<int>(j, "sudden_failure", 0), get<int>(j, "sudden_failure", 1)};
    }
    const Json& shift = j.at("wind_shift");
    if (!shift.empty()) {
      array(j, "wind_shift", 3);
      setup.wind_shift =
          WindShift{get<int>(j, "wind_shift", 0),
                    {get<double>(j, "wind_shift", 1), get<double>(j, "wind_shift", 2)}};
    }
    return setup;
  }

  void begin(const Json& j) {
    if (in_episode_) {
      throw Garbled{"an episode line before episode " + std::to_string(episode_) + "'s end line"};
    }
    const int logged_episode = get<int>(j, "episode");
    const Json& scenario = j.contains("scenario") ? j.at("scenario") : Json();
    if (!scenario_) {
      try {
        use(Scenario::from_config(env_config_of(scenario)));
      } catch (const ScenarioError& e) {
        throw Garbled{std::string("the logged scenario is not valid: ") + e.what()};
      }
    }
    episode_ = logged_episode;
    step_ = 0;
    if (!episodes_.empty()) check("episode", logged_episode, episodes_.back().episode + 1);
    if (!scenario.is_object()) throw Garbled{"\"scenario\" is not an object"};
    for (const auto& [key, value] : expected_scenario_.items()) {
      check("scenario." + key, scenario.contains(key) ? scenario.at(key) : Json(), value);
    }
    if (scenario.size() != expected_scenario_.size()) {
      throw Garbled{"\"scenario\" has keys the log does not write"};
    }
    try {
      env_->reset(setup_of(j), obs_.data());
    } catch (const std::invalid_argument& e) {
      throw Garbled{std::string("the episode's setup does not fit the scenario: ") + e.what()};
    }
    check_seed(get<std::uint64_t>(j, "seed"));
    check_obs(j);
    episodes_.push_back({logged_episode, 0, "", false, {}});
    in_episode_ = true;
  }

  // The logged setup is the one its seed draws (as the mission and rollout
  // reset by seed), hidden dynamics included.
  void check_seed(std::uint64_t seed) {
    by_seed_->reset(seed, seed_obs_.data());
    const CoverageEnv& a = *env_;
    const CoverageEnv& b = *by_seed_;
    for (int c = 0; c < a.num_cells(); ++c)
      check("seed: obstacle at cell " + std::to_string(c), a.obstacle(c), b.obstacle(c));
    for (int i = 0; i < a.num_uavs(); ++i) {
      check("seed: " + at_index("starts", i), a.start(i), b.start(i));
      check("seed: " + at_index("conditions", i), a.condition(i), b.condition(i));
      check("seed: " + at_index("thresholds", i), a.threshold(i), b.threshold(i));
    }
    check("seed: wind", a.wind(), b.wind());
    const auto failure = [](const CoverageEnv& e) {
      return e.sudden_failure() ? Json::array({e.sudden_failure()->uav, e.sudden_failure()->step})
                                : Json::array();
    };
    check("seed: sudden_failure", failure(a), failure(b));
    const auto shift = [](const CoverageEnv& e) {
      const auto& w = e.wind_shift();
      return w ? Json::array({w->step, w->wind[0], w->wind[1]}) : Json::array();
    };
    check("seed: wind_shift", shift(a), shift(b));
  }

  void step(const Json& j) {
    if (!in_episode_) throw Garbled{"a step line outside an episode"};
    const int n = scenario_->num_uavs;
    step_ = env_->steps() + 1;
    if (env_->done()) {
      throw Refused{{line_, episode_, step_, "type", "\"step\"",
                     std::string("\"end\" (the episode ended with ") +
                         end_reason_name(env_->end_reason()) + ")"}};
    }
    check("t", get<int>(j, "t"), step_);
    EpisodeReplay& episode = episodes_.back();
    array(j, "actions", n);
    for (int i = 0; i < n; ++i) {
      const int a = get<int>(j, "actions", i);
      if (a < -1 || a >= kNumActions) {
        throw Garbled{"\"" + at_index("actions", i) + "\" = " + std::to_string(a) +
                      " is neither a move (0..3) nor -1"};
      }
      if (a >= 0 && step_ == 1 && lost_in_[i] >= 0 && lost_in_[i] < episode_) {
        // docs/missions.md: a lost UAV stays lost for the mission.
        throw Refused{{line_, episode_, step_, at_index("actions", i), std::to_string(a),
                       "-1 (lost in episode " + std::to_string(lost_in_[i]) + ")"}};
      }
      if (a < 0 && env_->active(i)) {
        // Failed from outside before this step (docs/missions.md "Losing a UAV").
        env_->fail_externally(i);
        episode.lost.push_back(i);
        if (lost_in_[i] < 0) lost_in_[i] = episode_;
      } else if (a >= 0 && !env_->active(i)) {
        check(at_index("actions", i), a, -1);
      }
      actions_[i] = a < 0 ? 0 : a;
    }
    const StepResult r = env_->step(actions_.data(), obs_.data(), rewards_.data());
    for (const char* key : {"positions", "active", "rewards", "crashed", "conditions", "failed"})
      array(j, key, n);
    for (int i = 0; i < n; ++i) {
      check(at_index("actions", i), get<int>(j, "actions", i), env_->last_action(i));
      check(at_index("positions", i), xy(j, "positions", i), env_->position(i));
      check(at_index("active", i), get<bool>(j, "active", i), env_->active(i));
      check(at_index("rewards", i), get<double>(j, "rewards", i), env_->last_reward(i));
      check(at_index("crashed", i), get<bool>(j, "crashed", i), env_->crashed_last_step(i));
      check(at_index("conditions", i), get<double>(j, "conditions", i), env_->condition(i));
      check(at_index("failed", i), get<bool>(j, "failed", i), env_->failed_last_step(i));
    }
    check("terminated", get<bool>(j, "terminated"), r.terminated);
    check("truncated", get<bool>(j, "truncated"), r.truncated);
    check("reason", get<std::string>(j, "reason"), std::string(end_reason_name(r.reason)));
    check_obs(j);
    episode.steps = env_->steps();
  }

  void end(const Json& j) {
    if (!in_episode_) throw Garbled{"an end line outside an episode"};
    step_ = env_->steps();
    const std::string reason = get<std::string>(j, "reason");
    check("end.reason", reason, std::string(end_reason_name(env_->end_reason())));
    check("end.steps", get<int>(j, "steps"), env_->steps());
    check("end.return", get<double>(j, "return"), env_->episode_return());
    check("end.coverage", get<double>(j, "coverage"), env_->coverage());
    const std::vector<int> histogram = env_->visit_histogram();
    array(j, "visit_histogram", histogram.size());
    for (int v = 0; v < static_cast<int>(histogram.size()); ++v)
      check(at_index("end.visit_histogram", v), get<int>(j, "visit_histogram", v), histogram[v]);
    const int n = scenario_->num_uavs;
    array(j, "failed", n);
    for (int i = 0; i < n; ++i)
      check(at_index("end.failed", i), get<bool>(j, "failed", i), env_->failed(i));
    EpisodeReplay& episode = episodes_.back();
    episode.reason = reason;
    episode.ended = true;
    in_episode_ = false;
  }

  std::unique_ptr<Scenario> scenario_;
  Json expected_scenario_;
  std::unique_ptr<CoverageEnv> env_, by_seed_;
  std::vector<float> obs_, seed_obs_, rewards_;
  std::vector<std::int32_t> actions_;
  std::vector<int> lost_in_;  // the episode each UAV was first lost in (-1: never)
  std::vector<EpisodeReplay> episodes_;
  bool in_episode_ = false;
  int line_ = 0, episode_ = 0, step_ = 0;
};

}  // namespace

LogReplay replay_log(std::istream& in, const Scenario* scenario) {
  LogReplay out;
  std::unique_ptr<Replayer> replayer;
  try {
    replayer = std::make_unique<Replayer>(scenario);
  } catch (const std::exception& e) {
    out.error = std::string("the given scenario: ") + e.what();
    return out;
  }
  std::string text;
  int lineno = 0;
  bool cut_line = false;
  try {
    while (std::getline(in, text)) {
      ++lineno;
      // The writer ends every line with '\n': a last line without one was
      // cut by the writer's death, whatever it holds.
      if (in.eof()) {
        cut_line = true;
        break;
      }
      const Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
      if (j.is_discarded()) throw Garbled{"not JSON"};
      replayer->line(j, lineno);
    }
    if (in.bad()) out.error = "reading the log failed after line " + std::to_string(lineno);
  } catch (const Refused& r) {
    out.mismatch = r.mismatch;
  } catch (const Garbled& g) {
    out.error = "line " + std::to_string(lineno) + ": " + g.what;
  } catch (const std::exception& e) {
    // The env refusing what the log asks (it should not, after the checks).
    out.error = "line " + std::to_string(lineno) + ": " + e.what();
  }
  out.episodes = std::move(replayer->episodes());
  if (!out.exact()) return out;
  const int ended = out.ended_episodes();
  const std::string after =
      out.episodes.empty() ? "before its first episode"
      : ended == 0         ? "before the end of its first episode"
                           : "after episode " + std::to_string(out.episodes[ended - 1].episode);
  if (replayer->in_episode()) {
    const EpisodeReplay& last = out.episodes.back();
    out.cut = true;
    out.cut_detail = "cut " + after + ": episode " + std::to_string(last.episode) +
                     " ends after step " + std::to_string(last.steps) +
                     (cut_line ? " in the middle of line " + std::to_string(lineno) : "") +
                     " without its end line";
  } else if (cut_line) {
    out.cut = true;
    out.cut_detail = "cut " + after + " in the middle of line " + std::to_string(lineno);
  } else if (out.episodes.empty()) {
    out.cut = true;
    out.cut_detail = "cut before its first episode: the log is empty";
  }
  return out;
}

}  // namespace swarmrl::env
