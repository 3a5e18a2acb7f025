// What one PPO iteration measured (means over its minibatch updates): the
// trainer returns it, the metrics row records it.
#pragma once

#include <cstdint>

namespace swarmrl::learner {

// Statistics of one iteration (means over its minibatch updates).
struct TrainStats {
  std::int64_t num_samples = 0;  // agent-steps trained on
  int num_updates = 0;           // minibatch gradient steps
  double policy_loss = 0.0;
  double vf_loss = 0.0;
  double kl = 0.0;
  double entropy = 0.0;
  double total_loss = 0.0;
  double clip_fraction = 0.0;
  double grad_norm = 0.0;
  double kl_coeff = 0.0;          // after this iteration's adaptation
  double lr = 0.0;                // Adam's learning rate of this iteration's updates
  double vf_explained_var = 0.0;  // of the behaviour values, before the update
  double advantage_mean = 0.0;    // before standardisation
};

}  // namespace swarmrl::learner
