// swarmrl.Policy: a checkpoint of the C++ trainer (learner/checkpoint.h) for
// batches of observations: the same InferenceModel the actors and
// `swarmrl eval --policy checkpoint:PATH` act with, and its action mask.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "env/obs_layout.h"
#include "env/rng.h"
#include "env/scenario.h"
#include "idl/config_io.h"
#include "learner/actor_critic.h"
#include "learner/categorical.h"
#include "learner/checkpoint.h"
#include "python/bindings.h"

namespace swarmrl::python {
namespace {

using FloatRows = py::array_t<float, py::array::c_style | py::array::forcecast>;

// The checkpoint's network with the action mask of the env it flies: LOCAL's
// neighbour offsets are divided by the flown grid's width - 1 and height - 1
// (docs/environment.md, "observation: LOCAL"), so a shield read with the
// trained grid's layout misjudges who is next to whom on another grid (the
// same as actor/checkpoint_policy.cpp).
learner::ModelSpec spec_for(const pb::Checkpoint& ckpt, const std::string& path,
                            const std::optional<std::string>& config,
                            const std::vector<std::string>& overrides) {
  learner::ModelSpec spec = learner::ModelSpec::from_config(ckpt.config());
  if (!config && overrides.empty()) return spec;
  const env::Scenario flown = env::Scenario::from_config(resolve(config, overrides).env());
  if (flown.obs_size() != spec.obs_size) {
    throw std::invalid_argument("checkpoint '" + path + "' was trained on observations of size " +
                                std::to_string(spec.obs_size) + "; the config's env has " +
                                std::to_string(flown.obs_size()) +
                                ": fly it on an env of its observation settings");
  }
  spec.mask = learner::ActionMask::from_config(ckpt.config().model(), env::ObsLayout::of(flown));
  return spec;
}

class Policy {
 public:
  Policy(const std::string& path, std::uint64_t seed, const std::optional<std::string>& config,
         const std::vector<std::string>& overrides)
      : checkpoint_(learner::read_checkpoint(path)),
        spec_(spec_for(checkpoint_, path, config, overrides)),
        rng_(env::derive_seed(seed, 0xC4E7)) {
    const learner::ActorCritic model(spec_);
    if (checkpoint_.weights_size() != model.num_params()) {
      throw learner::CheckpointError(
          "checkpoint '" + path + "': " + std::to_string(checkpoint_.weights_size()) +
          " weights; its model config has " + std::to_string(model.num_params()));
    }
  }

  int obs_size() const { return spec_.obs_size; }
  int num_actions() const { return spec_.num_actions; }
  const pb::Checkpoint& checkpoint() const { return checkpoint_; }

  // Logits [n, num_actions], masked by the checkpoint's model.action_mask.
  py::array logits(const FloatRows& obs) {
    const int n = rows(obs);
    model(n).evaluate_policy(obs.data(), n);
    py::array_t<float> out({n, spec_.num_actions});
    std::copy_n(model_->logits(), static_cast<std::size_t>(n) * spec_.num_actions,
                out.mutable_data());
    return out;
  }

  py::array values(const FloatRows& obs) {
    const int n = rows(obs);
    model(n).evaluate(obs.data(), n);
    py::array_t<float> out(n);
    std::copy_n(model_->values(), n, out.mutable_data());
    return out;
  }

