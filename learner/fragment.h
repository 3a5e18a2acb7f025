// A trajectory fragment: what a rollout worker produces and the trainer
// consumes, from any source (in-process worker or DDS). Plain data, no
// transport types; the runtime converts DDS samples into it.
//
// Transitions are stored agent by agent, each agent's in time order, so a
// run of transitions up to a flagged one is one contiguous trajectory
// segment. Every segment ends with exactly one of:
//   terminated[i] = 1: the agent's episode ended (crash, COMPLETE,
//                      INEFFICIENT, ALL_CRASHED): no bootstrap;
//   truncated[i]  = 1: the episode was cut (MAX_STEPS) or the fragment ended
//                      while the agent was still flying: bootstrap with
//                      bootstrap_values[i] = V(next observation).
#pragma once

#include <cstdint>
#include <vector>

namespace swarmrl::learner {

// One finished episode, for the training statistics.
struct EpisodeStats {
  double episode_return = 0.0;  // sum over all UAVs
  int length = 0;               // env steps
  bool complete = false;        // ended COMPLETE (full coverage)
  double coverage = 0.0;
  int crashed_uavs = 0;  // UAVs that crashed in it
  // Its moves of bad and of good UAVs, all and crosswind, in the steps the
  // wind load by condition counts (env/wind_load.h): the CROSS shares.
  int moves_bad = 0, cross_bad = 0, moves_good = 0, cross_good = 0;
};

struct TrajectoryFragment {
  std::int64_t policy_version = 0;  // version of the weights that acted
  int actor_id = 0;
  std::int64_t sequence = 0;  // fragment number of this actor
  int obs_size = 0;
  int num_actions = 0;
  std::int64_t env_steps = 0;  // env steps stepped to make it (timesteps)

  std::vector<float> obs;  // size() * obs_size, row per transition
  std::vector<std::int32_t> actions;
  std::vector<float> rewards;
  std::vector<float> logp;    // behaviour log-probability of the action
  std::vector<float> logits;  // behaviour logits, num_actions per transition
  std::vector<float> values;  // behaviour value prediction V(obs)
  std::vector<std::uint8_t> terminated;
  std::vector<std::uint8_t> truncated;
  std::vector<float> bootstrap_values;  // V(next obs) where truncated, else 0

  std::vector<EpisodeStats> episodes;  // episodes that ended inside the fragment

  std::size_t size() const { return actions.size(); }
  void clear();
  void reserve(std::size_t n);
  // Appends one transition (obs: obs_size floats, logits: num_actions floats).
  void push(const float* obs_row, std::int32_t action, float reward, float log_prob,
            const float* logits_row, float value, bool is_terminated, bool is_truncated,
            float bootstrap_value);
};

}  // namespace swarmrl::learner
