// The categorical policy head: per sample, logits of the discrete actions
// (one column of a (num_actions x batch) matrix) give log-probabilities and
// sampled or greedy actions (the loss's entropy and KL: ppo_loss.cpp).
#pragma once

#include <cstdint>

namespace swarmrl::env {
class Rng;
}

namespace swarmrl::learner {

// log softmax of one column of `n` logits.
template <typename Scalar>
void log_softmax(const Scalar* logits, int n, Scalar* log_probs);

// Samples an action by inverse CDF with one uniform draw of `rng`.
int sample_action(const float* log_probs, int n, env::Rng& rng);

// The most probable action (lowest index on ties).
int greedy_action(const float* logits, int n);

}  // namespace swarmrl::learner
