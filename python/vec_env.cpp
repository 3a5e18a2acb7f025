// swarmrl.VecEnv: env::EnvBatch in EnvPool's shape. Every array step() and
// reset() return is a read-only NumPy view of a buffer the batch (or this
// class) writes in place: the same array objects on every call until
// reset(seed=...) makes a new batch, so a step allocates no NumPy array.
// With out=(obs, rewards, terminated, truncated, action_mask) the results
// are copied into the caller's arrays instead (one memcpy each), e.g. the
// rows of a rollout buffer.
#include <algorithm>
#include <cstring>
#include <memory>
#include <string>

#include "env/env_batch.h"
#include "env/rng.h"
#include "idl/config_io.h"
#include "learner/actor_critic.h"
#include "python/bindings.h"

namespace swarmrl::python {
namespace {

// One batch and the masks of its current observations; views point into it
// and keep it alive, so an array handed out before reset(seed=...) never dangles.
struct Buffers {
  Buffers(const env::Scenario& scenario, int num_envs, std::uint64_t seed)
      : batch(scenario, num_envs, seed),
        mask(static_cast<std::size_t>(batch.num_agents()) * env::kNumActions, 1) {}
  env::EnvBatch batch;
  std::vector<std::uint8_t> mask;  // [agent][action]: 1 allowed
};

// The arrays over one Buffers, made once.
struct Views {
  py::array obs, rewards, terminated, truncated, mask, final_obs, acted, active;
};

class VecEnv {
 public:
  VecEnv(const std::optional<std::string>& config, int num_envs, std::uint64_t seed,
         const std::vector<std::string>& overrides)
      : config_(resolve(config, overrides)),
        scenario_(env::Scenario::from_config(config_.env())),
        mask_(learner::ModelSpec::from_config(config_).mask),
        seed_(seed) {
    if (num_envs < 1 || num_envs > 65536) {
      throw std::invalid_argument("num_envs: " + std::to_string(num_envs) +
                                  "; expected 1 to 65536");
    }
    num_envs_ = num_envs;
    make_batch(seed);
  }

  int num_envs() const { return num_envs_; }
  int num_uavs() const { return scenario_.num_uavs; }
  int num_agents() const { return num_envs_ * scenario_.num_uavs; }
  int obs_size() const { return scenario_.obs_size(); }
  std::uint64_t seed() const { return seed_; }
  const pb::Config& config() const { return config_; }

  // Gymnasium's reset: the first call after construction (or after
  // reset(seed=S), which makes a new batch seeded S) returns episode 0 of
  // every env; each later call starts every env's next episode.
  py::tuple reset(std::optional<std::uint64_t> seed, const py::object& out) {
    if (seed) {
      seed_ = *seed;
      make_batch(*seed);
    } else if (!fresh_) {
      buffers_->batch.reset_all();
      update_mask();
    }
    fresh_ = false;
    py::dict info;
    info["action_mask"] = views_.mask;
    if (out.is_none()) return py::make_tuple(views_.obs, info);
    py::array obs = out_buffer<float>(out, "out", {num_agents(), obs_size()});
    std::memcpy(obs.mutable_data(), buffers_->batch.observations(),
                sizeof(float) * static_cast<std::size_t>(obs.size()));
    return py::make_tuple(obs, info);
  }

  py::tuple step(const py::object& actions_in, const py::object& out) {
    const std::int32_t* actions = checked_actions(actions_in);
    {
      py::gil_scoped_release release;
      buffers_->batch.step(actions);
      update_mask();
      const std::uint8_t* acted = buffers_->batch.acted();
      for (int a = 0; a < num_agents(); ++a) agent_steps_ += acted[a];
    }
    fresh_ = false;
    py::dict info = step_info();
    if (out.is_none()) {
      return py::make_tuple(views_.obs, views_.rewards, views_.terminated, views_.truncated, info);
    }
    return copy_out(out, info);
  }

  const Views& views() const { return views_; }
  std::int64_t agent_steps() const { return agent_steps_; }
  // A seeded mission in one env, in place of its current episode; its rows of
  // obs and action_mask are rewritten in place.
  void reset_env(int env, std::uint64_t seed) {
    check_env(env);
    buffers_->batch.reset_env_to(env, seed);
    update_mask();
  }

  std::uint64_t episode_seed(int env, std::uint64_t episode) const {
    check_env(env);
    return env::episode_seed(seed_, 0, static_cast<std::uint64_t>(env), episode);
  }
  std::uint64_t current_seed(int env) const {
    check_env(env);
    return buffers_->batch.env(env).seed();
  }
  std::uint64_t episode_index(int env) const {
    check_env(env);
    return buffers_->batch.episode_index(env);
  }

