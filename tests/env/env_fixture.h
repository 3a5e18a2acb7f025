// A CoverageEnv reset from a hand-made EpisodeSetup, with its observation and
// reward buffers: the harness of the rule tests.
#pragma once

#include <cstdint>
#include <vector>

#include "env/coverage_env.h"

namespace swarmrl::env::test_support {

struct Fixture {
  Fixture(const Scenario& s, const EpisodeSetup& setup)
      : env(s), obs(s.num_uavs * s.obs_size()), rewards(s.num_uavs) {
    env.reset(setup, obs.data());
  }
  StepResult step(std::vector<std::int32_t> actions) {
    return env.step(actions.data(), obs.data(), rewards.data());
  }
  const float* uav_obs(int i) const { return obs.data() + i * env.obs_size(); }
  CoverageEnv env;
  std::vector<float> obs;
  std::vector<float> rewards;
};

}  // namespace swarmrl::env::test_support
