// B coverage envs stepped together over flat buffers, with auto-reset, for the
// actors and the learner. Agent index a = env * num_uavs + uav.
//
// Auto-reset is deterministic: episode e of env k is reset with
// episode_seed(seed, stream, k, e) (rng.h: nested splitmix64). The
// constructor starts episode 0 of every env; reset_all() starts the next
// episode of every env. step() allocates nothing.
#pragma once

#include <cstdint>
#include <vector>

#include "env/coverage_env.h"
#include "env/wind_load.h"

namespace swarmrl::env {

// One finished episode (docs/environment.md "end" line).
struct EpisodeSummary {
  int env = 0;                // index in the batch
  std::uint64_t seed = 0;     // the episode's reset seed
  double episode_return = 0;  // sum over UAVs of all their rewards
  int length = 0;             // steps
  EndReason reason = EndReason::None;
  double coverage = 0;       // visited free cells / free cells
  int crashed_uavs = 0;      // UAVs that crashed in the episode (failures are not crashes)
  WindLoadCounts wind_load;  // its moves by condition and load class (env/wind_load.h)
};

class EnvBatch {
 public:
  EnvBatch(const Scenario& scenario, int num_envs, std::uint64_t seed, std::uint64_t stream = 0);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int num_uavs() const { return num_uavs_; }
  int num_agents() const { return num_agents_; }
  int obs_size() const { return obs_size_; }
  const Scenario& scenario() const { return scenario_; }

  void reset_all();
  // Starts env k on the mission of reset seed `seed` (an episode line's seed
  // of a `swarmrl rollout` log, say) in place of its current episode; its
  // next auto-reset goes on with episode_seed() of the next episode index.
  void reset_env_to(int k, std::uint64_t seed);
  // actions[num_agents]; entries of inactive agents are ignored.
  void step(const std::int32_t* actions);

  // Current observations (after an auto-reset: the new episode's reset obs).
  // Rows of agents that were inactive before the last step are stale.
  const float* observations() const { return obs_.data(); }
  // Rewards of the last step (0 for agents that did not act).
  const float* rewards() const { return rewards_.data(); }
  // Agent was active at the start of the last step (it produced a transition).
  const std::uint8_t* acted() const { return acted_.data(); }
  // Agent's trajectory ended terminally in the last step: it crashed or failed
  // (wear-out, sudden), or its episode ended COMPLETE / INEFFICIENT /
  // ALL_CRASHED while it was active. (External failures are not offered here:
  // the batch has no call for them, so training never sees one.)
  const std::uint8_t* terminated() const { return terminated_.data(); }
  // Agent's episode hit MAX_STEPS while it was active (and it did not crash or fail).
  const std::uint8_t* truncated() const { return truncated_.data(); }
  // For agents with terminated or truncated set in the last step: the
  // observation of the state before the auto-reset (for bootstrapping).
  // Other rows hold stale data.
  const float* final_observations() const { return final_obs_.data(); }
  // Agent is active in the current state.
  const std::uint8_t* active() const { return active_.data(); }
  // Episodes that ended in the last step.
  const std::vector<EpisodeSummary>& finished() const { return finished_; }

  const CoverageEnv& env(int k) const { return envs_[k]; }
  std::uint64_t episode_index(int k) const { return episodes_[k]; }

 private:
  void reset_env(int k);  // its current episode index's seed

  Scenario scenario_;
  std::uint64_t seed_, stream_;
  int num_uavs_, num_agents_, obs_size_;
  std::vector<CoverageEnv> envs_;
  std::vector<std::uint64_t> episodes_;     // index of each env's current episode
  std::vector<int> crashes_;                // UAVs crashed in each env's current episode
  std::vector<WindLoadCounts> wind_loads_;  // each env's current episode
  std::vector<float> obs_, final_obs_, rewards_;
  std::vector<std::uint8_t> acted_, terminated_, truncated_, active_;
  std::vector<EpisodeSummary> finished_;
};

}  // namespace swarmrl::env
