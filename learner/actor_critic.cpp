#include "learner/actor_critic.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "env/rng.h"
#include "env/scenario.h"
#include "idl/swarmrl.pb.h"
#include "learner/observation_filter.h"

namespace swarmrl::learner {

ModelSpec ModelSpec::from_config(const pb::Config& config) {
  const env::Scenario scenario = env::Scenario::from_config(config.env());
  const pb::ModelConfig& model = config.model();
  ModelSpec spec;
  spec.obs_size = scenario.obs_size();
  spec.num_actions = env::kNumActions;
  if (model.hidden_sizes_size() > 0) {
    spec.hidden_sizes.assign(model.hidden_sizes().begin(), model.hidden_sizes().end());
  }
  for (int h : spec.hidden_sizes) {
    if (h <= 0 || h > 8192) {
      throw std::invalid_argument("model.hidden_sizes: " + std::to_string(h) +
                                  " is not a layer size; expected 1 to 8192");
    }
  }
  spec.activation = model.activation() == pb::RELU ? Activation::kRelu : Activation::kTanh;
  spec.mask = ActionMask::from_config(model, env::ObsLayout::of(scenario));
  spec.observation_filter = model.observation_filter() == pb::ModelConfig::MEAN_STD;
  return spec;
}

ActorCritic::ActorCritic(const ModelSpec& spec)
    : spec_(spec),
      policy_(spec.obs_size, spec.hidden_sizes, spec.num_actions, spec.activation),
      value_(spec.obs_size, spec.hidden_sizes, 1, spec.activation) {}

std::vector<float> ActorCritic::initial_params(std::uint64_t seed, float logits_std,
                                               float value_std) const {
  std::vector<float> params(static_cast<std::size_t>(num_params()));
  env::Rng rng(env::derive_seed(seed, 0x1417));
  policy_.init(params.data(), rng, 1.0f, logits_std);
  value_.init(params.data() + value_offset(), rng, 1.0f, value_std);
  if (spec_.observation_filter) {
    float* const scale = params.data() + filter_offset() + spec_.obs_size;
    std::fill(scale, scale + spec_.obs_size, 1.0f);  // shift 0 (as initialised), scale 1
  }
  return params;
}

InferenceModel::InferenceModel(const ModelSpec& spec, int max_batch)
    : model_(spec),
      weights_(static_cast<std::size_t>(model_.num_params()), 0.0f),
      policy_ws_(model_.policy(), max_batch),
      value_ws_(model_.value(), max_batch),
      input_(spec.observation_filter ? static_cast<std::size_t>(max_batch) * spec.obs_size : 0) {}

void InferenceModel::set_weights(std::span<const float> weights, std::int64_t version) {
  set_weights(weights.data(), static_cast<std::int64_t>(weights.size()), version);
}

void InferenceModel::set_weights(const float* weights, std::int64_t count, std::int64_t version) {
  if (count != model_.num_params()) {
    throw std::invalid_argument("policy weights: got " + std::to_string(count) +
                                " parameters, the model has " +
                                std::to_string(model_.num_params()));
  }
  weights_.assign(weights, weights + count);
  version_ = version;
}

const float* InferenceModel::net_input(const float* obs, int n) {
  if (!model_.spec().observation_filter) return obs;
  if (n > policy_ws_.max_batch())
    throw std::invalid_argument("evaluate: batch exceeds the model's");
  const float* shift = weights_.data() + model_.filter_offset();
  apply_observation_filter(shift, shift + model_.spec().obs_size, model_.spec().obs_size, n, obs,
                           input_.data());
  return input_.data();
}

void InferenceModel::forward_policy(const float* input, const float* obs, int n) {
  mlp_forward(model_.policy(), weights_.data(), input, n, policy_ws_);
  model_.spec().mask.apply(obs, n, policy_ws_.output());  // the mask reads the raw observation
}

void InferenceModel::evaluate_policy(const float* obs, int n) {
  forward_policy(net_input(obs, n), obs, n);
}

void InferenceModel::evaluate(const float* obs, int n) {
  const float* input = net_input(obs, n);  // filtered once for both nets
  forward_policy(input, obs, n);
  mlp_forward(model_.value(), weights_.data() + model_.value_offset(), input, n, value_ws_);
}

}  // namespace swarmrl::learner
