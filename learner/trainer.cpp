#include "learner/trainer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string>

#include "idl/swarmrl.pb.h"
#include "learner/categorical.h"
#include "learner/gae.h"

namespace swarmrl::learner {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

PpoParams PpoParams::from_config(const pb::PpoConfig& ppo) {
  PpoParams p;
  p.lr = ppo.lr();
  p.gamma = ppo.gamma();
  p.lambda = ppo.lambda();
  p.clip_param = ppo.clip_param();
  p.vf_clip_param = ppo.vf_clip_param();
  p.vf_loss_coeff = ppo.vf_loss_coeff();
  p.kl_coeff = ppo.kl_coeff();
  p.kl_target = ppo.kl_target();
  p.entropy_coeff = ppo.entropy_coeff();
  p.train_batch_size = ppo.train_batch_size();
  p.minibatch_size = ppo.minibatch_size();
  p.num_epochs = ppo.num_epochs();
  p.standardize_advantages = ppo.standardize_advantages();
  p.grad_clip = ppo.grad_clip();
  p.vf_clip =
      ppo.vf_clip() == pb::PpoConfig::VALUE_CHANGE ? VfClip::kValueChange : VfClip::kSquaredError;
  p.count_steps_by = ppo.count_steps_by() == pb::PpoConfig::ENV_STEPS ? StepCount::kEnvSteps
                                                                      : StepCount::kAgentSteps;
  p.max_steps_terminal = ppo.max_steps_end() == pb::PpoConfig::TERMINAL;
  p.logits_init_std = ppo.logits_init_std();
  p.value_init_std = ppo.value_init_std();
  p.reward_scale = ppo.reward_scale();
  const int points = ppo.lr_schedule_size();
  require(points % 2 == 0,
          "ppo.lr_schedule: expected pairs timestep, lr (RLlib's [[timestep, lr], ...] flattened), "
          "got " +
              std::to_string(points) + " numbers");
  for (int i = 0; i < points; i += 2) {
    const double t = ppo.lr_schedule(i), lr = ppo.lr_schedule(i + 1);
    const std::string at = "ppo.lr_schedule point " + std::to_string(i / 2 + 1) + ": ";
    require(
        std::isfinite(t) && t >= 0 && t <= 9e18 && t == std::floor(t),
        at + "expected a timestep, a whole number of agent-steps >= 0, got " + std::to_string(t));
    const std::string steps = std::to_string(static_cast<std::int64_t>(t));
    require(i > 0 || t == 0, at + "expected the first timestep to be 0, got " + steps);
    if (i > 0) {
      const std::int64_t previous = p.lr_schedule.back().first;
      require(t > static_cast<double>(previous),
              at + "expected timesteps in increasing order, got " + steps + " after " +
                  std::to_string(previous));
    }
    require(std::isfinite(lr) && lr >= 0,
            at + "expected a learning rate >= 0, got " + std::to_string(lr));
    p.lr_schedule.emplace_back(static_cast<std::int64_t>(t), lr);
  }
  require(p.lr > 0 && std::isfinite(p.lr),
          "ppo.lr: expected a positive number, got " + std::to_string(p.lr));
  require(p.gamma >= 0 && p.gamma <= 1,
          "ppo.gamma: expected 0 to 1, got " + std::to_string(p.gamma));
  require(p.lambda >= 0 && p.lambda <= 1,
          "ppo.lambda: expected 0 to 1, got " + std::to_string(p.lambda));
  require(p.clip_param > 0, "ppo.clip_param: expected > 0, got " + std::to_string(p.clip_param));
  require(p.vf_clip_param > 0,
          "ppo.vf_clip_param: expected > 0, got " + std::to_string(p.vf_clip_param));
  require(p.vf_loss_coeff >= 0, "ppo.vf_loss_coeff: expected >= 0");
  require(p.kl_coeff >= 0, "ppo.kl_coeff: expected >= 0");
  require(p.kl_target > 0, "ppo.kl_target: expected > 0");
  require(p.entropy_coeff >= 0, "ppo.entropy_coeff: expected >= 0");
  require(p.train_batch_size > 0,
          "ppo.train_batch_size: expected > 0, got " + std::to_string(p.train_batch_size));
  require(p.minibatch_size > 0 && p.minibatch_size <= 1 << 20,
          "ppo.minibatch_size: expected 1 to 1048576, got " + std::to_string(p.minibatch_size));
  require(p.num_epochs > 0, "ppo.num_epochs: expected > 0, got " + std::to_string(p.num_epochs));
  require(p.grad_clip >= 0, "ppo.grad_clip: expected >= 0 (0: off)");
  require(
      pb::PpoConfig::VfClip_IsValid(ppo.vf_clip()),
      "ppo.vf_clip: expected SQUARED_ERROR or VALUE_CHANGE, got " + std::to_string(ppo.vf_clip()));
  require(pb::PpoConfig::StepCount_IsValid(ppo.count_steps_by()),
          "ppo.count_steps_by: expected AGENT_STEPS or ENV_STEPS, got " +
              std::to_string(ppo.count_steps_by()));
  require(pb::PpoConfig::MaxStepsEnd_IsValid(ppo.max_steps_end()),
          "ppo.max_steps_end: expected BOOTSTRAP or TERMINAL, got " +
              std::to_string(ppo.max_steps_end()));
  require(p.logits_init_std > 0 && p.logits_init_std <= 10,
          "ppo.logits_init_std: expected > 0 and <= 10 (RLlib: 0.01), got " +
              std::to_string(p.logits_init_std));
  require(p.value_init_std > 0 && p.value_init_std <= 10,
          "ppo.value_init_std: expected > 0 and <= 10 (RLlib: 0.01 or 1.0), got " +
              std::to_string(p.value_init_std));
  require(p.reward_scale > 0 && std::isfinite(p.reward_scale),
          "ppo.reward_scale: expected a positive number (1: rewards as the env gives them), got " +
              std::to_string(p.reward_scale));
  return p;
}

double PpoParams::lr_at(std::int64_t timesteps) const {
  if (lr_schedule.empty()) return lr;
  for (std::size_t i = 1; i < lr_schedule.size(); ++i) {
    const auto [t0, lr0] = lr_schedule[i - 1];
    const auto [t1, lr1] = lr_schedule[i];
    if (timesteps < t1) {
      const double alpha = static_cast<double>(timesteps - t0) / static_cast<double>(t1 - t0);
      return lr0 + alpha * (lr1 - lr0);
    }
  }
  return lr_schedule.back().second;
}

std::int64_t PpoParams::counted_steps(const TrajectoryFragment& fragment) const {
  return count_steps_by == StepCount::kEnvSteps ? fragment.env_steps
                                                : static_cast<std::int64_t>(fragment.size());
}

Trainer::Trainer(const ModelSpec& spec, const PpoParams& params, std::uint64_t seed, int threads)
    : model_(spec),
      params_(params),
      weights_([&] {
        const std::vector<float> w =
            model_.initial_params(seed, static_cast<float>(params.logits_init_std),
                                  static_cast<float>(params.value_init_std));
        return AlignedFloats(w.begin(), w.end());
      }()),
      grad_(weights_.size(), 0.0f),
      adam_(weights_.size(), params.lr_at(0)),
      rng_(env::derive_seed(seed, 0x7EA1)),
      kl_coeff_(params.kl_coeff),
      obs_stats_(spec.observation_filter ? spec.obs_size : 0),
      policy_ws_(model_.policy(), params.minibatch_size),
      value_ws_(model_.value(), params.minibatch_size),
      nets_(threads > 1) {
  const int m = params.minibatch_size;
  mb_obs_.resize(static_cast<std::size_t>(m) * spec.obs_size);
  if (spec.observation_filter) mb_policy_in_.resize(mb_obs_.size());
  mb_value_obs_.resize(mb_obs_.size());
  mb_logp_.resize(m);
  mb_old_log_probs_.resize(static_cast<std::size_t>(m) * spec.num_actions);
  mb_allowed_.resize(m);
  mb_adv_.resize(m);
  mb_targets_.resize(m);
  mb_values_.resize(m);
  mb_actions_.resize(m);
  d_logits_.resize(static_cast<std::size_t>(m) * spec.num_actions);
  d_values_.resize(m);
}

void Trainer::restore(std::vector<float> weights, std::vector<float> adam_m,
                      std::vector<float> adam_v, std::int64_t adam_steps, double kl_coeff,
                      const env::Rng::State& rng_state, std::int64_t policy_version) {
  if (static_cast<std::int64_t>(weights.size()) != model_.num_params()) {
    throw std::invalid_argument("weights: " + std::to_string(weights.size()) +
                                " parameters, the model has " +
                                std::to_string(model_.num_params()));
  }
  adam_.restore(std::move(adam_m), std::move(adam_v), adam_steps);
  weights_.assign(weights.begin(), weights.end());
  kl_coeff_ = kl_coeff;
  rng_.set_state(rng_state);
  policy_version_ = policy_version;
}

void Trainer::restore_observation_stats(ObservationStats stats) {
  if (stats.width() != obs_stats_.width()) {
    throw std::invalid_argument("observation filter statistics of " +
                                std::to_string(stats.width()) + " features; the model filters " +
                                std::to_string(obs_stats_.width()));
  }
  obs_stats_ = std::move(stats);
}

double Trainer::flops_per_update() const {
  // Per sample and layer: forward W*A (2 MACs-worth of flops), backward dW
  // (2) and, except for the first layer, dA = W^T delta (2).
  double flops = 0.0;
  for (const Mlp* mlp : {&model_.policy(), &model_.value()}) {
    for (int l = 0; l < mlp->num_layers(); ++l) {
      const double macs = static_cast<double>(mlp->layer_in(l)) * mlp->layer_out(l);
      flops += (l == 0 ? 4.0 : 6.0) * macs;
    }
  }
  return flops * params_.minibatch_size;
}

TrainStats Trainer::train(const std::vector<TrajectoryFragment>& fragments) {
  const ModelSpec& spec = model_.spec();
  std::size_t n = 0;
  for (const auto& f : fragments) {
    require(f.obs_size == spec.obs_size, "fragment of actor " + std::to_string(f.actor_id) +
                                             ": obs_size " + std::to_string(f.obs_size) +
                                             ", the model expects " +
                                             std::to_string(spec.obs_size));
    require(f.num_actions == spec.num_actions, "fragment: num_actions does not match the model");
    const std::size_t k = f.size();
    require(f.obs.size() == k * spec.obs_size && f.rewards.size() == k && f.logp.size() == k &&
                f.logits.size() == k * spec.num_actions && f.values.size() == k &&
                f.terminated.size() == k && f.truncated.size() == k &&
                f.bootstrap_values.size() == k,
            "fragment of actor " + std::to_string(f.actor_id) + ": array sizes disagree");
    n += k;
  }
  require(n > 0, "train: no transitions in the train batch");

  obs_.resize(n * spec.obs_size);
  actions_.resize(n);
  logp_.resize(n);
  old_log_probs_.resize(n * spec.num_actions);
  allowed_.resize(n);
  values_.resize(n);
  advantages_.resize(n);
  targets_.resize(n);
  std::size_t at = 0;
  for (const auto& f : fragments) {
    const std::size_t k = f.size();
    if (k == 0) continue;
    for (std::size_t i = 0; i < k; ++i) {
      require(f.actions[i] >= 0 && f.actions[i] < spec.num_actions,
              "fragment of actor " + std::to_string(f.actor_id) + ": action " +
                  std::to_string(f.actions[i]) + " out of range");
    }
    require(
        compute_gae(k, f.rewards.data(), f.values.data(), f.terminated.data(), f.truncated.data(),
                    f.bootstrap_values.data(), static_cast<float>(params_.gamma),
                    static_cast<float>(params_.lambda), static_cast<float>(params_.reward_scale),
                    advantages_.data() + at, targets_.data() + at),
        "fragment of actor " + std::to_string(f.actor_id) +
            ": its last transition ends no segment (neither terminated nor truncated)");
    std::copy(f.obs.begin(), f.obs.end(), obs_.begin() + at * spec.obs_size);
    std::copy(f.actions.begin(), f.actions.end(), actions_.begin() + at);
    std::copy(f.logp.begin(), f.logp.end(), logp_.begin() + at);
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t a = static_cast<std::size_t>(spec.num_actions);
      log_softmax(f.logits.data() + i * a, spec.num_actions, old_log_probs_.data() + (at + i) * a);
    }
    std::copy(f.values.begin(), f.values.end(), values_.begin() + at);
    at += k;
  }

