// One training run around the trainer core, whatever feeds it fragments
// (in-process rollout workers for `swarmrl train --local`, DDS actors for the
// distributed learner): the run directory, resume from latest.ckpt, one
// metrics row and progress line per iteration, checkpoints (latest, best by
// trainer.best_by, the last few), and the stop rule (iterations or wall
// time budget). The caller samples; the session trains and records.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "env/rng.h"
#include "idl/swarmrl.pb.h"
#include "learner/aligned_floats.h"
#include "learner/best_checkpoint.h"
#include "learner/fragment.h"
#include "learner/memory_estimate.h"
#include "learner/metrics_row.h"
#include "learner/progress_line.h"
#include "learner/run_dir.h"
#include "learner/trainer.h"

namespace swarmrl::learner {

struct SessionOptions {
  std::string run_dir;     // runs/NAME
  bool resume = false;     // continue from run_dir/checkpoints/latest.ckpt
  bool progress = true;    // print the progress line on stderr
  MemoryPlan memory_plan;  // for RUN/resources.json (default: train --local)
};

class TrainingSession {
 public:
  // `resolved`: the resolved config (iterations, time budget, seed, ppo
  // section); `spec`: the model to train (ModelSpec::from_config(resolved),
  // or a hand-made one in tests). Throws on an unusable checkpoint.
  TrainingSession(const pb::Config& resolved, const ModelSpec& spec, const SessionOptions& options);

  Trainer& trainer() { return *trainer_; }
  const AlignedFloats& weights() const { return trainer_->weights(); }
  std::int64_t policy_version() const { return trainer_->policy_version(); }
  int iteration() const { return iteration_; }
  std::int64_t timesteps_total() const { return timesteps_total_; }
  int train_batch_size() const { return trainer_->params().train_batch_size; }
  double elapsed_s() const;
  bool done() const;  // iteration limit reached or time budget spent
  const RunDirectory& run_dir() const { return *run_dir_; }
  // Rollout RNG states stored by the checkpoint resumed from (empty if fresh).
  const std::vector<env::Rng::State>& resumed_worker_rngs() const { return resumed_worker_rngs_; }
  // The distributed learner's step ledger stored by the checkpoint resumed
  // from (empty if fresh, or resumed from a checkpoint without one).
  const pb::StepLedger& resumed_step_ledger() const { return resumed_step_ledger_; }

  // Trains one iteration on `fragments`; `transport` (the DDS learner's
  // batch, actor and drop counts) joins the row; `worker_rngs` go into the
  // checkpoint, and so does `step_ledger` (the DDS learner's, if any).
  // Returns the row written.
  MetricsRow train_iteration(const std::vector<TrajectoryFragment>& fragments,
                             const std::optional<TransportMetrics>& transport,
                             const std::vector<env::Rng::State>& worker_rngs,
                             const pb::StepLedger* step_ledger = nullptr);

  // Ends the progress line, and the run's files: rows still waiting for a
  // full disk, and the checkpoint they held back, are tried again every
  // second for up to `wait`. False if they could not be written (said on
  // stderr, with what a resume starts from): the caller exits nonzero.
  bool finish(std::chrono::milliseconds wait = kFinishWait);
  static constexpr std::chrono::milliseconds kFinishWait{120'000};

 private:
  pb::Checkpoint make_checkpoint(const std::vector<env::Rng::State>& worker_rngs,
                                 const pb::StepLedger* step_ledger) const;
  void save_run_state(std::size_t rows_waiting, const pb::Checkpoint& checkpoint, bool is_best);

  pb::Config config_;
  BestCheckpointRule best_;  // which iteration is best.ckpt
  std::unique_ptr<Trainer> trainer_;
  std::unique_ptr<RunDirectory> run_dir_;
  std::unique_ptr<ProgressLine> progress_;
  std::chrono::steady_clock::time_point start_, last_iteration_end_;
  double elapsed_before_ = 0.0;  // from the checkpoint resumed
  int iteration_ = 0;
  std::int64_t timesteps_total_ = 0;
  std::int64_t env_steps_total_ = 0;
  std::int64_t episodes_total_ = 0;
  std::deque<EpisodeStats> window_;  // last 100 episodes (RLlib's smoothing)
  std::vector<env::Rng::State> resumed_worker_rngs_;
  pb::StepLedger resumed_step_ledger_;
  bool run_files_failing_ = false;  // rows or a checkpoint not written: said once
  // The newest checkpoint not written while the run files fail, and whether
  // it was best: finish() writes it.
  std::optional<pb::Checkpoint> unsaved_;
  bool unsaved_is_best_ = false;
  bool try_unsaved();
};

}  // namespace swarmrl::learner
