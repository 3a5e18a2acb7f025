// A trained policy as an env::Policy (for `swarmrl eval`, `render`,
// `rollout --policy checkpoint:PATH`): the checkpoint's weights and model
// config, acting greedily (`deterministic`) or by sampling its own PRNG.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "actor_critic.h"
#include "policy.h"
#include "random.h"
#include "scenario.h"
#include "swarmrl.pb.h"

namespace swarmrl::actor {

class CheckpointPolicy final : public env::Policy {
 public:
  // Reads and verifies `path` (learner::CheckpointError on a bad file) and
  // checks that its model fits `scenario`'s observations (std::invalid_argument).
  CheckpointPolicy(const std::string& path, const env::Scenario& scenario, bool deterministic,
                   std::uint64_t seed);

  void act(const env::CoverageEnv& env, const float* obs, std::int32_t* actions) override;

  const pb::Checkpoint& checkpoint() const { return checkpoint_; }

 private:
  pb::Checkpoint checkpoint_;
  learner::InferenceModel model_;
  bool deterministic_;
  learner::Rng rng_;
};

}  // namespace swarmrl::actor
