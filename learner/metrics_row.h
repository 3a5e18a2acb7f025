// One row of training metrics per iteration, as progress.csv and
// result.jsonl hold it (RLlib-style column names). Each field is named for
// what it is; visit() lists every column once, in file order, so the files,
// the progress topic and the monitor all read the same names.
#pragma once

#include <cstdint>
#include <optional>

#include "learner/train_stats.h"

namespace swarmrl::learner {

// What every training run records (train --local and the DDS learner).
struct TrainingMetrics {
  int training_iteration = 0;
  std::int64_t timesteps_total = 0;  // agent-steps trained on so far
  double episode_reward_mean = 0;    // over the last 100 episodes; NaN before the first
  double episode_len_mean = 0;
  int episodes_this_iter = 0;
  double full_coverage_rate = 0;  // share of the last 100 episodes that ended COMPLETE
  // Share of the last 100 episodes in which a UAV crashed (eval's crash_rate).
  double crash_rate = 0;
  // CROSS shares of the bad and of the good UAVs' moves over the episodes
  // that ended in this iteration (eval's wind load by condition,
  // env/wind_load.h); NaN without such a move.
  double cross_bad = 0, cross_good = 0;
  TrainStats update;       // this iteration's PPO update
  double steps_per_s = 0;  // agent-steps per second of this iteration's wall time
  double time_total_s = 0;
  double learn_time_s = 0;
  std::int64_t env_steps_total = 0;
  std::int64_t episodes_total = 0;
  std::int64_t policy_version = 0;
  // Versions between the weights that trained and the weights that sampled
  // each fragment of the batch (0 in sync mode), mean over fragments and max.
  double policy_lag_mean = 0;
  int policy_lag_max = 0;
  // Shares of this iteration's wall time: sampling (waiting for fragments,
  // with the previous iteration's recording) and learning (the PPO update).
  double sample_time_share = 0;
  double learn_time_share = 0;

  template <class F>
  void visit(F&& column) const {
    column("training_iteration", training_iteration);
    column("timesteps_total", timesteps_total);
    column("episode_reward_mean", episode_reward_mean);
    column("episode_len_mean", episode_len_mean);
    column("episodes_this_iter", episodes_this_iter);
    column("full_coverage_rate", full_coverage_rate);
    column("kl", update.kl);
    column("entropy", update.entropy);
    column("kl_coeff", update.kl_coeff);
    column("vf_loss", update.vf_loss);
    column("policy_loss", update.policy_loss);
    column("steps_per_s", steps_per_s);
    column("time_total_s", time_total_s);
    column("learn_time_s", learn_time_s);
    column("env_steps_total", env_steps_total);
    column("episodes_total", episodes_total);
    column("vf_explained_var", update.vf_explained_var);
    column("clip_fraction", update.clip_fraction);
    column("grad_norm", update.grad_norm);
    column("policy_version", policy_version);
    column("policy_lag_mean", policy_lag_mean);
    column("policy_lag_max", policy_lag_max);
    column("sample_time_share", sample_time_share);
    column("learn_time_share", learn_time_share);
    column("cur_lr", update.lr);
    column("crash_rate", crash_rate);  // after the first runs: new columns go last
    column("cross_bad", cross_bad);
    column("cross_good", cross_good);
  }
};

// Fragments the distributed learner dropped so far, by reason; progress.csv's
// dropped_<reason> columns.
struct DroppedFragments {
  std::uint64_t foreign_run = 0;
  std::uint64_t config_hash = 0;
  std::uint64_t bad_shape = 0;
  std::uint64_t non_finite = 0;
  std::uint64_t stale = 0;          // policy version too old for the mode
  std::uint64_t other_learner = 0;  // sampled for a second learner of the run
  std::uint64_t total() const {
    return foreign_run + config_hash + bad_shape + non_finite + stale + other_learner;
  }
};

// Agent-steps the distributed learner accounted for, cumulative over the run
// and its resumes (runtime/training/step_ledger.h; docs/design.md,
// "Agent-steps accounted").
struct StepCounts {
  std::int64_t received = 0;               // valid fragments of this run's actors
  std::int64_t trained = 0;
  std::int64_t dropped_stale = 0;          // too old for the batch, or beyond its quota
  std::int64_t dropped_other_learner = 0;  // sampled with a previous learner's weights
  std::int64_t dropped_duplicate = 0;      // already accounted for (not in received)
  std::int64_t lost_in_transit = 0;        // a gap between two fragments heard
  std::int64_t lost_before_heard = 0;      // published before this learner process heard it
  std::int64_t lost_in_restart = 0;        // held by a killed learner since its checkpoint
  std::int64_t senders_forgotten = 0;      // incarnations beyond StepLedger::kMaxSenders
  std::int64_t pending() const {
    return received - trained - dropped_stale - dropped_other_learner;
  }
};

// What the distributed learner adds: its batch, its actors and what it
// dropped (cumulative counts).
struct TransportMetrics {
  int num_fragments = 0;
  int alive_actors = 0;
  DroppedFragments dropped;
  int other_learners = 0;  // second learners of the run seen on the domain
  int version_diff_min = 0;
  double version_diff_avg = 0;
  int version_diff_max = 0;
  double transport_wait_s = 0;
  double transport_wait_share = 0;  // of the iteration's wall time, waiting for fragments
  StepCounts steps;

  template <class F>
  void visit(F&& column) const {
    column("num_fragments", num_fragments);
    column("alive_actors", alive_actors);
    column("dropped_foreign_run", dropped.foreign_run);
    column("dropped_config_hash", dropped.config_hash);
    column("dropped_bad_shape", dropped.bad_shape);
    column("dropped_non_finite", dropped.non_finite);
    column("dropped_stale", dropped.stale);
    column("dropped_other_learner", dropped.other_learner);
    column("other_learners", other_learners);
    column("version_diff_min", version_diff_min);
    column("version_diff_avg", version_diff_avg);
    column("version_diff_max", version_diff_max);
    column("transport_wait_s", transport_wait_s);
    column("transport_wait_share", transport_wait_share);
    column("steps_received", steps.received);
    column("steps_trained", steps.trained);
    column("steps_pending", steps.pending());
    column("steps_dropped_stale", steps.dropped_stale);
    column("steps_dropped_other_learner", steps.dropped_other_learner);
    column("steps_dropped_duplicate", steps.dropped_duplicate);
    column("steps_lost_in_transit", steps.lost_in_transit);
    column("steps_lost_before_heard", steps.lost_before_heard);
    column("steps_lost_in_restart", steps.lost_in_restart);
    column("steps_senders_forgotten", steps.senders_forgotten);
  }
};

struct MetricsRow {
  TrainingMetrics training;
  std::optional<TransportMetrics> transport;  // distributed learner only

  // Every column, training first: column(name, value as double).
  template <class F>
  void visit(F&& column) const {
    const auto as_double = [&column](const char* name, auto value) {
      column(name, static_cast<double>(value));
    };
    training.visit(as_double);
    if (transport) transport->visit(as_double);
  }
};

}  // namespace swarmrl::learner
