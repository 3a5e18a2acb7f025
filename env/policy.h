// A controller of all UAVs of one env: random, the pre-divided baselines, and
// (learner/) a trained checkpoint. Used by `swarmrl rollout`, `eval`, `render`.
#pragma once

#include <cstdint>

#include "env/coverage_env.h"

namespace swarmrl::env {

class Policy {
 public:
  virtual ~Policy() = default;
  // Called after every reset, before the first act() of the episode.
  virtual void begin_episode(const CoverageEnv& /*env*/) {}
  // obs: num_uavs * obs_size floats of the current state; writes one action
  // per UAV (entries of inactive UAVs are ignored by the env).
  virtual void act(const CoverageEnv& env, const float* obs, std::int32_t* actions) = 0;
};

}  // namespace swarmrl::env