  // As the actors sampled: the mask of each observation.
  spec.mask.allowed_moves(obs_.data(), static_cast<int>(n), allowed_.data());

  TrainStats stats;
  stats.num_samples = static_cast<std::int64_t>(n);
  stats.lr = adam_.lr();
  {
    // Explained variance of the behaviour values, and the advantage statistics.
    double mean_t = 0, mean_r = 0, mean_a = 0;
    for (std::size_t i = 0; i < n; ++i) {
      mean_t += targets_[i];
      mean_r += targets_[i] - values_[i];
      mean_a += advantages_[i];
    }
    mean_t /= n;
    mean_r /= n;
    mean_a /= n;
    double var_t = 0, var_r = 0, var_a = 0;
    for (std::size_t i = 0; i < n; ++i) {
      var_t += (targets_[i] - mean_t) * (targets_[i] - mean_t);
      const double r = targets_[i] - values_[i] - mean_r;
      var_r += r * r;
      var_a += (advantages_[i] - mean_a) * (advantages_[i] - mean_a);
    }
    stats.vf_explained_var = var_t > 0 ? 1.0 - var_r / var_t : 0.0;
    stats.advantage_mean = mean_a;
    if (params_.standardize_advantages) {
      const double std = std::sqrt(var_a / n);
      const float inv = static_cast<float>(1.0 / std::max(std, 1e-4));
      for (auto& a : advantages_) a = (a - static_cast<float>(mean_a)) * inv;
    }
  }

  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  const int m = static_cast<int>(std::min<std::size_t>(params_.minibatch_size, n));
  const std::size_t num_minibatches = std::max<std::size_t>(1, n / m);
  for (int epoch = 0; epoch < params_.num_epochs; ++epoch) {
    rng_.shuffle(order_.data(), order_.size());
    for (std::size_t b = 0; b < num_minibatches; ++b) {
      const PpoLossStats s = update_minibatch(order_.data() + b * m, m);
      stats.policy_loss += s.policy_loss;
      stats.vf_loss += s.vf_loss;
      stats.kl += s.kl;
      stats.entropy += s.entropy;
      stats.total_loss += s.total_loss;
      stats.clip_fraction += s.clip_fraction;
      stats.grad_norm += last_grad_norm_;
      ++stats.num_updates;
    }
  }
  const double u = stats.num_updates;
  stats.policy_loss /= u;
  stats.vf_loss /= u;
  stats.kl /= u;
  stats.entropy /= u;
  stats.total_loss /= u;
  stats.clip_fraction /= u;
  stats.grad_norm /= u;
  // RLlib updates the coefficient from the mean KL of the iteration.
  if (kl_coeff_ > 0) kl_coeff_ = adapt_kl_coeff(kl_coeff_, stats.kl, params_.kl_target);
  stats.kl_coeff = kl_coeff_;
  if (spec.observation_filter) {
    obs_stats_.push(obs_.data(), static_cast<std::int64_t>(n));
    float* const shift = weights_.data() + model_.filter_offset();
    obs_stats_.write_filter(shift, shift + spec.obs_size);
  }
  ++policy_version_;
  return stats;
}

