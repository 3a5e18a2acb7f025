#include "env/rollout.h"

namespace swarmrl::env {

void run_episodes(const Scenario& scenario, Policy& policy, int episodes, std::uint64_t seed,
                  const std::vector<EpisodeSink*>& sinks) {
  CoverageEnv env(scenario);
  std::vector<float> obs(static_cast<std::size_t>(scenario.num_uavs) * scenario.obs_size());
  std::vector<std::int32_t> actions(scenario.num_uavs);
  for (int k = 0; k < episodes; ++k) {
    env.reset(rollout_seed(seed, k), obs.data());
    policy.begin_episode(env);
    for (auto* sink : sinks) sink->on_begin(env, k, obs.data());
    while (!env.done()) {
      policy.act(env, obs.data(), actions.data());
      // The env rejects out-of-range actions of active UAVs; inactive ones are ignored.
      const StepResult result = env.step(actions.data(), obs.data(), nullptr);
      for (auto* sink : sinks) sink->on_step(env, result, obs.data());
    }
    for (auto* sink : sinks) sink->on_end(env, k);
  }
}

}  // namespace swarmrl::env
