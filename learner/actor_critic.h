// The shared model of every UAV: a policy MLP (observation -> action logits)
// and a separate value MLP (observation -> V), both in ONE flat parameter
// vector [policy | value] so the weights travel as one message. With
// model.observation_filter MEAN_STD the vector ends with the filter's shift
// and scale ([policy | value | shift | scale], observation_filter.h): both
// nets read the filtered observation, the action mask the raw one. The
// filter block is not trained; the learner writes it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "learner/action_mask.h"
#include "learner/aligned_floats.h"
#include "learner/mlp.h"

namespace swarmrl::pb {
class Config;
class ModelConfig;
}  // namespace swarmrl::pb

namespace swarmrl::learner {

struct ModelSpec {
  int obs_size = 0;
  int num_actions = 4;
  std::vector<int> hidden_sizes{256, 256};
  Activation activation = Activation::kTanh;
  ActionMask mask;                  // applied to the policy's logits wherever they are computed
  bool observation_filter = false;  // model.observation_filter MEAN_STD

  // The model of a resolved config, the only factory: observation size and
  // mask layout from config.env, hidden sizes, activation and mask from
  // config.model. Throws std::invalid_argument / ScenarioError naming the field.
  static ModelSpec from_config(const pb::Config& config);
};

class ActorCritic {
 public:
  ActorCritic() = default;
  explicit ActorCritic(const ModelSpec& spec);

  const ModelSpec& spec() const { return spec_; }
  const Mlp& policy() const { return policy_; }
  const Mlp& value() const { return value_; }
  std::int64_t num_params() const { return filter_offset() + filter_size(); }
  std::int64_t value_offset() const { return policy_.num_params(); }
  // The trained parameters are [0, filter_offset()); then the filter's shift
  // and scale (obs_size each), if any.
  std::int64_t filter_offset() const { return policy_.num_params() + value_.num_params(); }
  std::int64_t filter_size() const {
    return spec_.observation_filter ? 2 * std::int64_t{spec_.obs_size} : 0;
  }

  // Fresh parameters, RLlib-style normc: hidden layers 1.0, the policy's
  // logits layer `logits_std`, the value output `value_std` (PpoConfig's
  // logits_init_std, value_init_std); the filter, if any, the identity
  // (shift 0, scale 1) until the learner has seen observations.
  std::vector<float> initial_params(std::uint64_t seed, float logits_std = 0.01f,
                                    float value_std = 1.0f) const;

 private:
  ModelSpec spec_;
  Mlp policy_;
  Mlp value_;
};

// A copy of the policy for acting: weights, version, and the buffers of one
// batched forward pass of both heads.
class InferenceModel {
 public:
  InferenceModel(const ModelSpec& spec, int max_batch);

  const ActorCritic& model() const { return model_; }
  void set_weights(std::span<const float> weights, std::int64_t version);
  void set_weights(const float* weights, std::int64_t count, std::int64_t version);
  const AlignedFloats& weights() const { return weights_; }
  std::int64_t version() const { return version_; }

  // Forward pass of `n` observations (n x obs_size, row per sample); results
  // stay valid until the next call: logits (num_actions x n, column per
  // sample; masked by spec().mask) and values (n).
  void evaluate(const float* obs, int n);
  void evaluate_policy(const float* obs, int n);  // logits only
  const float* logits() const { return policy_ws_.output(); }
  const float* values() const { return value_ws_.output(); }

 private:
  // The nets' input: `obs` itself, or its filtered copy in input_.
  const float* net_input(const float* obs, int n);
  // The policy net on `input`, masked by the raw observations `obs`.
  void forward_policy(const float* input, const float* obs, int n);

  ActorCritic model_;
  AlignedFloats weights_;
  std::int64_t version_ = 0;
  MlpWorkspace<float> policy_ws_;
  MlpWorkspace<float> value_ws_;
  AlignedFloats input_;  // filtered observations (observation_filter only)
};

}  // namespace swarmrl::learner
