#include "actor/checkpoint_policy.h"

#include <stdexcept>

#include "env/coverage_env.h"
#include "learner/categorical.h"
#include "learner/checkpoint.h"

namespace swarmrl::actor {
namespace {

pb::Checkpoint fit_for(pb::Checkpoint ckpt, const std::string& what,
                       const env::Scenario& scenario) {
  if (ckpt.obs_size() != scenario.obs_size() || ckpt.num_actions() != env::kNumActions) {
    throw std::invalid_argument(
        what + " was trained on observations of size " + std::to_string(ckpt.obs_size()) +
        "; this scenario's are " + std::to_string(scenario.obs_size()) +
        " (PAPER: width*height + 31 + 4*(num_uavs-1); LOCAL: the same for every grid and "
        "swarm, (2*view_radius+1)^2 + coarse_blocks^2 + 4*neighbours + 30): evaluate it with "
        "its run's observation settings");
  }
  return ckpt;
}

// The checkpoint's network, with the action mask of the scenario it flies:
// LOCAL's neighbour offsets are divided by the flown grid's width - 1 and
// height - 1 (docs/environment.md, "observation: LOCAL"), so a shield read
// with the trained grid's layout misjudges who is next to whom on another.
learner::ModelSpec spec_of(const pb::Checkpoint& ckpt, const env::Scenario& scenario) {
  learner::ModelSpec spec = learner::ModelSpec::from_config(ckpt.config());
  spec.mask = learner::ActionMask::from_config(ckpt.config().model(), env::ObsLayout::of(scenario));
  return spec;
}

}  // namespace

CheckpointPolicy::CheckpointPolicy(const std::string& path, const env::Scenario& scenario,
                                   bool deterministic, std::uint64_t seed)
    : CheckpointPolicy(
          fit_for(learner::read_checkpoint(path), "checkpoint '" + path + "'", scenario), scenario,
          deterministic, seed) {}

CheckpointPolicy::CheckpointPolicy(pb::Checkpoint checkpoint, const env::Scenario& scenario,
                                   bool deterministic, std::uint64_t seed)
    : checkpoint_(fit_for(std::move(checkpoint), "the policy", scenario)),
      model_(spec_of(checkpoint_, scenario), scenario.num_uavs),
      deterministic_(deterministic),
      rng_(env::derive_seed(seed, 0xC4E7)) {
  model_.set_weights(checkpoint_.weights().data(), checkpoint_.weights_size(),
                     checkpoint_.policy_version());
}

void CheckpointPolicy::set_weights(std::span<const float> weights, std::int64_t version) {
  model_.set_weights(weights, version);
}

void CheckpointPolicy::act(const env::CoverageEnv& env, const float* obs, std::int32_t* actions) {
  const int n = env.num_uavs();
  const int k = env::kNumActions;
  model_.evaluate_policy(obs, n);
  for (int i = 0; i < n; ++i) actions[i] = env.active(i) ? choose(model_.logits() + i * k) : 0;
}

std::int32_t CheckpointPolicy::act_one(const float* obs, int num_uavs, int uav) {
  model_.evaluate_policy(obs, num_uavs);
  return choose(model_.logits() + uav * env::kNumActions);
}

std::int32_t CheckpointPolicy::choose(const float* logits) {
  const int k = env::kNumActions;
  if (deterministic_) return learner::greedy_action(logits, k);
  float log_probs[env::kNumActions];
  learner::log_softmax(logits, k, log_probs);
  return learner::sample_action(log_probs, k, rng_);
}

}  // namespace swarmrl::actor
