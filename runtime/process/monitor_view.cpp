#include "monitor_view.h"

#include <cstdio>

namespace swarmrl::process {

namespace {

const char* state_name(transport::ActorState s) {
  switch (s) {
    case transport::ActorState::starting: return "starting";
    case transport::ActorState::waiting_for_weights: return "waiting";
    case transport::ActorState::running: return "running";
    case transport::ActorState::stopping: return "stopping";
  }
  return "?";
}

const char* state_name(transport::LearnerState s) {
  switch (s) {
    case transport::LearnerState::starting: return "starting";
    case transport::LearnerState::training: return "training";
    case transport::LearnerState::finished: return "finished";
    case transport::LearnerState::failed: return "failed";
  }
  return "?";
}

}  // namespace

void MonitorView::on_status(const transport::ActorStatus& status) {
  if (status.run_id != run_) return;
  if (status.state == transport::ActorState::stopping) {
    actors_.erase(status.actor_id);
  } else {
    actors_[status.actor_id] = status;
  }
}

void MonitorView::on_lost(std::int32_t actor_id) { actors_.erase(actor_id); }

void MonitorView::on_progress(const transport::TrainingProgress& progress) {
  if (progress.run_id != run_) return;
  if (!progress_ || progress.iteration >= progress_->iteration) progress_ = progress;
}

std::string MonitorView::render() const {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "run %s: %d actor(s) alive\n", run_.c_str(), alive_actors());
  out += line;
  if (progress_) {
    const auto& p = *progress_;
    std::snprintf(line, sizeof line,
                  "learner: %s  iteration %llu  policy v%llu  timesteps %llu  reward %.3f  coverage %.3f  "
                  "steps/s %.0f  transport wait %.0f%%  dropped %llu  version diff %d/%.2f/%d\n",
                  state_name(p.state), static_cast<unsigned long long>(p.iteration),
                  static_cast<unsigned long long>(p.policy_version),
                  static_cast<unsigned long long>(p.timesteps_total), p.episode_reward_mean, p.coverage_mean,
                  p.steps_per_s, 100.0 * p.transport_wait_share, static_cast<unsigned long long>(p.dropped_total),
                  p.version_diff_min, p.version_diff_avg, p.version_diff_max);
    out += line;
  } else {
    out += "learner: not seen\n";
  }
  if (!actors_.empty()) out += "  actor  state     steps/s   policy  lag  envs  pid      host\n";
  for (const auto& [id, s] : actors_) {
    std::snprintf(line, sizeof line, "  %5d  %-8s  %8.0f  v%-6llu  %3d  %4d  %-7d  %s\n", id, state_name(s.state),
                  s.steps_per_s, static_cast<unsigned long long>(s.policy_version), s.policy_lag, s.num_envs, s.pid,
                  s.hostname.c_str());
    out += line;
  }
  return out;
}

}  // namespace swarmrl::process
