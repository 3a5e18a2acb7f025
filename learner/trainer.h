// The trainer core: one PPO iteration on trajectory fragments from any
// source (the in-process rollout workers of `swarmrl train --local`, or the
// DDS learner's subscriptions). GAE per fragment, advantages standardised
// over the whole train batch, then num_epochs passes of shuffled minibatches
// with Adam, then the adaptive KL coefficient.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "env/rng.h"
#include "learner/actor_critic.h"
#include "learner/adam.h"
#include "learner/aligned_floats.h"
#include "learner/fragment.h"
#include "learner/mlp.h"
#include "learner/observation_filter.h"
#include "learner/parallel_pair.h"
#include "learner/ppo_loss.h"
#include "learner/train_stats.h"

namespace swarmrl::pb {
class PpoConfig;
}

namespace swarmrl::learner {

// What ppo.train_batch_size counts (idl/swarmrl.proto PpoConfig.count_steps_by).
enum class StepCount { kAgentSteps, kEnvSteps };
// What ppo.vf_clip_param clips (PpoConfig.vf_clip); see ppo_loss.h.
using VfClip = VfClipMode;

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
  VfClip vf_clip = VfClip::kSquaredError;
  StepCount count_steps_by = StepCount::kAgentSteps;
  bool max_steps_terminal = false;  // PpoConfig.max_steps_end TERMINAL (the actors apply it)
  double logits_init_std = 0.01;
  double value_init_std = 1.0;
  double reward_scale = 1.0;
  // (timestep, lr) points of PpoConfig.lr_schedule; empty: lr throughout.
  std::vector<std::pair<std::int64_t, double>> lr_schedule = {};

  // The learning rate after `timesteps` agent-steps trained: lr_schedule
  // interpolated linearly, its last lr past its end (RLlib's
  // PiecewiseSchedule with outside_value = the last lr), or lr.
  double lr_at(std::int64_t timesteps) const;

  // The steps of `fragment` that count towards train_batch_size.
  std::int64_t counted_steps(const TrajectoryFragment& fragment) const;
  // Counted steps per env step of an env with `num_uavs` UAVs, at most.
  int steps_per_env_step(int num_uavs) const {
    return count_steps_by == StepCount::kEnvSteps ? 1 : num_uavs;
  }

  // From a resolved config.ppo; throws std::invalid_argument naming the field.
  static PpoParams from_config(const pb::PpoConfig& ppo);
};

class Trainer {
 public:
  // threads: 1, or 2 to run the two halves of each minibatch update side by
  // side (trainer.learner_threads; the same result bit for bit).
  Trainer(const ModelSpec& spec, const PpoParams& params, std::uint64_t seed, int threads = 1);

  // One PPO iteration on `fragments` (all of them: the caller decides which
  // fragments belong to this iteration). Throws std::invalid_argument if a
  // fragment does not fit the model (obs size, actions, segment ends).
  TrainStats train(const std::vector<TrajectoryFragment>& fragments);

  const ActorCritic& model() const { return model_; }
  const PpoParams& params() const { return params_; }
  const AlignedFloats& weights() const { return weights_; }
  std::int64_t policy_version() const { return policy_version_; }
  double kl_coeff() const { return kl_coeff_; }
  const Adam& adam() const { return adam_; }
  // The learning rate of the next updates (the session follows ppo.lr_schedule).
  void set_lr(double lr) { adam_.set_lr(lr); }
  const env::Rng& rng() const { return rng_; }

  // Restores the state a checkpoint holds; throws if sizes do not match.
  void restore(std::vector<float> weights, std::vector<float> adam_m, std::vector<float> adam_v,
               std::int64_t adam_steps, double kl_coeff, const env::Rng::State& rng_state,
               std::int64_t policy_version);

  // model.observation_filter MEAN_STD: every observation trained on so far.
  // Batch k is trained with the filter its actors sampled with (that of
  // version k - 1, exact in SYNC mode); its observations then join the
  // statistics, and the filter block of weights() is rewritten from them for
  // version k. Empty (width 0) without the filter.
  const ObservationStats& observation_stats() const { return obs_stats_; }
  // Throws std::invalid_argument if the width is not the model's obs_size.
  void restore_observation_stats(ObservationStats stats);

  // Floating-point operations of the GEMMs of one minibatch update
  // (forward + backward of both nets).
  double flops_per_update() const;

 private:
  PpoLossStats update_minibatch(const std::uint32_t* indices, int m);

  ActorCritic model_;
  PpoParams params_;
  AlignedFloats weights_;
  AlignedFloats grad_;
  Adam adam_;
  env::Rng rng_;
  double kl_coeff_;
  std::int64_t policy_version_ = 0;
  double last_grad_norm_ = 0.0;
  ObservationStats obs_stats_;

  // The assembled train batch. The behaviour policy's log-probabilities and
  // the mask's allowed moves are the same in every epoch: computed once here.
  AlignedFloats obs_, logp_, old_log_probs_, values_, advantages_, targets_;
  std::vector<std::int32_t> actions_;
  std::vector<std::uint8_t> allowed_;
  std::vector<std::uint32_t> order_;
  // A minibatch is split into two halves of its rows; each learner thread
  // takes one and runs both nets on it (gather, forward, the loss, backward
  // into its own gradient), then each takes one range of the parameters (the
  // sum of the two gradients there, Adam). The halves' work is the same size,
  // and the result does not depend on the number of threads: one thread runs
  // the same four tasks one after the other.
  struct MinibatchHalf {
    MinibatchHalf(const ActorCritic& model, int max_rows);
    // Rows gathered contiguous; obs filtered in place (observation_filter).
    AlignedFloats obs, old_log_probs, logp, adv, targets, values, d_logits, d_values;
    std::vector<std::int32_t> actions;
    std::vector<std::uint8_t> allowed;
    MlpWorkspace<float> policy_ws, value_ws;
    AlignedFloats grad;  // of both nets over this half's rows
    PpoLossStats policy_stats, value_stats;
  };
  void update_half(MinibatchHalf& half, const std::uint32_t* indices, int rows, int m,
                   const PpoLossParams& loss_params);
  // Sums the halves' gradients over params [begin, stop), steps Adam there
  // unless a global norm is clipped; returns the sum's squares.
  double combine_range(std::size_t begin, std::size_t stop, bool step);

  std::array<MinibatchHalf, 2> halves_;
  std::size_t range_split_ = 0;  // where the second parameter range starts
  ParallelPair threads_;         // last: its worker touches the members above only inside run()
};

}  // namespace swarmrl::learner
