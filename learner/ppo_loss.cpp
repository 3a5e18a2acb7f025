#include "learner/ppo_loss.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

namespace swarmrl::learner {

template <typename Scalar>
PpoLossStats ppo_policy_terms(const PpoMinibatch<Scalar>& batch, const Scalar* logits,
                              const PpoLossParams& params, Scalar* d_logits) {
  constexpr int kMaxActions = 64;
  // Samples at a time: each chunk's probabilities are exponentiated as one
  // SIMD array, and every temporary has a fixed maximum size (no allocation).
  constexpr int kChunk = 32;
  using Block = Eigen::Array<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxActions,
                             kChunk>;  // num_actions x samples, column per sample
  using Row = Eigen::Array<Scalar, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kChunk>;
  const int n = batch.num_actions;
  if (n <= 0 || n > kMaxActions) throw std::invalid_argument("ppo_loss: bad num_actions");
  const Scalar eps = static_cast<Scalar>(params.clip_param);
  const Scalar inv_m = static_cast<Scalar>(1.0 / batch.mean_over());
  const Scalar beta = static_cast<Scalar>(params.kl_coeff);
  const Scalar c_ent = static_cast<Scalar>(params.entropy_coeff);

  double sum_surrogate = 0, sum_kl = 0, sum_entropy = 0;
  int clipped = 0;
  for (int t0 = 0; t0 < batch.size; t0 += kChunk) {
    const int c = std::min(kChunk, batch.size - t0);
    const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(t0) * n;
    const Eigen::Map<const Block> z(logits + at, n, c);
    const Eigen::Map<const Block> old_log_p(batch.old_log_probs + at, n, c);
    Eigen::Map<Block> dz(d_logits + at, n, c);

    // log pi(.|s_t), the log softmax of each column, and the probabilities.
    const Row max = z.colwise().maxCoeff();
    const Row log_norm = max + (z.rowwise() - max).exp().colwise().sum().log();
    const Block log_p = z.rowwise() - log_norm;
    const Block p = log_p.exp();
    const Block p_old = old_log_p.exp();

    // KL(pi_old || pi) and H(pi) per sample.
    const Row kl = (p_old * (old_log_p - log_p)).colwise().sum();
    const Row h = -(p * log_p).colwise().sum();

    // dLoss/dz_j = (1/M) [ beta (p_j - p_old_j) + c_ent p_j (log p_j + H)
    //                      - dS/dlogp (1[j=a] - p_j) ]; the last term below.
    dz = inv_m * (beta * (p - p_old) + c_ent * p * (log_p.rowwise() + h));
    for (int i = 0; i < c; ++i) {
      const int t = t0 + i;
      const int a = batch.actions[t];
      // Clipped surrogate. d(min)/d(log pi(a)) = r A on the unclipped branch, 0 on the clipped.
      const Scalar adv = batch.advantages[t];
      const Scalar ratio = std::exp(log_p(a, i) - batch.old_logp[t]);
      const Scalar clipped_ratio = std::clamp(ratio, Scalar(1) - eps, Scalar(1) + eps);
      const Scalar unclipped_obj = ratio * adv;
      const Scalar clipped_obj = clipped_ratio * adv;
      const bool take_unclipped = unclipped_obj <= clipped_obj;
      sum_surrogate += take_unclipped ? unclipped_obj : clipped_obj;
      if (take_unclipped) {
        // -dS/dlogp (1[j=a] - p_j) with dS/dlogp = r A.
        dz.col(i) += inv_m * unclipped_obj * p.col(i);
        dz(a, i) -= inv_m * unclipped_obj;
      } else {
        ++clipped;
      }
    }
    sum_kl += static_cast<double>(kl.sum());
    sum_entropy += static_cast<double>(h.sum());
  }
  PpoLossStats stats;
  const double m = batch.mean_over();
  stats.policy_loss = -sum_surrogate / m;
  stats.kl = sum_kl / m;
  stats.entropy = sum_entropy / m;
  stats.clip_fraction = clipped / m;
  return stats;
}

template <typename Scalar>
PpoLossStats ppo_value_term(const PpoMinibatch<Scalar>& batch, const Scalar* values,
                            const PpoLossParams& params, Scalar* d_values) {
  const Scalar inv_m = static_cast<Scalar>(1.0 / batch.mean_over());
  const Scalar c_vf = static_cast<Scalar>(params.vf_loss_coeff);
  const Scalar vf_clip = static_cast<Scalar>(params.vf_clip_param);
  if (params.vf_clip == VfClipMode::kValueChange && batch.old_values == nullptr) {
    throw std::invalid_argument("ppo_loss: VALUE_CHANGE clipping needs the behaviour values");
  }
  double sum_vf = 0;
  for (int t = 0; t < batch.size; ++t) {
    const Scalar err = values[t] - batch.value_targets[t];
    const Scalar sq = err * err;
    Scalar vf;
    if (params.vf_clip == VfClipMode::kSquaredError) {
      // Clip of the squared error: no gradient once clipped.
      vf = std::min(sq, vf_clip);
      d_values[t] = sq < vf_clip ? inv_m * c_vf * Scalar(2) * err : Scalar(0);
    } else {
      // Clip of the value change: the larger of the unclipped and the clipped
      // error; the clipped branch has no gradient where the clip is active
      // (V_old is a constant of the batch).
      const Scalar v_old = batch.old_values[t];
      const Scalar change = values[t] - v_old;
      const Scalar clipped_change = std::clamp(change, -vf_clip, vf_clip);
      const Scalar err_clipped = v_old + clipped_change - batch.value_targets[t];
      const Scalar sq_clipped = err_clipped * err_clipped;
      if (sq >= sq_clipped) {
        vf = sq;
        d_values[t] = inv_m * c_vf * Scalar(2) * err;
      } else {
        vf = sq_clipped;
        const bool active = change != clipped_change;
        d_values[t] = active ? Scalar(0) : inv_m * c_vf * Scalar(2) * err_clipped;
      }
    }
    sum_vf += vf;
  }
  PpoLossStats stats;
  stats.vf_loss = sum_vf / batch.mean_over();
  return stats;
}

PpoLossStats combine_loss_terms(const PpoLossStats& policy, const PpoLossStats& value,
                                const PpoLossParams& params) {
  PpoLossStats stats = policy;
  stats.vf_loss = value.vf_loss;
  stats.total_loss = stats.policy_loss + params.vf_loss_coeff * stats.vf_loss +
                     params.kl_coeff * stats.kl - params.entropy_coeff * stats.entropy;
  return stats;
}

template <typename Scalar>
PpoLossStats ppo_loss(const PpoMinibatch<Scalar>& batch, const Scalar* logits, const Scalar* values,
                      const PpoLossParams& params, Scalar* d_logits, Scalar* d_values) {
  const PpoLossStats value = ppo_value_term(batch, values, params, d_values);
  return combine_loss_terms(ppo_policy_terms(batch, logits, params, d_logits), value, params);
}

PpoLossStats add_slices(const PpoLossStats& a, const PpoLossStats& b) {
  PpoLossStats s;
  s.policy_loss = a.policy_loss + b.policy_loss;
  s.vf_loss = a.vf_loss + b.vf_loss;
  s.kl = a.kl + b.kl;
  s.entropy = a.entropy + b.entropy;
  s.clip_fraction = a.clip_fraction + b.clip_fraction;
  return s;
}

double adapt_kl_coeff(double kl_coeff, double kl, double kl_target) {
  if (kl > 2.0 * kl_target) return kl_coeff * 1.5;
  if (kl < 0.5 * kl_target) return kl_coeff * 0.5;
  return kl_coeff;
}

template PpoLossStats ppo_policy_terms<float>(const PpoMinibatch<float>&, const float*,
                                              const PpoLossParams&, float*);
template PpoLossStats ppo_value_term<float>(const PpoMinibatch<float>&, const float*,
                                            const PpoLossParams&, float*);
template PpoLossStats ppo_loss<float>(const PpoMinibatch<float>&, const float*, const float*,
                                      const PpoLossParams&, float*, float*);
template PpoLossStats ppo_loss<double>(const PpoMinibatch<double>&, const double*, const double*,
                                       const PpoLossParams&, double*, double*);

}  // namespace swarmrl::learner