  // (actions int32 [n], log-probabilities float32 [n]); `mask` (bool [n, 4])
  // removes further actions, as model.action_mask does (ActionMask::kMaskedLogit).
  py::tuple act(const FloatRows& obs, const py::object& mask_obj, bool deterministic) {
    const int n = rows(obs);
    const int k = spec_.num_actions;
    py::array_t<bool, py::array::c_style | py::array::forcecast> mask;
    const bool has_mask = !mask_obj.is_none();
    if (has_mask) {
      mask = mask_obj.cast<py::array_t<bool, py::array::c_style | py::array::forcecast>>();
      if (mask.ndim() != 2 || mask.shape(0) != n || mask.shape(1) != k) {
        throw std::invalid_argument("mask: expected shape (" + std::to_string(n) + ", " +
                                    std::to_string(k) + "), one row per observation");
      }
    }
    model(n).evaluate_policy(obs.data(), n);
    py::array_t<std::int32_t> actions(n);
    py::array_t<float> logp(n);
    std::vector<float> z(k), log_p(k);
    for (int t = 0; t < n; ++t) {
      std::copy_n(model_->logits() + static_cast<std::size_t>(t) * k, k, z.begin());
      if (has_mask) {
        for (int j = 0; j < k; ++j) {
          if (!mask.at(t, j)) z[j] = learner::ActionMask::kMaskedLogit;
        }
      }
      learner::log_softmax(z.data(), k, log_p.data());
      const int a = deterministic ? learner::greedy_action(z.data(), k)
                                  : learner::sample_action(log_p.data(), k, rng_);
      actions.mutable_data()[t] = a;
      logp.mutable_data()[t] = log_p[a];
    }
    return py::make_tuple(actions, logp);
  }

 private:
  int rows(const FloatRows& obs) const {
    if (obs.ndim() != 2 || obs.shape(1) != spec_.obs_size) {
      throw std::invalid_argument("obs: expected shape (n, " + std::to_string(spec_.obs_size) +
                                  "): rows of this checkpoint's observation size");
    }
    return static_cast<int>(obs.shape(0));
  }

  // The inference model, grown to at least n samples.
  learner::InferenceModel& model(int n) {
    if (!model_ || capacity_ < n) {
      capacity_ = std::max(n, 2 * capacity_);
      model_ = std::make_unique<learner::InferenceModel>(spec_, capacity_);
      model_->set_weights(checkpoint_.weights().data(), checkpoint_.weights_size(),
                          checkpoint_.policy_version());
    }
    return *model_;
  }

  pb::Checkpoint checkpoint_;
  learner::ModelSpec spec_;
  env::Rng rng_;
  int capacity_ = 0;
  std::unique_ptr<learner::InferenceModel> model_;
};

}  // namespace

void bind_policy(py::module_& m) {
  py::class_<Policy>(m, "Policy", R"doc(
A checkpoint written by the C++ trainer (runs/NAME/checkpoints/*.ckpt).

Policy(path, seed=0, config=None, overrides=[]): with a config (as VecEnv's:
a configs/*.pbtxt path and --set-style overrides) the action mask reads that
env's grid, for a checkpoint flown on another grid or swarm than it trained
on (LOCAL observations); without one, the checkpoint's own env.

act(obs, mask=None, deterministic=False) -> (actions int32 [n], logp float32 [n])
for float32 observations [n, obs_size]; deterministic takes the most probable
action (as `swarmrl eval --deterministic`), else samples with the policy's
own PRNG (seeded `seed`). values(obs) -> float32 [n]; logits(obs) -> [n, 4].)doc")
      .def(py::init<const std::string&, std::uint64_t, const std::optional<std::string>&,
                    const std::vector<std::string>&>(),
           py::arg("path"), py::arg("seed") = 0, py::arg("config") = py::none(),
           py::arg("overrides") = std::vector<std::string>{})
      .def("act", &Policy::act, py::arg("obs"), py::arg("mask") = py::none(),
           py::arg("deterministic") = false)
      .def("values", &Policy::values, py::arg("obs"))
      .def("logits", &Policy::logits, py::arg("obs"))
      .def_property_readonly("obs_size", &Policy::obs_size)
      .def_property_readonly("num_actions", &Policy::num_actions)
      .def_property_readonly("policy_version",
                             [](const Policy& p) { return p.checkpoint().policy_version(); })
      .def_property_readonly("timesteps_total",
                             [](const Policy& p) { return p.checkpoint().timesteps_total(); })
      .def_property_readonly(
          "config_text", [](const Policy& p) { return config::to_text(p.checkpoint().config()); });
}

}  // namespace swarmrl::python
