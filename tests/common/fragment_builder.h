// Learner trajectory fragments for tests (what the trainer takes), filled
// with values that differ in every field and every transition, so that a
// field a conversion drops or swaps shows (the wire's samples, every field
// set, are tests/integration/wire_samples.h). Every segment ends with
// exactly one flag and the last transition ends one (a valid fragment).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "learner/fragment.h"

namespace swarmrl::testing {

// Who made a fragment and the width of its rows.
struct FragmentHeader {
  std::int64_t policy_version = 0;
  int actor_id = 0;
  std::int64_t sequence = 0;
  int obs_size = 5;
  int num_actions = 4;
};

// Appends `count` transitions to f (either fragment type: their per-transition
// fields have the same names). Transition t: obs t + k/10, action t mod
// num_actions, logp its log-probability under the logits k - t/2; agent
// segments end terminated every 7th, truncated (bootstrap t/4) every 11th and
// at the last transition.
template <class Fragment>
void append_transitions(Fragment& f, int count) {
  const int first = static_cast<int>(f.actions.size());
  for (int t = first; t < first + count; ++t) {
    const float ft = static_cast<float>(t);
    for (int k = 0; k < f.obs_size; ++k) f.obs.push_back(ft + 0.1f * static_cast<float>(k));
    const int action = t % f.num_actions;
    float log_sum = 0;
    for (int k = 0; k < f.num_actions; ++k) log_sum += std::exp(static_cast<float>(k) - 0.5f * ft);
    for (int k = 0; k < f.num_actions; ++k) f.logits.push_back(static_cast<float>(k) - 0.5f * ft);
    f.actions.push_back(action);
    f.logp.push_back(static_cast<float>(action) - 0.5f * ft - std::log(log_sum));
    f.rewards.push_back(1.0f - 1.5f * ft);
    f.values.push_back(0.5f * ft + 0.25f);
    const bool terminated = t % 7 == 6;
    const bool truncated = !terminated && (t % 11 == 10 || t == first + count - 1);
    f.terminated.push_back(terminated ? 1 : 0);
    f.truncated.push_back(truncated ? 1 : 0);
    f.bootstrap_values.push_back(truncated ? 0.25f * ft : 0.0f);
  }
}

// Finished episodes inside a fragment, distinct in every field.
inline std::vector<learner::EpisodeStats> sample_episodes() {
  return {{12.5, 17, true, 1.0}, {-99.0, 200, false, 0.375}};
}

inline learner::TrajectoryFragment learner_fragment(
    const FragmentHeader& h, int transitions,
    const std::vector<learner::EpisodeStats>& episodes = {}) {
  learner::TrajectoryFragment f;
  std::tie(f.policy_version, f.actor_id, f.sequence, f.obs_size, f.num_actions, f.env_steps) =
      std::tuple(h.policy_version, h.actor_id, h.sequence, h.obs_size, h.num_actions, std::int64_t{transitions});
  append_transitions(f, transitions);
  f.episodes = episodes;
  return f;
}

}  // namespace swarmrl::testing