 private:
  void make_batch(std::uint64_t seed) {
    buffers_ = std::make_shared<Buffers>(scenario_, num_envs_, seed);
    fresh_ = true;
    update_mask();
    // The capsule owns a reference to the buffers: every view keeps them alive.
    auto* holder = new std::shared_ptr<Buffers>(buffers_);
    py::capsule owner(holder, [](void* p) { delete static_cast<std::shared_ptr<Buffers>*>(p); });
    const env::EnvBatch& b = buffers_->batch;
    const py::ssize_t n = b.num_agents(), k = env::kNumActions, o = b.obs_size();
    views_.obs = view(b.observations(), {n, o}, owner);
    views_.final_obs = view(b.final_observations(), {n, o}, owner);
    views_.rewards = view(b.rewards(), {n}, owner);
    views_.terminated = bool_view(b.terminated(), {n}, owner);
    views_.truncated = bool_view(b.truncated(), {n}, owner);
    views_.acted = bool_view(b.acted(), {n}, owner);
    views_.active = bool_view(b.active(), {n}, owner);
    views_.mask = bool_view(buffers_->mask.data(), {n, k}, owner);
  }

  void update_mask() {
    if (mask_.mode() == learner::MaskMode::kNone) return;  // all ones since construction
    const env::EnvBatch& b = buffers_->batch;
    const float* obs = b.observations();
    const std::uint8_t* active = b.active();
    std::uint8_t* out = buffers_->mask.data();
    for (int a = 0; a < b.num_agents(); ++a) {
      // An inactive agent's row is stale and its action ignored: every move.
      const unsigned bits =
          active[a] ? mask_.allowed(obs + static_cast<std::size_t>(a) * b.obs_size()) : 0xFu;
      for (int j = 0; j < env::kNumActions; ++j) out[a * env::kNumActions + j] = (bits >> j) & 1u;
    }
  }

  void check_env(int env) const {
    if (env < 0 || env >= num_envs_) {
      throw py::index_error("env " + std::to_string(env) + ": expected 0 to " +
                            std::to_string(num_envs_ - 1));
    }
  }

  // The actions as int32, validated before the batch is touched, so a bad
  // entry never leaves some envs stepped and others not. Entries of agents
  // that are inactive are ignored, as EnvBatch ignores them.
  const std::int32_t* checked_actions(const py::object& actions_in) {
    const std::int32_t* actions = int32_vector(actions_in.ptr());
    if (!actions) actions = converted_actions(actions_in);
    const std::uint8_t* active = buffers_->batch.active();
    for (int a = 0; a < num_agents(); ++a) {
      if (active[a] && (actions[a] < 0 || actions[a] >= env::kNumActions)) {
        throw std::invalid_argument(
            "actions[" + std::to_string(a) + "] = " + std::to_string(actions[a]) + " (env " +
            std::to_string(a / num_uavs()) + ", uav " + std::to_string(a % num_uavs()) +
            "): expected 0 to 3 (N, E, S, W) for an active agent");
      }
    }
    return actions;
  }

  // The data of a C-contiguous native int32 NumPy vector of num_agents()
  // entries, else nullptr. Read off NumPy's structs: this runs every step and
  // makes no Python object.
  const std::int32_t* int32_vector(PyObject* obj) const {
    if (!py::detail::npy_api::get().PyArray_Check_(obj)) return nullptr;
    const auto* a = py::detail::array_proxy(obj);
    const auto* d = py::detail::array_descriptor_proxy(a->descr);
    const bool fits = d->type_num == py::detail::npy_api::NPY_INT32_ && d->byteorder != '>' &&
                      a->nd == 1 && a->dimensions[0] == num_agents() &&
                      (a->flags & py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_);
    return fits ? reinterpret_cast<const std::int32_t*>(a->data) : nullptr;
  }

  // Any other integer array (or sequence) of the right shape, converted.
  const std::int32_t* converted_actions(const py::object& obj) {
    const py::array actions_in = py::module_::import("numpy").attr("asarray")(obj);
    const py::dtype dtype = actions_in.dtype();
    if (dtype.kind() != 'i' && dtype.kind() != 'u') {
      throw std::invalid_argument("actions: dtype " + dtype.attr("name").cast<std::string>() +
                                  "; expected integers (int32 avoids a conversion)");
    }
    if (actions_in.ndim() != 1 || actions_in.shape(0) != num_agents()) {
      std::string shape = "(";
      for (py::ssize_t d = 0; d < actions_in.ndim(); ++d) {
        shape += (d ? ", " : "") + std::to_string(actions_in.shape(d));
      }
      shape += actions_in.ndim() == 1 ? ",)" : ")";
      throw std::invalid_argument("actions: shape " + shape + "; expected (" +
                                  std::to_string(num_agents()) +
                                  ",), one per agent (num_envs * num_uavs, agent = env * " +
                                  std::to_string(num_uavs()) + " + uav)");
    }
    converted_ = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>(actions_in);
    return converted_.data();
  }

