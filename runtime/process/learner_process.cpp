#include "learner_process.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <thread>

#include "batch_assembler.h"
#include "config_io.h"
#include "fragment_codec.h"
#include "scenario.h"
#include "shutdown_watchdog.h"
#include "training_session.h"

namespace swarmrl::process {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Which actors are alive: seen on actor_status, not reported lost since.
class ActorRoster {
 public:
  ActorRoster(transport::ActorStatusReader& reader, const RunIdentity& identity)
      : reader_(reader), identity_(identity) {}

  // Drains pending statuses and losses; calls on_lost for each lost actor.
  template <class OnLost>
  void poll(OnLost on_lost) {
    transport::ActorStatus s;
    while (reader_.take(s, 0ms)) {
      if (s.run_id != identity_.run_id || s.config_hash != identity_.config_hash) continue;
      if (s.state == transport::ActorState::stopping) {
        if (alive_.erase(s.actor_id)) on_lost(s.actor_id);
        continue;
      }
      alive_[s.actor_id] = s;
    }
    for (const int id : reader_.take_lost_actors()) {
      if (alive_.erase(id)) on_lost(id);
    }
  }
  std::set<int> ids() const {
    std::set<int> out;
    for (const auto& [id, s] : alive_) out.insert(id);
    return out;
  }
  int count() const { return static_cast<int>(alive_.size()); }

 private:
  transport::ActorStatusReader& reader_;
  RunIdentity identity_;
  std::map<int, transport::ActorStatus> alive_;
};

}  // namespace

