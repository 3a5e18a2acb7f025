// Runs N episodes of a Policy on one CoverageEnv and reports every reset,
// step and end to sinks (the episode log, the evaluation metrics). Used by
// `swarmrl rollout` and `swarmrl eval`; episode k is reset with
// rollout_seed(seed, k) = episode_seed(seed, 0, 0, k), i.e. the seeds of env 0
// of EnvBatch(scenario, B, seed).
#pragma once

#include <cstdint>
#include <vector>

#include "env/coverage_env.h"
#include "env/policy.h"
#include "env/rng.h"

namespace swarmrl::env {

class EpisodeSink {
 public:
  virtual ~EpisodeSink() = default;
  // After reset; obs: every UAV's reset observation.
  virtual void on_begin(const CoverageEnv& /*env*/, int /*episode*/, const float* /*obs*/) {}
  // After each step; the env holds the step's actions, crashes and rewards.
  virtual void on_step(const CoverageEnv& /*env*/, const StepResult& /*result*/,
                       const float* /*obs*/) {}
  virtual void on_end(const CoverageEnv& /*env*/, int /*episode*/) {}
};

constexpr std::uint64_t rollout_seed(std::uint64_t seed, int episode) {
  return episode_seed(seed, 0, 0, static_cast<std::uint64_t>(episode));
}

void run_episodes(const Scenario& scenario, Policy& policy, int episodes, std::uint64_t seed,
                  const std::vector<EpisodeSink*>& sinks);

}  // namespace swarmrl::env
