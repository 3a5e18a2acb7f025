#include "training_session.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "checkpoint.h"
#include "config_io.h"
#include "scenario.h"

namespace swarmrl::learner {
namespace {
constexpr std::size_t kEpisodeWindow = 100;
}

TrainingSession::TrainingSession(const pb::Config& resolved, int obs_size, int num_actions,
                                 const SessionOptions& options)
    : config_(resolved) {
  ModelSpec spec = ModelSpec::from_config(config_.model(), obs_size, num_actions);
  if (config_.model().action_mask() != pb::ModelConfig::NO_MASK) {
    // The mask reads the env's observation layout.
    const env::ObsLayout layout = env::ObsLayout::of(env::Scenario::from_config(config_.env()));
    spec.mask = ActionMask::from_config(config_.model(), layout);
    if (layout.size() != obs_size) {
      throw std::invalid_argument("model.action_mask: " + std::string(mask_mode_name(spec.mask.mode())) +
                                  " needs the env's observations (size " + std::to_string(layout.size()) +
                                  "), not observations of size " + std::to_string(obs_size));
    }
  }
  const PpoParams params = PpoParams::from_config(config_.ppo());
  trainer_ = std::make_unique<Trainer>(spec, params, config_.trainer().seed());
  run_dir_ = std::make_unique<RunDirectory>(options.run_dir, options.resume);
  if (options.resume) {
    const pb::Checkpoint ckpt = read_checkpoint(run_dir_->latest_checkpoint());
    check_compatible(ckpt, config_, trainer_->model().num_params(), run_dir_->latest_checkpoint());
    restore_trainer_state(ckpt, *trainer_);
    iteration_ = ckpt.iteration();
    timesteps_total_ = ckpt.timesteps_total();
    episodes_total_ = ckpt.episodes_total();
    best_reward_ = ckpt.has_best_reward() ? ckpt.best_reward() : best_reward_;
    elapsed_before_ = ckpt.elapsed_s();
    for (int i = 4; i + 4 <= ckpt.rng_state_size(); i += 4) {
      resumed_worker_rngs_.push_back({ckpt.rng_state(i), ckpt.rng_state(i + 1), ckpt.rng_state(i + 2),
                                      ckpt.rng_state(i + 3)});
    }
  }
  run_dir_->write_config(config_);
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
  return false;
}

pb::Checkpoint TrainingSession::make_checkpoint(const std::vector<Rng::State>& worker_rngs) const {
  pb::Checkpoint ckpt;
  *ckpt.mutable_config() = config_;
  ckpt.set_config_hash(config::config_hash(config_));
  ckpt.set_iteration(iteration_);
  ckpt.set_timesteps_total(timesteps_total_);
  ckpt.set_episodes_total(episodes_total_);
  ckpt.set_best_reward(best_reward_);
  ckpt.set_elapsed_s(elapsed_s());
  store_trainer_state(*trainer_, ckpt);
  for (const auto& s : worker_rngs) {
    for (std::uint64_t w : s) ckpt.add_rng_state(w);
  }
  return ckpt;
}

MetricsRow TrainingSession::train_iteration(const std::vector<TrajectoryFragment>& fragments,
                                            const MetricsRow& extra,
                                            const std::vector<Rng::State>& worker_rngs) {
  const auto t0 = std::chrono::steady_clock::now();
  const TrainStats stats = trainer_->train(fragments);
  const double learn_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++iteration_;

  int episodes_this_iter = 0;
  std::int64_t env_steps = 0;
  for (const auto& f : fragments) {
    env_steps += f.env_steps;
    for (const auto& e : f.episodes) {
      window_.push_back(e);
      if (window_.size() > kEpisodeWindow) window_.pop_front();
      ++episodes_this_iter;
    }
  }
  timesteps_total_ += stats.num_samples;
  env_steps_total_ += env_steps;
  episodes_total_ += episodes_this_iter;

  double reward_mean = std::numeric_limits<double>::quiet_NaN(), len_mean = reward_mean, coverage_rate = 0;
  if (!window_.empty()) {
    double r = 0, l = 0, c = 0;
    for (const auto& e : window_) {
      r += e.episode_return;
      l += e.length;
      c += e.complete ? 1 : 0;
    }
    reward_mean = r / window_.size();
    len_mean = l / window_.size();
    coverage_rate = c / window_.size();
  }

  const double elapsed = elapsed_s();
  // Agent-steps per second of wall time of this iteration (sampling + learning).
  const auto now = std::chrono::steady_clock::now();
  const double iteration_s = std::chrono::duration<double>(now - last_iteration_end_).count();
  last_iteration_end_ = now;
  MetricsRow row;
  row.set("training_iteration", iteration_);
  row.set("timesteps_total", static_cast<double>(timesteps_total_));
  row.set("episode_reward_mean", reward_mean);
  row.set("episode_len_mean", len_mean);
  row.set("episodes_this_iter", episodes_this_iter);
  row.set("full_coverage_rate", coverage_rate);
  row.set("kl", stats.kl);
  row.set("entropy", stats.entropy);
  row.set("kl_coeff", stats.kl_coeff);
  row.set("vf_loss", stats.vf_loss);
  row.set("policy_loss", stats.policy_loss);
  row.set("steps_per_s", stats.num_samples / std::max(iteration_s, 1e-9));
  row.set("time_total_s", elapsed);
  row.set("learn_time_s", learn_s);
  row.set("env_steps_total", static_cast<double>(env_steps_total_));
  row.set("episodes_total", static_cast<double>(episodes_total_));
  row.set("vf_explained_var", stats.vf_explained_var);
  row.set("clip_fraction", stats.clip_fraction);
  row.set("grad_norm", stats.grad_norm);
  row.set("policy_version", static_cast<double>(trainer_->policy_version()));
  for (const auto& [name, value] : extra.columns()) row.set(name, value);
  run_dir_->append_metrics(row);

  const bool is_best = !std::isnan(reward_mean) && reward_mean > best_reward_;
  if (is_best) best_reward_ = reward_mean;
  const auto& t = config_.trainer();
  run_dir_->save_checkpoint(make_checkpoint(worker_rngs), iteration_, is_best, t.checkpoint_every(),
                            t.keep_checkpoints());

  if (progress_) {
    ProgressInfo info;
    info.iteration = iteration_;
    info.iterations = t.iterations();
    info.timesteps = timesteps_total_;
    info.steps_per_s = row.get("steps_per_s");
    info.reward_mean = reward_mean;
    info.coverage_rate = coverage_rate;
    info.kl = stats.kl;
    info.entropy = stats.entropy;
    double left = -1;
    const double per_iter = elapsed / std::max(iteration_, 1);
    if (t.iterations() > 0) left = per_iter * (t.iterations() - iteration_);
    if (t.time_budget_s() > 0) {
      const double budget_left = std::max(0.0, t.time_budget_s() - elapsed);
      left = left < 0 ? budget_left : std::min(left, budget_left);
    }
    info.time_left_s = left;
    progress_->update(info);
  }
  return row;
}

void TrainingSession::finish() {
  if (progress_) progress_->finish();
}

}  // namespace swarmrl::learner