int run_learner(const pb::Config& resolved, const LearnerSettings& settings, const std::atomic<bool>& stop) {
  const env::Scenario scenario = env::Scenario::from_config(resolved.env());
  const int obs_size = scenario.obs_size();
  learner::SessionOptions session_options;
  session_options.run_dir = settings.runs_dir + "/" + settings.run;
  session_options.resume = settings.resume;
  session_options.progress = settings.progress_line;
  learner::TrainingSession session(resolved, obs_size, env::kNumActions, session_options);

  const RunIdentity identity{settings.run, config::config_hash(resolved)};
  const FragmentValidator validator(identity, obs_size, env::kNumActions);
  const int num_actors = std::max(1, resolved.actor().num_actors());
  AssemblyRules rules;
  rules.sync = resolved.trainer().mode() == pb::SYNC;
  rules.train_batch_size = session.train_batch_size();
  rules.max_policy_lag = resolved.trainer().max_policy_lag();
  rules.fragments_per_actor = fragments_per_actor(rules.train_batch_size, num_actors, resolved.actor().num_envs(),
                                                  resolved.actor().fragment_length(), scenario.num_uavs);
  BatchAssembler assembler(rules);

  ShutdownWatchdog watchdog;  // outlives the transport objects below
  auto transport = transport::make_transport(settings.transport);
  auto weights_writer = transport->make_weights_writer();
  auto progress_writer = transport->make_progress_writer();
  auto fragments = transport->make_trajectory_reader();
  auto statuses = transport->make_actor_status_reader();
  auto control = transport->make_control_reader();
  ActorRoster roster(*statuses, identity);

  DropCounts drops;
  bool control_stop = false;
  const auto should_stop = [&] {
    transport::Control c;
    while (control->take(c, 0ms)) {
      if (c.run_id == identity.run_id && c.command == transport::ControlCommand::stop) control_stop = true;
    }
    return stop.load() || control_stop;
  };
  const auto publish_progress = [&](transport::LearnerState state, const learner::MetricsRow* row,
                                    const VersionDiff& diff, double wait_share) {
    transport::TrainingProgress p;
    p.run_id = identity.run_id;
    p.config_hash = identity.config_hash;
    p.policy_version = static_cast<std::uint64_t>(session.policy_version());
    p.iteration = static_cast<std::uint64_t>(session.iteration());
    p.timesteps_total = static_cast<std::uint64_t>(session.timesteps_total());
    if (row) {
      p.episode_reward_mean = row->get("episode_reward_mean");
      p.episode_len_mean = row->get("episode_len_mean");
      p.coverage_mean = row->get("full_coverage_rate");
      p.steps_per_s = row->get("steps_per_s");
    }
    p.transport_wait_share = wait_share;
    p.alive_actors = roster.count();
    p.dropped_total = drops.total();
    p.version_diff_min = diff.min;
    p.version_diff_avg = diff.avg;
    p.version_diff_max = diff.max;
    p.state = state;
    progress_writer->write(p);
  };
  publish_progress(transport::LearnerState::starting, nullptr, {}, 0);

  // Sync reproducibility needs every actor of the run in the first batch.
  auto last_log = Clock::now();
  while (!should_stop()) {
    roster.poll([](int) {});
    if (roster.count() >= num_actors) break;
    if (seconds_since(last_log) > 5) {
      std::fprintf(stderr, "swarmrl learner: waiting for actors (%d of %d alive)\n", roster.count(), num_actors);
      last_log = Clock::now();
    }
    std::this_thread::sleep_for(50ms);
  }

  double last_learn_s = 0;
  while (!session.done() && !should_stop()) {
    const auto iteration_start = Clock::now();
    const std::int64_t version = session.policy_version();
    transport::PolicyWeights w;
    w.run_id = identity.run_id;
    w.config_hash = identity.config_hash;
    w.policy_version = static_cast<std::uint64_t>(version);
    w.iteration = static_cast<std::uint64_t>(session.iteration());
    w.params = session.weights();
    w.checksum = weights_checksum(w.params);
    if (!weights_writer->write(w)) {
      std::fprintf(stderr, "swarmrl learner: publishing weights %lld failed; retrying\n",
                   static_cast<long long>(version));
      continue;
    }
    roster.poll([](int) {});
    assembler.begin(version, roster.ids());

    double wait_s = 0;
    transport::TrajectoryFragment message;
    while (!assembler.complete() && !should_stop()) {
      roster.poll([&](int id) {
        std::fprintf(stderr, "swarmrl learner: actor %d lost; completing the batch from the others\n", id);
        assembler.actor_lost(id);
      });
      const auto wait_start = Clock::now();
      const bool got = fragments->take(message, 100ms);
      wait_s += seconds_since(wait_start);
      if (!got) continue;
      const FragmentFault fault = validator.check(message);
      if (fault != FragmentFault::none) {
        drops.count(fault);
        std::fprintf(stderr, "swarmrl learner: dropped a fragment of actor %d: %s\n", message.actor_id,
                     fault_name(fault));
        continue;
      }
      if (!assembler.offer(to_learner(std::move(message)))) ++drops.stale;
    }
    if (!assembler.complete()) break;  // stopped mid-iteration

    VersionDiff diff;
    const auto batch = assembler.take_batch(diff);
    const double iteration_s = std::max(seconds_since(iteration_start), 1e-9);
    learner::MetricsRow extra;
    extra.set("num_fragments", static_cast<double>(batch.size()));
    extra.set("alive_actors", roster.count());
    extra.set("dropped_foreign_run", static_cast<double>(drops.foreign_run));
    extra.set("dropped_config_hash", static_cast<double>(drops.config_hash));
    extra.set("dropped_bad_shape", static_cast<double>(drops.bad_shape));
    extra.set("dropped_non_finite", static_cast<double>(drops.non_finite));
    extra.set("dropped_stale", static_cast<double>(drops.stale));
    extra.set("version_diff_min", diff.min);
    extra.set("version_diff_avg", diff.avg);
    extra.set("version_diff_max", diff.max);
    extra.set("transport_wait_s", wait_s);
    // Share of the iteration's wall time spent waiting for fragments; the row
    // is written before this iteration's training is timed, so the previous
    // iteration's learn time stands in for it (the progress message is exact).
    extra.set("transport_wait_share", wait_s / (iteration_s + last_learn_s));
    const auto row = session.train_iteration(batch, extra, {});
    last_learn_s = row.get("learn_time_s");
    publish_progress(transport::LearnerState::training, &row, diff,
                     wait_s / std::max(seconds_since(iteration_start), 1e-9));
  }
  session.finish();
  watchdog.arm(10s, 0, "learner");  // training is recorded: never hang from here on
  if (session.done()) {
    // Publish the final weights (monitors, late evaluators) and tell the
    // actors of this run to end.
    transport::PolicyWeights w;
    w.run_id = identity.run_id;
    w.config_hash = identity.config_hash;
    w.policy_version = static_cast<std::uint64_t>(session.policy_version());
    w.iteration = static_cast<std::uint64_t>(session.iteration());
    w.params = session.weights();
    w.checksum = weights_checksum(w.params);
    weights_writer->write(w);
    publish_progress(transport::LearnerState::finished, nullptr, {}, 0);
    auto control_writer = transport->make_control_writer();
    transport::Control c;
    c.run_id = identity.run_id;
    c.config_hash = identity.config_hash;
    c.policy_version = w.policy_version;
    c.command = transport::ControlCommand::stop;
    control_writer->write(c);
    // Give TRANSIENT_LOCAL readers a moment to receive the stop.
    control_writer->wait_for_matched(1, 200ms);
    std::this_thread::sleep_for(300ms);
  }
  return 0;
}

}  // namespace swarmrl::process
