// swarmrl.ParallelEnv: one env::CoverageEnv behind PettingZoo's Parallel API.
// Agents uav_0 ... uav_{n-1}; an agent leaves `agents` when it crashes or
// fails or when the episode ends. Its episodes are rollout's: without a seed,
// reset number k of ParallelEnv(seed=S) is episode k of `swarmrl rollout
// --seed S`; reset(seed=X) starts the mission whose reset seed is X (the
// "seed" of an episode-log line).
#include <algorithm>
#include <string>

#include "env/coverage_env.h"
#include "env/rollout.h"
#include "idl/config_io.h"
#include "learner/actor_critic.h"
#include "python/bindings.h"

namespace swarmrl::python {
namespace {

py::list xy(std::pair<int, int> p) {
  py::list l;
  l.append(p.first);
  l.append(p.second);
  return l;
}

class ParallelEnv {
 public:
  ParallelEnv(const std::optional<std::string>& config, std::uint64_t seed,
              const std::vector<std::string>& overrides)
      : config_(resolve(config, overrides)),
        scenario_(env::Scenario::from_config(config_.env())),
        mask_(learner::ModelSpec::from_config(config_).mask),
        env_(scenario_),
        seed_(seed),
        obs_(static_cast<std::size_t>(scenario_.num_uavs) * scenario_.obs_size()),
        rewards_(scenario_.num_uavs),
        actions_(scenario_.num_uavs) {
    for (int i = 0; i < scenario_.num_uavs; ++i) names_.push_back("uav_" + std::to_string(i));
  }

  py::tuple reset(std::optional<std::uint64_t> seed, const py::object& /*options*/) {
    const std::uint64_t s = seed ? *seed : env::rollout_seed(seed_, episodes_++);
    env_.reset(s, obs_.data());
    started_ = true;
    agents_.assign(names_.begin(), names_.end());
    py::dict observations, infos;
    for (int i = 0; i < num_uavs(); ++i) {
      observations[py::str(names_[i])] = obs_row(i);
      infos[py::str(names_[i])] = agent_info(i);
    }
    return py::make_tuple(observations, infos);
  }

  py::tuple step(const py::object& actions_obj) {
    if (!started_) throw std::invalid_argument("step() before reset()");
    if (agents_.empty())
      throw std::invalid_argument("the episode has ended (no agents left): call reset()");
    if (!py::isinstance<py::dict>(actions_obj)) {
      throw std::invalid_argument("actions: expected a dict {agent: action}, e.g. {'uav_0': 1}");
    }
    const py::dict actions = actions_obj.cast<py::dict>();
    std::fill(actions_.begin(), actions_.end(), 0);
    for (auto item : actions) {
      const std::string name = py::str(item.first);
      const int i = agent_index(name);
      if (i < 0 || !env_.active(i)) {
        throw std::invalid_argument("actions: '" + name + "' is not an agent of this episode now " +
                                    "(agents: " + agents_list() + ")");
      }
      actions_[i] = action_value(name, item.second);
    }
    for (int i = 0; i < num_uavs(); ++i) {
      if (env_.active(i) && !actions.contains(py::str(names_[i]))) {
        throw std::invalid_argument("actions: no action for '" + names_[i] +
                                    "' (agents: " + agents_list() + ")");
      }
    }
    const env::StepResult result = env_.step(actions_.data(), obs_.data(), rewards_.data());
    py::dict observations, rewards, terminations, truncations, infos;
    std::vector<std::string> still;
    for (int i = 0; i < num_uavs(); ++i) {
      if (!env_.acted_last_step(i)) continue;
      const py::str name(names_[i]);
      const bool terminated =
          env_.crashed_last_step(i) || env_.failed_last_step(i) || result.terminated;
      const bool truncated = !terminated && result.truncated;
      observations[name] = obs_row(i);
      rewards[name] = rewards_[i];
      terminations[name] = terminated;
      truncations[name] = truncated;
      py::dict info = agent_info(i);
      info["crashed"] = env_.crashed_last_step(i);
      info["failed"] = env_.failed_last_step(i);
      if (env_.done()) info["episode"] = episode_summary();
      infos[name] = info;
      if (!terminated && !truncated) still.push_back(names_[i]);
    }
    agents_ = std::move(still);
    return py::make_tuple(observations, rewards, terminations, truncations, infos);
  }