namespace {

// Rows `indices` of a row-per-sample array of `width` floats, contiguous in `out`.
void gather_rows(const float* rows, int width, const std::uint32_t* indices, int m, float* out) {
  const std::size_t w = static_cast<std::size_t>(width);
  for (int i = 0; i < m; ++i) std::memcpy(out + i * w, rows + indices[i] * w, sizeof(float) * w);
}

}  // namespace

void Trainer::gather_policy_inputs(const std::uint32_t* indices, int m) {
  gather_rows(obs_.data(), model_.spec().obs_size, indices, m, mb_obs_.data());
  gather_rows(old_log_probs_.data(), model_.spec().num_actions, indices, m,
              mb_old_log_probs_.data());
  for (int i = 0; i < m; ++i) {
    const std::size_t j = indices[i];
    mb_allowed_[i] = allowed_[j];
    mb_actions_[i] = actions_[j];
    mb_logp_[i] = logp_[j];
    mb_adv_[i] = advantages_[j];
  }
}

void Trainer::gather_value_inputs(const std::uint32_t* indices, int m) {
  gather_rows(obs_.data(), model_.spec().obs_size, indices, m, mb_value_obs_.data());
  for (int i = 0; i < m; ++i) {
    const std::size_t j = indices[i];
    mb_targets_[i] = targets_[j];
    mb_values_[i] = values_[j];
  }
}

