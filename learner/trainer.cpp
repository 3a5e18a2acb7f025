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
      halves_{MinibatchHalf(model_, params.minibatch_size - params.minibatch_size / 2),
              MinibatchHalf(model_, params.minibatch_size - params.minibatch_size / 2)},
      // Half of the parameters Adam updates, at a multiple of 16 floats: both
      // ranges start on a 64-byte boundary, as the whole does.
      range_split_(model_.filter_offset() / 2 / 16 * 16),
      threads_(threads > 1) {}

Trainer::MinibatchHalf::MinibatchHalf(const ActorCritic& model, int max_rows)
    : policy_ws(model.policy(), max_rows), value_ws(model.value(), max_rows) {
  const ModelSpec& spec = model.spec();
  const auto rows = static_cast<std::size_t>(max_rows);
  const auto k = static_cast<std::size_t>(spec.num_actions);
  obs.resize(rows * spec.obs_size);
  old_log_probs.resize(rows * k);
  d_logits.resize(rows * k);
  for (AlignedFloats* v : {&logp, &adv, &targets, &values, &d_values}) v->resize(rows);
  actions.resize(rows);
  allowed.resize(rows);
  grad.resize(model.filter_offset());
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

void Trainer::update_half(MinibatchHalf& half, const std::uint32_t* indices, int rows, int m,
                          const PpoLossParams& loss_params) {
  const ModelSpec& spec = model_.spec();
  const std::size_t value_begin = model_.value_offset();
  std::fill(half.grad.begin(), half.grad.end(), 0.0f);
  half.policy_stats = half.value_stats = PpoLossStats{};
  if (rows == 0) return;  // a minibatch of one sample: all of it in the other half

  gather_rows(obs_.data(), spec.obs_size, indices, rows, half.obs.data());
  gather_rows(old_log_probs_.data(), spec.num_actions, indices, rows, half.old_log_probs.data());
  for (int i = 0; i < rows; ++i) {
    const std::size_t j = indices[i];
    half.allowed[i] = allowed_[j];
    half.actions[i] = actions_[j];
    half.logp[i] = logp_[j];
    half.adv[i] = advantages_[j];
    half.targets[i] = targets_[j];
    half.values[i] = values_[j];
  }
  if (spec.observation_filter) {
    const float* const shift = weights_.data() + model_.filter_offset();
    apply_observation_filter(shift, shift + spec.obs_size, spec.obs_size, rows, half.obs.data(),
                             half.obs.data());
  }

  PpoMinibatch<float> batch;
  batch.size = rows;
  batch.minibatch_size = m;
  batch.num_actions = spec.num_actions;
  batch.actions = half.actions.data();
  batch.old_logp = half.logp.data();
  batch.old_log_probs = half.old_log_probs.data();
  batch.advantages = half.adv.data();
  batch.value_targets = half.targets.data();
  batch.old_values = half.values.data();

  const float* const policy_params = weights_.data();
  mlp_forward(model_.policy(), policy_params, half.obs.data(), rows, half.policy_ws);
  spec.mask.apply_allowed(half.allowed.data(), rows, half.policy_ws.output());  // as sampled
  half.policy_stats =
      ppo_policy_terms(batch, half.policy_ws.output(), loss_params, half.d_logits.data());
  mlp_backward(model_.policy(), policy_params, half.obs.data(), rows, half.d_logits.data(),
               half.policy_ws, half.grad.data());

  const float* const value_params = weights_.data() + value_begin;
  mlp_forward(model_.value(), value_params, half.obs.data(), rows, half.value_ws);
  half.value_stats =
      ppo_value_term(batch, half.value_ws.output(), loss_params, half.d_values.data());
  mlp_backward(model_.value(), value_params, half.obs.data(), rows, half.d_values.data(),
               half.value_ws, half.grad.data() + value_begin);
}

double Trainer::combine_range(std::size_t begin, std::size_t stop, bool step) {
  const float* const g0 = halves_[0].grad.data();
  const float* const g1 = halves_[1].grad.data();
  for (std::size_t i = begin; i < stop; ++i) grad_[i] = g0[i] + g1[i];
  const double squares = sum_of_squares(grad_.data() + begin, stop - begin);
  if (step) adam_.update(weights_.data(), grad_.data(), begin, stop);
  return squares;
}

PpoLossStats Trainer::update_minibatch(const std::uint32_t* indices, int m) {
  PpoLossParams loss_params;
  loss_params.vf_clip = params_.vf_clip;
  loss_params.clip_param = params_.clip_param;
  loss_params.vf_clip_param = params_.vf_clip_param;
  loss_params.vf_loss_coeff = params_.vf_loss_coeff;
  loss_params.entropy_coeff = params_.entropy_coeff;
  loss_params.kl_coeff = kl_coeff_;

  // Round 1: each half of the rows through both nets.
  const int first_rows = m / 2;
  auto first_half = [&] { update_half(halves_[0], indices, first_rows, m, loss_params); };
  auto second_half = [&] {
    update_half(halves_[1], indices + first_rows, m - first_rows, m, loss_params);
  };
  threads_.run(first_half, second_half);

  // Round 2: the gradient, summed, and Adam, by parameter range. The filter
  // block after `end` is written by train(), not by Adam.
  const std::size_t end = model_.filter_offset();
  const bool clip = params_.grad_clip > 0.0;
  adam_.begin_step();
  double squares[2] = {0.0, 0.0};
  auto first_range = [&] { squares[0] = combine_range(0, range_split_, !clip); };
  auto second_range = [&] { squares[1] = combine_range(range_split_, end, !clip); };
  threads_.run(first_range, second_range);
  last_grad_norm_ = std::sqrt(squares[0] + squares[1]);
  if (clip) {
    // The global norm needs both ranges: scale and step in a third round.
    const float scale = clip_factor(last_grad_norm_, params_.grad_clip);
    auto clipped_step = [&](std::size_t begin, std::size_t stop) {
      for (std::size_t i = begin; i < stop; ++i) grad_[i] *= scale;
      adam_.update(weights_.data(), grad_.data(), begin, stop);
    };
    auto first_step = [&] { clipped_step(0, range_split_); };
    auto second_step = [&] { clipped_step(range_split_, end); };
    threads_.run(first_step, second_step);
  }
  return combine_loss_terms(add_slices(halves_[0].policy_stats, halves_[1].policy_stats),
                            add_slices(halves_[0].value_stats, halves_[1].value_stats),
                            loss_params);
}

}  // namespace swarmrl::learner
