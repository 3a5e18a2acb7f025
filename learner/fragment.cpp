#include "learner/fragment.h"

namespace swarmrl::learner {

void TrajectoryFragment::clear() {
  obs.clear();
  actions.clear();
  rewards.clear();
  logp.clear();
  logits.clear();
  values.clear();
  terminated.clear();
  truncated.clear();
  bootstrap_values.clear();
  episodes.clear();
  env_steps = 0;
}

void TrajectoryFragment::reserve(std::size_t n) {
  obs.reserve(n * static_cast<std::size_t>(obs_size));
  actions.reserve(n);
  rewards.reserve(n);
  logp.reserve(n);
  logits.reserve(n * static_cast<std::size_t>(num_actions));
  values.reserve(n);
  terminated.reserve(n);
  truncated.reserve(n);
  bootstrap_values.reserve(n);
}

void TrajectoryFragment::push(const float* obs_row, std::int32_t action, float reward,
                              float log_prob, const float* logits_row, float value,
                              bool is_terminated, bool is_truncated, float bootstrap_value) {
  obs.insert(obs.end(), obs_row, obs_row + obs_size);
  actions.push_back(action);
  rewards.push_back(reward);
  logp.push_back(log_prob);
  logits.insert(logits.end(), logits_row, logits_row + num_actions);
  values.push_back(value);
  terminated.push_back(is_terminated ? 1 : 0);
  truncated.push_back(is_truncated ? 1 : 0);
  bootstrap_values.push_back(is_truncated ? bootstrap_value : 0.0f);
}

}  // namespace swarmrl::learner
