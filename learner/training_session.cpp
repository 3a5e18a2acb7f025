#include "learner/training_session.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include "env/scenario.h"
#include "idl/config_io.h"
#include "learner/checkpoint.h"
#include "learner/memory_limit.h"

namespace swarmrl::learner {
namespace {
constexpr std::size_t kEpisodeWindow = 100;

// The bad and good UAVs' CROSS shares over a set of episodes.
class CrossShares {
 public:
  void add(const EpisodeStats& e) {
    moves_bad_ += e.moves_bad;
    cross_bad_ += e.cross_bad;
    moves_good_ += e.moves_good;
    cross_good_ += e.cross_good;
  }
  double bad() const { return share(cross_bad_, moves_bad_); }
  double good() const { return share(cross_good_, moves_good_); }

 private:
  static double share(long long cross, long long moves) {
    return moves > 0 ? static_cast<double>(cross) / static_cast<double>(moves)
                     : std::numeric_limits<double>::quiet_NaN();
  }
  long long moves_bad_ = 0, cross_bad_ = 0, moves_good_ = 0, cross_good_ = 0;
};

}  // namespace

TrainingSession::TrainingSession(const pb::Config& resolved, const ModelSpec& spec,
                                 const SessionOptions& options)
    : config_(resolved),
      best_(resolved.trainer().best_by(), resolved.trainer().best_window_episodes()) {
  const PpoParams params = PpoParams::from_config(config_.ppo());
  trainer_ = std::make_unique<Trainer>(spec, params, config_.trainer().seed(),
                                       config_.trainer().learner_threads());
  run_dir_ = std::make_unique<RunDirectory>(options.run_dir, options.resume);
  if (options.resume) {
    const pb::Checkpoint ckpt = read_checkpoint(run_dir_->latest_checkpoint());
    check_compatible(ckpt, config_, trainer_->model().num_params(), run_dir_->latest_checkpoint());
    restore_trainer_state(ckpt, *trainer_);
    iteration_ = ckpt.iteration();
    timesteps_total_ = ckpt.timesteps_total();
    episodes_total_ = ckpt.episodes_total();
    // A resume with another best rule starts its best afresh.
    if (ckpt.has_best_score()) {
      if (ckpt.best_by() == best_.by() && ckpt.best_window_episodes() == best_.window_episodes()) {
        best_.restore(ckpt.best_score());
      }
    } else if (ckpt.has_best_reward() && best_.by() == pb::EPISODE_REWARD_MEAN) {
      best_.restore(ckpt.best_reward());  // a checkpoint from before best_by
    }
    elapsed_before_ = ckpt.elapsed_s();
    resumed_step_ledger_ = ckpt.step_ledger();
    run_dir_->trim_after(ckpt.iteration());
    for (int i = 4; i + 4 <= ckpt.rng_state_size(); i += 4) {
      resumed_worker_rngs_.push_back(
          {ckpt.rng_state(i), ckpt.rng_state(i + 1), ckpt.rng_state(i + 2), ckpt.rng_state(i + 3)});
    }
  }
  run_dir_->write_config(config_);
  const auto limit = available_memory();
  try {  // informational: a full disk must not keep a resumed learner from starting
    run_dir_->write_resources(resources_json(estimate_memory(config_, spec, options.memory_plan),
                                             limit ? limit->bytes : -1,
                                             limit ? limit->source : "unknown"));
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "swarmrl: %s; resources.json not updated, training goes on\n", e.what());
  }
  if (options.progress) progress_ = std::make_unique<ProgressLine>(stderr);
  start_ = std::chrono::steady_clock::now();
  last_iteration_end_ = start_;
}

