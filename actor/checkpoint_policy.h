// A trained policy as an env::Policy (for `swarmrl eval`, `render`,
// `rollout --policy checkpoint:PATH`): the checkpoint's weights and model
// config, acting greedily (`deterministic`) or by sampling its own PRNG.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "env/policy.h"
#include "env/rng.h"
#include "env/scenario.h"
#include "idl/swarmrl.pb.h"
#include "learner/actor_critic.h"

namespace swarmrl::actor {

class CheckpointPolicy final : public env::Policy {
 public:
  // Reads and verifies `path` (learner::CheckpointError on a bad file) and
  // checks that its model fits `scenario`'s observations (std::invalid_argument).
  CheckpointPolicy(const std::string& path, const env::Scenario& scenario, bool deterministic,
                   std::uint64_t seed);
  // A checkpoint already in memory (std::invalid_argument if it does not fit
  // `scenario`), e.g. learner::untrained_checkpoint() of a run's config for a
  // UAV that flies the weights a learner publishes (set_weights()).
  CheckpointPolicy(pb::Checkpoint checkpoint, const env::Scenario& scenario, bool deterministic,
                   std::uint64_t seed);

  void act(const env::CoverageEnv& env, const float* obs, std::int32_t* actions) override;
  // The action of UAV `uav` alone (a fielded UAV, `swarmrl uav`): `obs` holds
  // num_uavs rows like act()'s, of which only row `uav` is read for the
  // answer. The forward pass runs on all rows, as act()'s does, so that UAV
  // `uav`'s logits are computed exactly as in a rollout (a one-column product
  // takes another kernel, whose float sums may differ in the last bit).
  std::int32_t act_one(const float* obs, int num_uavs, int uav);

  const pb::Checkpoint& checkpoint() const { return checkpoint_; }
  // The action mask it acts under: the checkpoint's rule, read with the
  // layout of the scenario it flies.
  const learner::ActionMask& mask() const { return model_.model().spec().mask; }
  // Replaces the weights (as many as the model has) and their policy version.
  void set_weights(std::span<const float> weights, std::int64_t version);
  std::int64_t policy_version() const { return model_.version(); }
  std::int64_t num_params() const { return model_.model().num_params(); }

 private:
  std::int32_t choose(const float* logits);  // greedy or sampled

  pb::Checkpoint checkpoint_;
  learner::InferenceModel model_;
  bool deterministic_;
  env::Rng rng_;
};

}  // namespace swarmrl::actor
