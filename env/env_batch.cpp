#include "env/env_batch.h"

#include <algorithm>
#include <cstring>

#include "env/rng.h"

namespace swarmrl::env {

EnvBatch::EnvBatch(const Scenario& scenario, int num_envs, std::uint64_t seed, std::uint64_t stream)
    : scenario_(scenario),
      seed_(seed),
      stream_(stream),
      num_uavs_(scenario.num_uavs),
      num_agents_(num_envs * scenario.num_uavs),
      obs_size_(scenario.obs_size()),
      envs_(static_cast<std::size_t>(std::max(num_envs, 0)), CoverageEnv(scenario)),
      episodes_(envs_.size(), 0),
      crashes_(envs_.size(), 0),
      wind_loads_(envs_.size()),
      obs_(static_cast<std::size_t>(num_agents_) * obs_size_),
      final_obs_(obs_.size()),
      rewards_(num_agents_),
      acted_(num_agents_),
      terminated_(num_agents_),
      truncated_(num_agents_),
      active_(num_agents_) {
  finished_.reserve(envs_.size());
  for (auto& env : envs_) env.set_observe_inactive(false);
  for (int k = 0; k < this->num_envs(); ++k) reset_env(k);
}

void EnvBatch::reset_env(int k) {
  reset_env_to(k, episode_seed(seed_, stream_, static_cast<std::uint64_t>(k), episodes_[k]));
}

void EnvBatch::reset_env_to(int k, std::uint64_t seed) {
  envs_[k].reset(seed, obs_.data() + static_cast<std::size_t>(k) * num_uavs_ * obs_size_);
  crashes_[k] = 0;
  wind_loads_[k].clear();
  std::fill_n(active_.begin() + k * num_uavs_, num_uavs_, 1);
}

void EnvBatch::reset_all() {
  finished_.clear();
  std::fill(acted_.begin(), acted_.end(), 0);
  std::fill(terminated_.begin(), terminated_.end(), 0);
  std::fill(truncated_.begin(), truncated_.end(), 0);
  std::fill(rewards_.begin(), rewards_.end(), 0.0f);
  for (int k = 0; k < num_envs(); ++k) {
    ++episodes_[k];
    reset_env(k);
  }
}

void EnvBatch::step(const std::int32_t* actions) {
  finished_.clear();
  const std::size_t row = obs_size_;
  for (int k = 0; k < num_envs(); ++k) {
    CoverageEnv& env = envs_[k];
    const int base = k * num_uavs_;
    float* obs = obs_.data() + static_cast<std::size_t>(base) * row;
    const StepResult result = env.step(actions + base, obs, rewards_.data() + base);
    wind_loads_[k].add_step(env);
    // Only the UAVs this step may have changed: the others were inactive
    // before and stay so, their flags already 0.
    const int* changed = env.changed_uavs();
    for (int c = 0; c < env.num_changed_uavs(); ++c) {
      const int u = changed[c];
      const int a = base + u;
      const bool acted = env.acted_last_step(u);
      crashes_[k] += env.crashed_last_step(u) ? 1 : 0;
      // A failure ends the UAV's trajectory like a crash (ENV_SPEC.md "Dynamics").
      const bool terminated =
          acted && (env.crashed_last_step(u) || env.failed_last_step(u) || result.terminated);
      const bool truncated = acted && !terminated && result.truncated;
      acted_[a] = acted;
      terminated_[a] = terminated;
      truncated_[a] = truncated;
      active_[a] = env.active(u);
      if (terminated || truncated) {
        std::memcpy(final_obs_.data() + static_cast<std::size_t>(a) * row, obs + u * row,
                    sizeof(float) * row);
      }
    }
    if (env.done()) {
      EpisodeSummary summary;
      summary.env = k;
      summary.seed = env.seed();
      summary.episode_return = env.episode_return();
      summary.length = env.steps();
      summary.reason = env.end_reason();
      summary.coverage = env.coverage();
      summary.crashed_uavs = crashes_[k];
      summary.wind_load = wind_loads_[k];
      finished_.push_back(summary);
      ++episodes_[k];
      reset_env(k);
    }
  }
}

}  // namespace swarmrl::env