double TrainingSession::elapsed_s() const {
  return elapsed_before_ +
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool TrainingSession::done() const {
  const auto& t = config_.trainer();
  if (t.iterations() > 0 && iteration_ >= t.iterations()) return true;
  if (t.time_budget_s() > 0 && elapsed_s() >= t.time_budget_s()) return true;
  if (t.timesteps_total() > 0 && timesteps_total_ >= t.timesteps_total()) return true;
  return false;
}

pb::Checkpoint TrainingSession::make_checkpoint(const std::vector<env::Rng::State>& worker_rngs,
                                                const pb::StepLedger* step_ledger) const {
  pb::Checkpoint ckpt;
  *ckpt.mutable_config() = config_;
  ckpt.set_config_hash(config::config_hash(config_));
  ckpt.set_iteration(iteration_);
  ckpt.set_timesteps_total(timesteps_total_);
  ckpt.set_episodes_total(episodes_total_);
  ckpt.set_best_by(best_.by());
  ckpt.set_best_window_episodes(best_.window_episodes());
  if (best_.has_best()) ckpt.set_best_score(best_.best_score());
  ckpt.set_elapsed_s(elapsed_s());
  store_trainer_state(*trainer_, ckpt);
  for (const auto& s : worker_rngs) {
    for (std::uint64_t w : s) ckpt.add_rng_state(w);
  }
  if (step_ledger) *ckpt.mutable_step_ledger() = *step_ledger;
  return ckpt;
}

MetricsRow TrainingSession::train_iteration(const std::vector<TrajectoryFragment>& fragments,
                                            const std::optional<TransportMetrics>& transport,
                                            const std::vector<env::Rng::State>& worker_rngs,
                                            const pb::StepLedger* step_ledger) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t trained_version = trainer_->policy_version();
  // RLlib sets the lr from the steps sampled before this batch (lr_schedule).
  trainer_->set_lr(trainer_->params().lr_at(timesteps_total_));
  const TrainStats stats = trainer_->train(fragments);
  const double learn_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++iteration_;

  int episodes_this_iter = 0;
  std::int64_t env_steps = 0;
  CrossShares cross;
  for (const auto& f : fragments) {
    env_steps += f.env_steps;
    for (const auto& e : f.episodes) {
      cross.add(e);
      window_.push_back(e);
      if (window_.size() > kEpisodeWindow) window_.pop_front();
      best_.add(e);
      ++episodes_this_iter;
    }
  }
  timesteps_total_ += stats.num_samples;
  env_steps_total_ += env_steps;
  episodes_total_ += episodes_this_iter;

  double reward_mean = std::numeric_limits<double>::quiet_NaN(), len_mean = reward_mean;
  double coverage_rate = 0, crash_rate = 0;
  if (!window_.empty()) {
    double r = 0, l = 0, c = 0, crashed = 0;
    for (const auto& e : window_) {
      r += e.episode_return;
      l += e.length;
      c += e.complete ? 1 : 0;
      crashed += e.crashed_uavs > 0 ? 1 : 0;
    }
    const double n = static_cast<double>(window_.size());
    reward_mean = r / n;
    len_mean = l / n;
    coverage_rate = c / n;
    crash_rate = crashed / n;
  }

  const double elapsed = elapsed_s();
  // Agent-steps per second of wall time of this iteration (sampling + learning).
  const auto now = std::chrono::steady_clock::now();
  const auto iteration_start = last_iteration_end_;
  const double iteration_s = std::chrono::duration<double>(now - iteration_start).count();
  last_iteration_end_ = now;
  MetricsRow row;
  TrainingMetrics& m = row.training;
  m.training_iteration = iteration_;
  m.timesteps_total = timesteps_total_;
  m.episode_reward_mean = reward_mean;
  m.episode_len_mean = len_mean;
  m.episodes_this_iter = episodes_this_iter;
  m.full_coverage_rate = coverage_rate;
  m.crash_rate = crash_rate;
  m.cross_bad = cross.bad();
  m.cross_good = cross.good();
  m.update = stats;
  m.steps_per_s = stats.num_samples / std::max(iteration_s, 1e-9);
  m.time_total_s = elapsed;
  m.learn_time_s = learn_s;
  m.env_steps_total = env_steps_total_;
  m.episodes_total = episodes_total_;
  m.policy_version = trainer_->policy_version();
  if (!fragments.empty()) {
    double lag_sum = 0;
    for (const auto& f : fragments) {
      const std::int64_t lag = trained_version - f.policy_version;
      lag_sum += static_cast<double>(lag);
      m.policy_lag_max = std::max(m.policy_lag_max, static_cast<int>(lag));
    }
    m.policy_lag_mean = lag_sum / static_cast<double>(fragments.size());
  }
  const double wall_s = std::max(iteration_s, 1e-9);
  m.sample_time_share = std::chrono::duration<double>(t0 - iteration_start).count() / wall_s;
  m.learn_time_share = learn_s / wall_s;
  row.transport = transport;
  const std::size_t waiting = run_dir_->append_metrics(row);
  const bool is_best = best_.update();
  const auto& t = config_.trainer();
  save_run_state(waiting, make_checkpoint(worker_rngs, step_ledger), is_best);

  if (progress_) {
    ProgressInfo info;
    info.iteration = iteration_;
    info.iterations = t.iterations();
    info.timesteps = timesteps_total_;
    info.steps_per_s = m.steps_per_s;
    info.reward_mean = reward_mean;
    info.coverage_rate = coverage_rate;
    info.crash_rate = crash_rate;
    info.cross_bad = m.cross_bad;
    info.cross_good = m.cross_good;
    info.kl = stats.kl;
    info.entropy = stats.entropy;
    double left = -1;
    const double per_iter = elapsed / std::max(iteration_, 1);
    if (t.iterations() > 0) left = per_iter * (t.iterations() - iteration_);
    if (t.time_budget_s() > 0) {
      const double budget_left = std::max(0.0, t.time_budget_s() - elapsed);
      left = left < 0 ? budget_left : std::min(left, budget_left);
    }
    if (t.timesteps_total() > 0 && timesteps_total_ > 0) {
      // At the run's mean rate so far.
      const double per_step = elapsed / static_cast<double>(timesteps_total_);
      const double steps_left =
          static_cast<double>(std::max<std::int64_t>(0, t.timesteps_total() - timesteps_total_));
      const double timesteps_left = per_step * steps_left;
      left = left < 0 ? timesteps_left : std::min(left, timesteps_left);
    }
    info.time_left_s = left;
    progress_->update(info);
  }
  return row;
}

