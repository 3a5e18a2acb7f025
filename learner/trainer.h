// The trainer core: one PPO iteration on trajectory fragments from any
// source (the in-process rollout workers of `swarmrl train --local`, or the
// DDS learner's subscriptions). GAE per fragment, advantages standardised
// over the whole train batch, then num_epochs passes of shuffled minibatches
// with Adam, then the adaptive KL coefficient.
#pragma once

#include <cstdint>
#include <vector>

#include "actor_critic.h"
#include "adam.h"
#include "fragment.h"
#include "mlp.h"
#include "ppo_loss.h"
#include "random.h"

namespace swarmrl::pb {
class PpoConfig;
}

namespace swarmrl::learner {

struct PpoParams {
  double lr = 5e-5;
  double gamma = 0.99;
  double lambda = 1.0;
  double clip_param = 0.3;
  double vf_clip_param = 10.0;
  double vf_loss_coeff = 1.0;
  double kl_coeff = 0.2;
  double kl_target = 0.01;
  double entropy_coeff = 0.0;
  int train_batch_size = 4000;
  int minibatch_size = 128;
  int num_epochs = 30;
  bool standardize_advantages = true;
  double grad_clip = 0.0;

  // From a resolved config.ppo; throws std::invalid_argument naming the field.
  static PpoParams from_config(const pb::PpoConfig& ppo);
};

// Statistics of one iteration (means over its minibatch updates).
struct TrainStats {
  std::int64_t num_samples = 0;   // agent-steps trained on
  int num_updates = 0;            // minibatch gradient steps
  double policy_loss = 0.0;
  double vf_loss = 0.0;
  double kl = 0.0;
  double entropy = 0.0;
  double total_loss = 0.0;
  double clip_fraction = 0.0;
  double grad_norm = 0.0;
  double kl_coeff = 0.0;          // after this iteration's adaptation
  double vf_explained_var = 0.0;  // of the behaviour values, before the update
  double advantage_mean = 0.0;    // before standardisation
};

class Trainer {
 public:
  Trainer(const ModelSpec& spec, const PpoParams& params, std::uint64_t seed);

  // One PPO iteration on `fragments` (all of them: the caller decides which
  // fragments belong to this iteration). Throws std::invalid_argument if a
  // fragment does not fit the model (obs size, actions, segment ends).
  TrainStats train(const std::vector<TrajectoryFragment>& fragments);

  const ActorCritic& model() const { return model_; }
  const PpoParams& params() const { return params_; }
  const std::vector<float>& weights() const { return weights_; }
  std::int64_t policy_version() const { return policy_version_; }
  double kl_coeff() const { return kl_coeff_; }
  const Adam& adam() const { return adam_; }
  const Rng& rng() const { return rng_; }

  // Restores the state a checkpoint holds; throws if sizes do not match.
  void restore(std::vector<float> weights, std::vector<float> adam_m, std::vector<float> adam_v,
               std::int64_t adam_steps, double kl_coeff, const Rng::State& rng_state,
               std::int64_t policy_version);

  // Floating-point operations of the GEMMs of one minibatch update
  // (forward + backward of both nets).
  double flops_per_update() const;

 private:
  void gather_minibatch(const std::uint32_t* indices, int m);
  PpoLossStats update_minibatch(int m);

  ActorCritic model_;
  PpoParams params_;
  std::vector<float> weights_;
  std::vector<float> grad_;
  Adam adam_;
  Rng rng_;
  double kl_coeff_;
  std::int64_t policy_version_ = 0;
  double last_grad_norm_ = 0.0;

  // The assembled train batch.
  std::vector<float> obs_, logp_, logits_, values_, advantages_, targets_;
  std::vector<std::int32_t> actions_;
  std::vector<std::uint32_t> order_;
  // One minibatch, gathered contiguous.
  std::vector<float> mb_obs_, mb_logp_, mb_logits_, mb_adv_, mb_targets_;
  std::vector<std::int32_t> mb_actions_;
  std::vector<float> d_logits_, d_values_;
  MlpWorkspace<float> policy_ws_, value_ws_;
};

}  // namespace swarmrl::learner