  // The mission as an episode log's "episode" line describes it.
  py::dict mission() const {
    py::dict d;
    d["seed"] = env_.seed();
    py::list obstacles, starts, conditions, thresholds;
    for (int c = 0; c < scenario_.num_cells(); ++c) {
      if (env_.obstacle(c)) obstacles.append(xy({c % scenario_.width, c / scenario_.width}));
    }
    for (int i = 0; i < num_uavs(); ++i) {
      starts.append(xy(env_.start(i)));
      conditions.append(env_.start_condition(i));
      thresholds.append(env_.threshold(i));
    }
    d["obstacles"] = obstacles;
    d["starts"] = starts;
    d["conditions"] = conditions;
    d["thresholds"] = thresholds;
    d["wind"] = py::make_tuple(env_.wind()[0], env_.wind()[1]);
    py::list sudden, shift;
    if (const auto& f = env_.sudden_failure()) {
      sudden.append(f->uav);
      sudden.append(f->step);
    }
    if (const auto& w = env_.wind_shift()) {
      shift.append(w->step);
      shift.append(w->wind[0]);
      shift.append(w->wind[1]);
    }
    d["sudden_failure"] = sudden;
    d["wind_shift"] = shift;
    return d;
  }

  // The current state, as a step line of the episode log has it.
  py::dict state() const {
    py::dict d;
    py::list positions, active, conditions;
    for (int i = 0; i < num_uavs(); ++i) {
      positions.append(xy(env_.position(i)));
      active.append(env_.active(i));
      conditions.append(env_.condition(i));
    }
    d["t"] = env_.steps();
    d["positions"] = positions;
    d["active"] = active;
    d["conditions"] = conditions;
    d["wind"] = py::make_tuple(env_.wind()[0], env_.wind()[1]);
    d["reason"] = env::end_reason_name(env_.end_reason());
    d["coverage"] = env_.coverage();
    d["return"] = env_.episode_return();
    return d;
  }

  int num_uavs() const { return scenario_.num_uavs; }
  int obs_size() const { return scenario_.obs_size(); }
  const std::vector<std::string>& agents() const { return agents_; }
  const std::vector<std::string>& possible_agents() const { return names_; }
  const pb::Config& config() const { return config_; }

  int agent_index(const std::string& name) const {
    const auto it = std::find(names_.begin(), names_.end(), name);
    return it == names_.end() ? -1 : static_cast<int>(it - names_.begin());
  }
  void check_agent(const std::string& name) const {
    if (agent_index(name) < 0) {
      throw std::invalid_argument("agent '" + name + "': expected one of uav_0 to uav_" +
                                  std::to_string(num_uavs() - 1));
    }
  }

 private:
  std::string agents_list() const {
    std::string s;
    for (const auto& a : agents_) s += (s.empty() ? "" : ", ") + a;
    return s.empty() ? "none" : s;
  }

  std::int32_t action_value(const std::string& name, const py::handle& value) const {
    long long a = 0;
    // Python ints and NumPy integer scalars; not floats or bools.
    if (py::isinstance<py::bool_>(value) ||
        !(py::isinstance<py::int_>(value) || py::hasattr(value, "__index__"))) {
      throw std::invalid_argument("action of '" + name +
                                  "': " + py::repr(value).cast<std::string>() +
                                  "; expected an integer 0 to 3 (N, E, S, W)");
    }
    a = py::int_(py::reinterpret_borrow<py::object>(value).attr("__index__")()).cast<long long>();
    if (a < 0 || a >= env::kNumActions) {
      throw std::invalid_argument("action of '" + name + "': " + std::to_string(a) +
                                  "; expected 0 to 3 (N, E, S, W)");
    }
    return static_cast<std::int32_t>(a);
  }

