// A rollout worker: a copy of the policy for inference and a batch of envs;
// it steps every env `fragment_length` times with the current weights and
// returns the agents' transitions as one TrajectoryFragment (learner/
// fragment.h). Parameter sharing: every UAV of every env acts with the same
// policy, each agent (env, uav) has its own trajectory.
//
// Deterministic given its seeds: env episodes derive from (seed, actor id,
// env id, episode) (env/rng.h), action sampling from its own PRNG.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "env/env_batch.h"
#include "env/rng.h"
#include "env/scenario.h"
#include "learner/actor_critic.h"
#include "learner/fragment.h"

namespace swarmrl::actor {

struct RolloutConfig {
  int num_envs = 8;
  int fragment_length = 50;
  std::uint64_t seed = 0;
  int actor_id = 0;
  // MAX_STEPS ends a segment as a terminal (no bootstrap) instead of a
  // truncation (ppo.max_steps_end TERMINAL, RLlib 1.x).
  bool max_steps_terminal = false;
};

class RolloutWorker {
 public:
  RolloutWorker(const env::Scenario& scenario, const learner::ModelSpec& spec,
                const RolloutConfig& config);

  // Weights of the learner's policy `version` (flat, ActorCritic layout).
  void set_weights(std::span<const float> weights, std::int64_t version);
  void set_weights(const float* weights, std::int64_t count, std::int64_t version);
  std::int64_t policy_version() const { return model_.version(); }

  // Steps every env fragment_length times and writes the transitions (agent
  // by agent, each in time order, every segment closed) into `out`.
  void sample(learner::TrajectoryFragment& out);

  // Restarts every env on a fresh episode stream (after a resume): env
  // seeds derive from (seed, actor id) with `epoch` mixed into the seed.
  void restart_envs(std::uint64_t epoch);

  const env::Rng& rng() const { return rng_; }
  void set_rng_state(const env::Rng::State& state) { rng_.set_state(state); }
  int num_agents() const { return batch_->num_agents(); }
  int transitions_per_fragment_max() const { return config_.fragment_length * batch_->num_agents(); }
  const RolloutConfig& config() const { return config_; }
  std::int64_t fragments_sampled() const { return sequence_; }

 private:
  env::Scenario scenario_;
  RolloutConfig config_;
  std::unique_ptr<env::EnvBatch> batch_;
  learner::InferenceModel model_;
  env::Rng rng_;
  std::int64_t sequence_ = 0;

  // Step-major buffers of one fragment: [t * num_agents + agent].
  std::vector<float> obs_, logits_, logp_, values_, rewards_, bootstrap_;
  std::vector<std::int32_t> actions_;
  std::vector<std::uint8_t> acted_, terminated_, truncated_;
  std::vector<float> gather_obs_;   // final observations of truncated agents
  std::vector<int> gather_index_;
};

}  // namespace swarmrl::actor
