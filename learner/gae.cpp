#include "learner/gae.h"

namespace swarmrl::learner {

bool compute_gae(std::size_t n, const float* rewards, const float* values,
                 const std::uint8_t* terminated, const std::uint8_t* truncated,
                 const float* bootstrap_values, float gamma, float lambda, float reward_scale,
                 float* advantages, float* value_targets) {
  if (n == 0) return true;
  if (!terminated[n - 1] && !truncated[n - 1]) return false;
  // Accumulate in double: long undiscounted (lambda = 1) segments sum many terms.
  double next_advantage = 0.0;
  for (std::size_t k = n; k-- > 0;) {
    const bool end = terminated[k] || truncated[k];
    double next_value;
    if (terminated[k]) {
      next_value = 0.0;
    } else if (truncated[k]) {
      next_value = bootstrap_values[k];
    } else {
      next_value = values[k + 1];
    }
    const double delta = double{reward_scale} * rewards[k] + gamma * next_value - values[k];
    const double advantage = delta + (end ? 0.0 : double{gamma} * lambda * next_advantage);
    advantages[k] = static_cast<float>(advantage);
    value_targets[k] = static_cast<float>(advantage + values[k]);
    next_advantage = advantage;
  }
  return true;
}

}  // namespace swarmrl::learner
