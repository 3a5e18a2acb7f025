// The PPO loss of one minibatch (Schulman et al. 2017, with RLlib's terms),
// its value and its gradient with respect to the network outputs:
//
//   r_t      = exp(log pi(a_t|s_t) - log pi_old(a_t|s_t))
//   L_clip   = mean_t min(r_t A_t, clip(r_t, 1 - eps, 1 + eps) A_t)
//   L_vf     = mean_t min((V(s_t) - R_t)^2, vf_clip_param)      (SQUARED_ERROR, RLlib >= 1.11)
//          or  mean_t max((V - R_t)^2, (V_old + clip(V - V_old, -c, c) - R_t)^2)
//                                                   (VALUE_CHANGE, RLlib <= 1.10, PPO2)
//   L_kl     = mean_t KL(pi_old(.|s_t) || pi(.|s_t))
//   H        = mean_t entropy(pi(.|s_t))
//   loss     = -L_clip + vf_loss_coeff * L_vf + kl_coeff * L_kl - entropy_coeff * H
//
// Templated on the scalar so the gradient checks run in double.
#pragma once

#include <cstdint>

namespace swarmrl::learner {

// What vf_clip_param clips (docs/ppo.md).
enum class VfClipMode { kSquaredError, kValueChange };

struct PpoLossParams {
  double clip_param = 0.3;
  double vf_clip_param = 10.0;
  double vf_loss_coeff = 1.0;
  double entropy_coeff = 0.0;
  double kl_coeff = 0.2;
  VfClipMode vf_clip = VfClipMode::kSquaredError;
};

// A minibatch, or a slice of one: the means below are over the minibatch's
// M samples (minibatch_size; 0: size, the slice is the whole minibatch), so
// the gradients and statistics of a minibatch's slices add up to its own.
template <typename Scalar>
struct PpoMinibatch {
  int size = 0;
  int num_actions = 0;
  const std::int32_t* actions = nullptr;
  const Scalar* old_logp = nullptr;  // size
  // log pi_old(.|s_t): num_actions x size, column per sample. Constant over
  // the epochs, so the trainer takes the log softmax of the behaviour logits
  // once per train batch.
  const Scalar* old_log_probs = nullptr;
  const Scalar* advantages = nullptr;     // size (already standardised)
  const Scalar* value_targets = nullptr;  // size
  const Scalar* old_values = nullptr;     // size, behaviour V(s_t); read by kValueChange only
  int minibatch_size = 0;                 // M
  double mean_over() const { return minibatch_size > 0 ? minibatch_size : size; }
};

struct PpoLossStats {
  double total_loss = 0.0;
  double policy_loss = 0.0;  // -L_clip
  double vf_loss = 0.0;      // L_vf
  double kl = 0.0;           // L_kl
  double entropy = 0.0;      // H
  double clip_fraction = 0.0;
};

// logits: num_actions x size (column per sample), values: size. Writes
// dLoss/dlogits and dLoss/dvalues (same shapes), overwriting them.
template <typename Scalar>
PpoLossStats ppo_loss(const PpoMinibatch<Scalar>& batch, const Scalar* logits, const Scalar* values,
                      const PpoLossParams& params, Scalar* d_logits, Scalar* d_values);

// The loss in its two halves, which share nothing: the policy's terms (L_clip,
// L_kl, H and dLoss/dlogits) read only the logits, the value's term (L_vf and
// dLoss/dvalues) only the values, so the trainer runs each beside its own net
// (trainer.learner_threads). ppo_loss is both, combined.
template <typename Scalar>
PpoLossStats ppo_policy_terms(const PpoMinibatch<Scalar>& batch, const Scalar* logits,
                              const PpoLossParams& params, Scalar* d_logits);
template <typename Scalar>
PpoLossStats ppo_value_term(const PpoMinibatch<Scalar>& batch, const Scalar* values,
                            const PpoLossParams& params, Scalar* d_values);
// Two slices' statistics of one minibatch added (every field but total_loss,
// which combine_loss_terms() computes).
PpoLossStats add_slices(const PpoLossStats& a, const PpoLossStats& b);
// The policy half's statistics, the value half's vf_loss, and their total.
PpoLossStats combine_loss_terms(const PpoLossStats& policy, const PpoLossStats& value,
                                const PpoLossParams& params);

// RLlib's adaptive KL coefficient: x1.5 when the iteration's KL exceeds
// twice the target, x0.5 when it is below half of it.
double adapt_kl_coeff(double kl_coeff, double kl, double kl_target);

}  // namespace swarmrl::learner
