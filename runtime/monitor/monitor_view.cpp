#include "runtime/monitor/monitor_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "runtime/transport/enum_name.h"

namespace swarmrl::process {

namespace {

// A CROSS share, "-" when the iteration had no move to count.
std::string share(double v) {
  if (std::isnan(v)) return "-";
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

const char* state_name(transport::ActorState s) {
  constexpr std::array<const char*, 4> kNames{"starting", "waiting", "running", "stopping"};
  return transport::name_in(kNames, s);
}

const char* state_name(transport::LearnerState s) {
  constexpr std::array<const char*, 4> kNames{"starting", "training", "finished", "failed"};
  return transport::name_in(kNames, s);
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
    std::snprintf(
        line, sizeof line,
        "learner: %s  iteration %llu  policy v%llu  timesteps %llu  reward %.3f  coverage %.3f  "
        "crashes %.3f  cross bad %s good %s  steps/s %.0f  dropped %llu\n",
        state_name(p.state), static_cast<unsigned long long>(p.iteration),
        static_cast<unsigned long long>(p.policy_version),
        static_cast<unsigned long long>(p.timesteps_total), p.episode_reward_mean,
        p.full_coverage_rate, p.crash_rate, share(p.cross_bad).c_str(), share(p.cross_good).c_str(),
        p.steps_per_s, static_cast<unsigned long long>(p.dropped_total));
    out += line;
    // What the progress topic carries beyond that, and what follows from it:
    // the version differences are the batch's policy lag; the share of the
    // iteration the learner waited for fragments is its sampling share, the
    // rest is learning and recording.
    const double per_iteration =
        p.iteration > 0 ? static_cast<double>(p.timesteps_total) / static_cast<double>(p.iteration)
                        : 0.0;
    std::snprintf(
        line, sizeof line,
        "  policy lag mean %.2f max %d (min %d)  sampling %.0f%%  learning+recording %.0f%%  "
        "agent-steps/iteration %.0f\n",
        p.version_diff_avg, p.version_diff_max, p.version_diff_min, 100.0 * p.transport_wait_share,
        100.0 * std::max(0.0, 1.0 - p.transport_wait_share), per_iteration);
    out += line;
  } else {
    out += "learner: not seen\n";
  }
  // dropped: weights samples refused (invalid, going backwards); 2nd: samples
  // of a second learner of the run, ignored (docs/design.md "One learner per run").
  if (!actors_.empty())
    out += "  actor  state     steps/s   policy  lag  envs  dropped  2nd  pid      host\n";
  for (const auto& [id, s] : actors_) {
    std::snprintf(
        line, sizeof line, "  %5d  %-8s  %8.0f  v%-6llu  %3d  %4d  %7llu  %3llu  %-7d  %s\n", id,
        state_name(s.state), s.steps_per_s, static_cast<unsigned long long>(s.policy_version),
        s.policy_lag, s.num_envs, static_cast<unsigned long long>(s.dropped_weights),
        static_cast<unsigned long long>(s.other_learner_weights), s.pid, s.hostname.c_str());
    out += line;
  }
  return out;
}

}  // namespace swarmrl::process