  py::dict step_info() const {
    py::dict info;
    info[keys_.action_mask] = views_.mask;
    info[keys_.acted] = views_.acted;
    info[keys_.active] = views_.active;
    info[keys_.final_obs] = views_.final_obs;
    const auto& finished = buffers_->batch.finished();
    if (finished.empty()) return info;
    py::list episodes;
    for (const env::EpisodeSummary& s : finished) {
      py::dict e;
      e[keys_.env] = s.env;
      e[keys_.seed] = s.seed;
      e[keys_.episode_return] = s.episode_return;
      e[keys_.length] = s.length;
      e[keys_.coverage] = s.coverage;
      e[keys_.reason] = keys_.reasons[static_cast<int>(s.reason)];
      e[keys_.crashed_uavs] = s.crashed_uavs;
      episodes.append(std::move(e));
    }
    info[keys_.episodes] = episodes;
    return info;
  }

  // A caller's output array: exactly this dtype and shape, C-contiguous, writeable.
  template <typename T>
  py::array out_buffer(const py::object& obj, const std::string& name,
                       std::vector<py::ssize_t> shape, const char* dtype_name = nullptr) const {
    if (!py::isinstance<py::array>(obj)) {
      throw std::invalid_argument(name + ": expected a NumPy array");
    }
    py::array a = obj.cast<py::array>();
    const py::dtype want = dtype_name ? py::dtype(dtype_name) : py::dtype::of<T>();
    bool ok = a.dtype().is(want) && a.ndim() == static_cast<py::ssize_t>(shape.size()) &&
              (a.flags() & py::array::c_style) && a.writeable();
    for (std::size_t d = 0; ok && d < shape.size(); ++d) ok = a.shape(d) == shape[d];
    if (!ok) {
      std::string s;
      for (auto v : shape) s += std::to_string(v) + ",";
      throw std::invalid_argument(name + ": expected a writeable C-contiguous " +
                                  want.attr("name").cast<std::string>() + " array of shape (" + s +
                                  ")");
    }
    return a;
  }

  py::tuple copy_out(const py::object& out, py::dict& info) {
    if (!py::isinstance<py::tuple>(out) || py::len(out) != 5) {
      throw std::invalid_argument(
          "out: expected a tuple (obs, rewards, terminated, truncated, action_mask)");
    }
    const py::tuple t = out.cast<py::tuple>();
    const py::ssize_t n = num_agents();
    py::array obs = out_buffer<float>(t[0], "out[0] (obs)", {n, obs_size()});
    py::array rew = out_buffer<float>(t[1], "out[1] (rewards)", {n});
    py::array term = out_buffer<bool>(t[2], "out[2] (terminated)", {n}, "bool");
    py::array trunc = out_buffer<bool>(t[3], "out[3] (truncated)", {n}, "bool");
    py::array mask = out_buffer<bool>(t[4], "out[4] (action_mask)", {n, env::kNumActions}, "bool");
    const env::EnvBatch& b = buffers_->batch;
    std::memcpy(obs.mutable_data(), b.observations(), sizeof(float) * obs.size());
    std::memcpy(rew.mutable_data(), b.rewards(), sizeof(float) * n);
    std::memcpy(term.mutable_data(), b.terminated(), n);
    std::memcpy(trunc.mutable_data(), b.truncated(), n);
    std::memcpy(mask.mutable_data(), buffers_->mask.data(), mask.size());
    info["action_mask"] = mask;
    return py::make_tuple(obs, rew, term, trunc, info);
  }