  py::array obs_row(int i) const {
    py::array_t<float> out(obs_size());
    std::copy_n(obs_.data() + static_cast<std::size_t>(i) * obs_size(), obs_size(),
                out.mutable_data());
    return out;
  }

  py::dict agent_info(int i) const {
    py::array_t<bool> mask(env::kNumActions);
    const unsigned bits = mask_.allowed(obs_.data() + static_cast<std::size_t>(i) * obs_size());
    for (int j = 0; j < env::kNumActions; ++j) mask.mutable_data()[j] = (bits >> j) & 1u;
    py::dict info;
    info["action_mask"] = mask;
    return info;
  }

  py::dict episode_summary() const {
    py::dict e;
    e["seed"] = env_.seed();
    e["return"] = env_.episode_return();
    e["length"] = env_.steps();
    e["coverage"] = env_.coverage();
    e["reason"] = env::end_reason_name(env_.end_reason());
    return e;
  }

  pb::Config config_;
  env::Scenario scenario_;
  learner::ActionMask mask_;
  env::CoverageEnv env_;
  std::uint64_t seed_;
  int episodes_ = 0;  // resets without a seed so far
  bool started_ = false;
  std::vector<std::string> names_, agents_;
  std::vector<float> obs_, rewards_;
  std::vector<std::int32_t> actions_;
};

}  // namespace

void bind_parallel_env(py::module_& m) {
  py::class_<ParallelEnv>(m, "ParallelEnv", R"doc(
One coverage mission behind PettingZoo's Parallel API.

reset(seed=None, options=None) -> (observations, infos); step(actions) ->
(observations, rewards, terminations, truncations, infos), dicts keyed by
agent (uav_0, ...). infos[agent]["action_mask"]: bool [4] (model.action_mask).
Without a seed, the k-th reset is episode k of `swarmrl rollout --seed SEED`;
reset(seed=X) starts the mission an episode log's line "seed": X describes.)doc")
      .def(py::init<const std::optional<std::string>&, std::uint64_t,
                    const std::vector<std::string>&>(),
           py::arg("config") = py::none(), py::arg("seed") = 0,
           py::arg("overrides") = std::vector<std::string>{})
      .def("reset", &ParallelEnv::reset, py::arg("seed") = py::none(),
           py::arg("options") = py::none())
      .def("step", &ParallelEnv::step, py::arg("actions"))
      .def(
          "observation_space",
          [](const ParallelEnv& e, const std::string& agent) {
            e.check_agent(agent);
            return box_space(-1.0f, 1.0f, e.obs_size());
          },
          py::arg("agent"))
      .def(
          "action_space",
          [](const ParallelEnv& e, const std::string& agent) {
            e.check_agent(agent);
            return discrete_space(env::kNumActions);
          },
          py::arg("agent"))
      .def("mission", &ParallelEnv::mission,
           "The current mission: seed, obstacles, starts, conditions, wind, thresholds, "
           "sudden_failure, wind_shift (as an episode log's episode line).")
      .def("state", &ParallelEnv::state,
           "The current state: t, positions, active, conditions, wind, reason, coverage, return.")
      .def_property_readonly("agents", &ParallelEnv::agents)
      .def_property_readonly("possible_agents", &ParallelEnv::possible_agents)
      .def_property_readonly("num_agents", [](const ParallelEnv& e) { return e.agents().size(); })
      .def_property_readonly("max_num_agents", &ParallelEnv::num_uavs)
      .def_property_readonly("obs_size", &ParallelEnv::obs_size)
      .def_property_readonly("metadata",
                             [](const ParallelEnv&) {
                               py::dict d;
                               d["name"] = "swarmrl_coverage_v0";
                               d["render_modes"] = py::list();
                               return d;
                             })
      .def_property_readonly("render_mode", [](const ParallelEnv&) { return py::none(); })
      .def_property_readonly("config_text",
                             [](const ParallelEnv& e) { return config::to_text(e.config()); });
}

}  // namespace swarmrl::python