// A full disk: rows wait in memory and checkpoints pause, training goes on
// (docs/design.md, "Run files"). A checkpoint follows only rows already on
// disk, so one resumed from never lacks the rows before it; rows after it are
// trimmed on resume (RunDirectory::trim_after).
void TrainingSession::save_run_state(std::size_t rows_waiting, const pb::Checkpoint& checkpoint,
                                     bool is_best) {
  if (rows_waiting > 0) {
    unsaved_ = checkpoint;
    unsaved_is_best_ = unsaved_is_best_ || is_best;
    if (!run_files_failing_) {
      std::fprintf(stderr,
                   "swarmrl: %s; the run's rows wait in memory (%zu now) and checkpoints pause "
                   "until it can be written, training goes on\n",
                   run_dir_->write_error().c_str(), rows_waiting);
      run_files_failing_ = true;
    }
    return;
  }
  const auto& t = config_.trainer();
  try {
    run_dir_->save_checkpoint(checkpoint, iteration_, is_best, t.checkpoint_every(),
                              t.keep_checkpoints());
  } catch (const std::exception& e) {
    unsaved_ = checkpoint;
    unsaved_is_best_ = unsaved_is_best_ || is_best;
    if (!run_files_failing_) {
      std::fprintf(stderr, "swarmrl: %s; checkpoints pause until it can be written\n", e.what());
      run_files_failing_ = true;
    }
    return;
  }
  unsaved_.reset();
  unsaved_is_best_ = false;
  if (run_files_failing_) {
    std::fprintf(stderr,
                 "swarmrl: the run directory is writable again: rows through iteration "
                 "%d and its checkpoint written\n",
                 iteration_);
    run_files_failing_ = false;
  }
}

bool TrainingSession::try_unsaved() {
  if (run_dir_->flush() > 0) return false;
  if (!unsaved_) return true;
  const auto& t = config_.trainer();
  try {
    run_dir_->save_checkpoint(*unsaved_, unsaved_->iteration(), unsaved_is_best_,
                              t.checkpoint_every(), t.keep_checkpoints());
  } catch (const std::exception&) {
    return false;
  }
  unsaved_.reset();
  return true;
}

// A run that ends while its disk is full must not lose the rows it held
// (docs/design.md, "Run files"): it waits a while for the disk, then says
// what is lost and fails.
bool TrainingSession::finish(std::chrono::milliseconds wait) {
  if (progress_) progress_->finish();
  if (!run_files_failing_) return true;
  std::fprintf(stderr,
               "swarmrl: the run ends with rows or a checkpoint not yet written (%s); trying "
               "for up to %lld s\n",
               run_dir_->write_error().c_str(),
               static_cast<long long>(std::chrono::duration_cast<std::chrono::seconds>(wait).count()));
  const auto until = std::chrono::steady_clock::now() + wait;
  while (!try_unsaved()) {
    if (std::chrono::steady_clock::now() >= until) {
      std::fprintf(stderr,
                   "swarmrl: %s: rows after the last checkpoint were not written and are lost; "
                   "`--resume` trains them again from checkpoints/latest.ckpt\n",
                   run_dir_->write_error().empty() ? "the checkpoint could not be written"
                                                   : run_dir_->write_error().c_str());
      return false;
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  std::fprintf(stderr, "swarmrl: the run directory is writable again: every row and the last "
                       "checkpoint written\n");
  run_files_failing_ = false;
  return true;
}

}  // namespace swarmrl::learner