  pb::Config config_;
  env::Scenario scenario_;
  learner::ActionMask mask_;
  std::uint64_t seed_;
  int num_envs_ = 0;
  bool fresh_ = true;  // no step or reset since the batch was made
  std::shared_ptr<Buffers> buffers_;
  Views views_;
  py::array_t<std::int32_t> converted_;  // actions of another dtype, as int32
  std::int64_t agent_steps_ = 0;         // agents that acted, over every step so far
  // The info dicts' keys and the end reasons' names, made once rather than
  // every step: with short episodes (random actions) the summaries are most
  // of a step's Python work.
  struct Keys {
    py::str action_mask{"action_mask"}, acted{"acted"}, active{"active"}, final_obs{"final_obs"},
        episodes{"episodes"}, env{"env"}, seed{"seed"}, episode_return{"return"}, length{"length"},
        coverage{"coverage"}, reason{"reason"}, crashed_uavs{"crashed_uavs"};
    std::vector<py::str> reasons;  // by EndReason
    Keys() {
      for (auto r : {env::EndReason::None, env::EndReason::Complete, env::EndReason::Inefficient,
                     env::EndReason::AllCrashed, env::EndReason::MaxSteps}) {
        reasons.emplace_back(env::end_reason_name(r));
      }
    }
  } keys_;
};

}  // namespace

void bind_vec_env(py::module_& m) {
  py::class_<VecEnv>(m, "VecEnv", R"doc(
num_envs coverage missions stepped together (env::EnvBatch), EnvPool's shape.

Agent a = env * num_uavs + uav. reset() -> (obs, info); step(actions) ->
(obs, rewards, terminated, truncated, info): obs float32 [N, obs_size],
rewards float32 [N], terminated/truncated bool [N], info["action_mask"]
bool [N, 4] (model.action_mask; all True for NO_MASK), info["acted"],
info["active"], info["final_obs"] (the observation before an auto-reset,
for rows terminated or truncated) and, when episodes ended,
info["episodes"]: a dict per ended episode (env, seed, return, length,
coverage, reason, crashed_uavs). The arrays are read-only views of buffers
written in place, the same objects every call; pass out=(obs, rewards,
terminated, truncated, action_mask) to have them copied into yours. Envs
auto-reset; episode e of env k is seeded episode_seed(k, e).)doc")
      .def(py::init<const std::optional<std::string>&, int, std::uint64_t,
                    const std::vector<std::string>&>(),
           py::arg("config") = py::none(), py::arg("num_envs") = 1, py::arg("seed") = 0,
           py::arg("overrides") = std::vector<std::string>{})
      .def("reset", &VecEnv::reset, py::arg("seed") = py::none(), py::arg("out") = py::none())
      .def("step", &VecEnv::step, py::arg("actions"), py::arg("out") = py::none())
      .def("reset_env", &VecEnv::reset_env, py::arg("env"), py::arg("seed"),
           "Starts env `env` on the mission of reset seed `seed` (the `seed` of an episode "
           "line of a `swarmrl rollout` log) in place of its current episode; its rows of obs "
           "and action_mask are rewritten in place. Its next auto-reset goes on with "
           "episode_seed(env, e) of the next episode index.")
      .def("episode_seed", &VecEnv::episode_seed, py::arg("env"), py::arg("episode"),
           "The reset seed of episode `episode` of env `env` (env/rng.h episode_seed).")
      .def("current_seed", &VecEnv::current_seed, py::arg("env"),
           "The reset seed of env `env`'s current episode.")
      .def("episode_index", &VecEnv::episode_index, py::arg("env"))
      .def_property_readonly("num_envs", &VecEnv::num_envs)
      .def_property_readonly("num_uavs", &VecEnv::num_uavs)
      .def_property_readonly("num_agents", &VecEnv::num_agents)
      .def_property_readonly("obs_size", &VecEnv::obs_size)
      .def_property_readonly("num_actions", [](const VecEnv&) { return env::kNumActions; })
      .def_property_readonly("seed", &VecEnv::seed)
      .def_property_readonly("agent_steps", &VecEnv::agent_steps,
                             "Agents that acted (transitions), over every step so far.")
      .def_property_readonly("observations", [](const VecEnv& e) { return e.views().obs; })
      .def_property_readonly("action_mask", [](const VecEnv& e) { return e.views().mask; })
      .def_property_readonly("active", [](const VecEnv& e) { return e.views().active; })
      .def_property_readonly("acted", [](const VecEnv& e) { return e.views().acted; })
      .def_property_readonly("final_observations",
                             [](const VecEnv& e) { return e.views().final_obs; })
      .def_property_readonly("single_observation_shape",
                             [](const VecEnv& e) { return py::make_tuple(e.obs_size()); })
      .def_property_readonly("single_observation_space",
                             [](const VecEnv& e) { return box_space(-1.0f, 1.0f, e.obs_size()); })
      .def_property_readonly("single_action_space",
                             [](const VecEnv&) { return discrete_space(env::kNumActions); })
      .def_property_readonly("config_text",
                             [](const VecEnv& e) { return config::to_text(e.config()); });
}

}  // namespace swarmrl::python