PpoLossStats Trainer::update_minibatch(const std::uint32_t* indices, int m) {
  float* const policy_params = weights_.data();
  float* const value_params = weights_.data() + model_.value_offset();
  float* const policy_grad = grad_.data();
  float* const value_grad = grad_.data() + model_.value_offset();
  // The filter block after `end` is written by train(), not by Adam.
  const std::size_t value_begin = model_.value_offset(), end = model_.filter_offset();
  const ModelSpec& spec = model_.spec();
  const float* const shift = weights_.data() + end;  // the filter, if any

  PpoMinibatch<float> batch;
  batch.size = m;
  batch.num_actions = model_.spec().num_actions;
  batch.actions = mb_actions_.data();
  batch.old_logp = mb_logp_.data();
  batch.old_log_probs = mb_old_log_probs_.data();
  batch.advantages = mb_adv_.data();
  batch.value_targets = mb_targets_.data();
  batch.old_values = mb_values_.data();
  PpoLossParams loss_params;
  loss_params.vf_clip = params_.vf_clip;
  loss_params.clip_param = params_.clip_param;
  loss_params.vf_clip_param = params_.vf_clip_param;
  loss_params.vf_loss_coeff = params_.vf_loss_coeff;
  loss_params.entropy_coeff = params_.entropy_coeff;
  loss_params.kl_coeff = kl_coeff_;

  // The policy and the value net share nothing but the (read-only) train
  // batch, and the loss splits into a policy and a value half, so each net's
  // whole update (gather, forward, its loss terms, backward, and Adam when no
  // global norm is clipped) is one task: one hand-over per minibatch. With one
  // thread the same tasks run one after the other: the same result bit for bit.
  const bool clip = params_.grad_clip > 0.0;
  adam_.begin_step();
  PpoLossStats policy_stats, value_stats;
  double policy_squares = 0.0, value_squares = 0.0;
  auto policy_update = [&] {
    gather_policy_inputs(indices, m);
    const float* input = mb_obs_.data();
    if (spec.observation_filter) {
      apply_observation_filter(shift, shift + spec.obs_size, spec.obs_size, m, input,
                               mb_policy_in_.data());
      input = mb_policy_in_.data();
    }
    mlp_forward(model_.policy(), policy_params, input, m, policy_ws_);
    spec.mask.apply_allowed(mb_allowed_.data(), m, policy_ws_.output());  // as the actors sampled
    policy_stats = ppo_policy_terms(batch, policy_ws_.output(), loss_params, d_logits_.data());
    std::fill(policy_grad, value_grad, 0.0f);
    mlp_backward(model_.policy(), policy_params, input, m, d_logits_.data(), policy_ws_,
                 policy_grad);
    policy_squares = sum_of_squares(policy_grad, value_begin);
    if (!clip) adam_.update(weights_.data(), grad_.data(), 0, value_begin);
  };
  auto value_update = [&] {
    gather_value_inputs(indices, m);
    if (spec.observation_filter) {
      apply_observation_filter(shift, shift + spec.obs_size, spec.obs_size, m, mb_value_obs_.data(),
                               mb_value_obs_.data());
    }
    mlp_forward(model_.value(), value_params, mb_value_obs_.data(), m, value_ws_);
    value_stats = ppo_value_term(batch, value_ws_.output(), loss_params, d_values_.data());
    std::fill(value_grad, grad_.data() + end, 0.0f);
    mlp_backward(model_.value(), value_params, mb_value_obs_.data(), m, d_values_.data(), value_ws_,
                 value_grad);
    value_squares = sum_of_squares(value_grad, end - value_begin);
    if (!clip) adam_.update(weights_.data(), grad_.data(), value_begin, end);
  };
  nets_.run(policy_update, value_update);
  last_grad_norm_ = std::sqrt(policy_squares + value_squares);
  if (clip) {
    // The global norm needs both gradients: scale and step in a second round.
    const float scale = clip_factor(last_grad_norm_, params_.grad_clip);
    auto clipped_step = [&](std::size_t begin, std::size_t stop) {
      for (std::size_t i = begin; i < stop; ++i) grad_[i] *= scale;
      adam_.update(weights_.data(), grad_.data(), begin, stop);
    };
    auto policy_step = [&] { clipped_step(0, value_begin); };
    auto value_step = [&] { clipped_step(value_begin, end); };
    nets_.run(policy_step, value_step);
  }
  return combine_loss_terms(policy_stats, value_stats, loss_params);
}

}  // namespace swarmrl::learner
