#include "runtime/training/learner_process.h"

#include <chrono>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <thread>
#include <utility>

#include "env/scenario.h"
#include "idl/config_io.h"
#include "learner/append_file.h"
#include "learner/training_session.h"
#include "runtime/process/random_id.h"
#include "runtime/process/said_once.h"
#include "runtime/process/shutdown_watchdog.h"
#include "runtime/process/stop_rule.h"
#include "runtime/training/batch_assembler.h"
#include "runtime/training/fragment_codec.h"
#include "runtime/training/step_ledger.h"
#include "runtime/transport/network_wait.h"
#include "runtime/transport/topics.h"

namespace swarmrl::process {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string hex_id(std::uint64_t id) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(id));
  return buf;
}

// Which actors are alive: seen on actor_status, not reported lost since.
// Only a status that could be an actor's counts (its state one of
// ActorState's, its num_envs the config's, a pid), only the process that
// announced an actor can stop it (a `stopping` status with another pid is a
// rogue's or a stale one: `swarmrl flood` sends them), and only actors that
// have delivered a valid fragment to this learner are waited for, except in
// its first batch: a participant announcing actors that never deliver (a
// broken or hostile one) cannot keep a batch from completing
// (docs/design.md, "Error policy").
class ActorRoster {
 public:
  ActorRoster(transport::ActorStatusReader& reader, const RunIdentity& identity, int num_envs)
      : reader_(reader), identity_(identity), num_envs_(num_envs) {}

  // Drains pending statuses and losses; calls on_lost for each lost actor.
  template <class OnLost>
  void poll(OnLost on_lost) {
    transport::ActorStatus s;
    while (reader_.take(s, 0ms)) {
      if (s.run_id != identity_.run_id || s.config_hash != identity_.config_hash) continue;
      if (s.state == transport::ActorState::stopping) {
        const auto it = alive_.find(s.actor_id);
        if (it == alive_.end() || it->second != s.pid) continue;
        alive_.erase(it);
        on_lost(s.actor_id);
        continue;
      }
      if (static_cast<int>(s.state) > static_cast<int>(transport::ActorState::stopping) ||
          s.num_envs != num_envs_ || s.pid <= 0 || s.actor_id < 0) {
        continue;  // not a status an actor of this config sends
      }
      alive_[s.actor_id] = s.pid;
    }
    for (const int id : reader_.take_lost_actors()) {
      if (alive_.erase(id)) on_lost(id);
    }
  }
  // A valid fragment of `id` arrived: it is an actor of the run.
  void delivered(int id) { delivered_.insert(id); }
  bool anyone_delivered() const { return !delivered_.empty(); }
  // The actors a batch waits for: the alive ones that have delivered before
  // (every alive one while none has).
  std::set<int> expected() const {
    std::set<int> out;
    for (const auto& [id, pid] : alive_) {
      if (delivered_.empty() || delivered_.count(id)) out.insert(id);
    }
    return out;
  }
  int count() const { return static_cast<int>(alive_.size()); }

 private:
  transport::ActorStatusReader& reader_;
  RunIdentity identity_;
  int num_envs_;
  std::map<int, std::int32_t> alive_;  // actor id -> the pid that announced it
  std::set<int> delivered_;            // real actors only: at most the run's
};

// One distributed learner: its session, its DDS endpoints, and the stages
// of an iteration, each a method: publish weights, collect (validated
// fragments into a batch), train (the session records and checkpoints),
// publish progress; and the end of the run.
class LearnerLoop {
 public:
  LearnerLoop(const pb::Config& resolved, const LearnerSettings& settings,
              const std::atomic<bool>& stop)
      : scenario_(env::Scenario::from_config(resolved.env())),
        session_(resolved, learner::ModelSpec::from_config(resolved), session_options(settings)),
        identity_{settings.run, config::config_hash(resolved)},
        learner_id_(random_process_id()),  // a resumed run is a new learner to its actors
        validator_(identity_, learner_id_, scenario_.obs_size(), env::kNumActions),
        num_actors_(std::max(1, resolved.actor().num_actors())),
        assembler_(
            assembly_rules(resolved, session_.trainer().params(), num_actors_, scenario_.num_uavs)),
        transport_(
            transport::make_transport_on_network(settings.transport, stop, "swarmrl learner")),
        weights_writer_(transport_->make_weights_writer()),
        progress_writer_(transport_->make_progress_writer()),
        fragments_(transport_->make_trajectory_reader()),
        statuses_(transport_->make_actor_status_reader()),
        control_(transport_->make_control_reader()),
        // Made now, not at the end: with DDS-Security a new writer needs its
        // keys exchanged before readers can decode it, longer than end_run() waits.
        control_writer_(transport_->make_control_writer()),
        other_progress_(transport_->make_progress_reader()),
        roster_(*statuses_, identity_, resolved.actor().num_envs()),
        should_stop_(*control_, identity_.run_id, stop, [id = learner_id_] { return id; }),
        ledger_(StepLedger::resumed(session_.resumed_step_ledger())),
        ledger_path_(session_.run_dir().path() + "/step_ledger.csv") {}

  int run() {
    std::fprintf(stderr, "swarmrl learner: learner id %s\n", hex_id(learner_id_).c_str());
    publish_progress(transport::LearnerState::starting, nullptr, {}, 0);
    wait_for_actors();
    while (!session_.done() && !should_stop_()) {
      const auto iteration_start = Clock::now();
      if (!publish_weights()) {
        std::fprintf(stderr, "swarmrl learner: publishing weights %lld failed; retrying\n",
                     static_cast<long long>(session_.policy_version()));
        continue;
      }
      double wait_s = 0;
      if (!collect_batch(wait_s)) break;  // stopped mid-iteration
      train(iteration_start, wait_s);
    }
    const bool recorded = session_.finish();  // waits a while for a full disk
    watchdog_.arm(10s, 0, "learner");         // training is recorded: never hang from here on
    const bool ledger_written = write_ledger();
    if (session_.done()) end_run();
    return recorded && ledger_written ? 0 : 1;
  }

 private:
  static learner::SessionOptions session_options(const LearnerSettings& settings) {
    learner::SessionOptions o;
    o.run_dir = settings.runs_dir + "/" + settings.run;
    o.resume = settings.resume;
    o.progress = settings.progress_line;
    o.memory_plan.local = false;
    using transport::Endpoint;
    using transport::TopicKind;
    o.memory_plan.learner_fragments_in_flight =
        transport::topic_qos(TopicKind::trajectories, Endpoint::reader, settings.transport)
            .max_samples;
    o.memory_plan.actor_fragments_in_flight =
        transport::topic_qos(TopicKind::trajectories, Endpoint::writer, settings.transport)
            .max_samples;
    return o;
  }
  static AssemblyRules assembly_rules(const pb::Config& resolved, const learner::PpoParams& ppo,
                                      int num_actors, int num_uavs) {
    AssemblyRules rules;
    rules.sync = resolved.trainer().mode() == pb::SYNC;
    rules.train_batch_size = ppo.train_batch_size;
    rules.max_policy_lag = resolved.trainer().max_policy_lag();
    rules.count_env_steps = ppo.count_steps_by == learner::StepCount::kEnvSteps;
    rules.fragments_per_actor =
        fragments_per_actor(ppo.train_batch_size, num_actors, resolved.actor().num_envs(),
                            resolved.actor().fragment_length(), ppo.steps_per_env_step(num_uavs));
    return rules;
  }

  // Sync reproducibility needs every actor of the run in the first batch.
  void wait_for_actors() {
    auto last_log = Clock::now();
    while (!should_stop_()) {
      roster_.poll([](int) {});
      if (roster_.count() >= num_actors_) return;
      if (seconds_since(last_log) > 5) {
        std::fprintf(stderr, "swarmrl learner: waiting for actors (%d of %d alive)\n",
                     roster_.count(), num_actors_);
        last_log = Clock::now();
      }
      // The fragments that come meanwhile are taken too: a reader left full
      // (KEEP_ALL, reliable) can hold up the vendor's delivery of the
      // statuses waited for here (Cyclone DDS under `swarmrl flood`).
      transport::TrajectoryFragment message;
      const auto until = Clock::now() + 50ms;
      while (Clock::now() < until && fragments_->take(message, 10ms)) {
        if (!admit(message)) continue;
        if (early_.size() >= kMaxEarlyFragments) {
          ledger_.stale(static_cast<std::int64_t>(early_.front().size()));
          early_.erase(early_.begin());
          ++drops_.stale;
        }
        early_.push_back(to_learner(std::move(message)));
      }
    }
  }

  // Validates a fragment; one that fails is counted (and said once per
  // sender and fault). True: a valid fragment of one of this run's actors.
  bool admit(const transport::TrajectoryFragment& message) {
    const FragmentFault fault = validator_.check(message);
    const auto steps = static_cast<std::int64_t>(message.actions.size());
    const auto published_before = static_cast<std::int64_t>(message.published_before);
    if (fault == FragmentFault::other_learner) {
      // Valid but for its learner: this run's actor's steps, in the ledger.
      ledger_.other_learner(message.incarnation, message.actor_id, published_before, steps);
      drops_.count(fault);
      say(logged_other_fragments_.say(message.learner_id),
          "swarmrl learner: actor %d samples for learner %s, not this one (%s): a second "
          "learner of run '%s' is on the domain; its actors do not follow this learner\n",
          message.actor_id, hex_id(message.learner_id).c_str(), hex_id(learner_id_).c_str(),
          identity_.run_id.c_str());
      return false;
    }
    if (fault != FragmentFault::none) {
      drops_.count(fault);
      // Said once per actor and fault: a participant flooding the topic
      // must not flood the log (the counts are in progress.csv).
      say(logged_drops_.say({message.actor_id, static_cast<int>(fault)}),
          "swarmrl learner: dropped a fragment of actor %d: %s (more such are counted in "
          "progress.csv's dropped_%s, not printed)\n",
          message.actor_id, fault_name(fault), fault_name(fault));
      return false;
    }
    if (!ledger_.heard(message.incarnation, message.actor_id, published_before, steps)) {
      ++drops_.stale;  // its steps were accounted for already: a duplicate
      return false;
    }
    roster_.delivered(message.actor_id);
    return true;
  }

  // Offers a received fragment to the batch; one it refuses is stale.
  void offer(learner::TrajectoryFragment&& f) {
    const auto steps = static_cast<std::int64_t>(f.size());
    if (assembler_.offer(std::move(f))) return;
    ++drops_.stale;
    ledger_.stale(steps);
  }

  // The ledger's senders, for bench/soak.sh's accounting: what a sender
  // published beyond heard_until never reached a learner. Written when the
  // learner ends: the senders as of the last row, whose counts are
  // progress.csv's (what came after it was never recorded, so it counts as
  // in flight when the learner went away).
  bool write_ledger() const {
    std::string text = "incarnation,actor_id,heard_until\n";
    for (const auto& s : recorded_.senders()) {
      char line[96];
      std::snprintf(line, sizeof line, "%016llx,%d,%lld\n",
                    static_cast<unsigned long long>(s.incarnation()), s.actor_id(),
                    static_cast<long long>(s.heard_until()));
      text += line;
    }
    std::string error;
    if (learner::replace_whole(ledger_path_, text, error)) return true;
    std::fprintf(stderr, "swarmrl learner: %s not written: %s\n", ledger_path_.c_str(),
                 error.c_str());
    return false;
  }

  // The run header every message of this learner carries.
  template <class Message>
  void stamp(Message& m) const {
    m.run_id = identity_.run_id;
    m.config_hash = identity_.config_hash;
    m.policy_version = static_cast<std::uint64_t>(session_.policy_version());
    m.learner_id = learner_id_;
  }

  bool publish_weights() {
    transport::PolicyWeights w;
    stamp(w);
    w.iteration = static_cast<std::uint64_t>(session_.iteration());
    w.params.assign(session_.weights().begin(), session_.weights().end());
    w.checksum = weights_checksum(w.params);
    last_weights_ = Clock::now();
    return weights_writer_->write(w);
  }

  // Takes fragments until the batch of the current version is complete;
  // every fragment is validated first, what fails is dropped and counted.
  // False if the run was stopped, or its time budget ran out, before the
  // batch was complete: a budget holds even when no actor delivers.
  bool collect_batch(double& wait_s) {
    roster_.poll([](int) {});
    const std::int64_t too_old = assembler_.begin(session_.policy_version(), roster_.expected());
    if (too_old > 0) {
      ++drops_.stale;
      ledger_.stale(too_old);
    }
    for (auto& f : early_) offer(std::move(f));
    early_.clear();
    const bool first_batch = !roster_.anyone_delivered();
    const auto batch_start = Clock::now();
    transport::TrajectoryFragment message;
    while (!assembler_.complete() && !should_stop_() && !session_.done()) {
      roster_.poll([&](int id) {
        std::fprintf(stderr,
                     "swarmrl learner: actor %d lost; completing the batch from the others\n", id);
        assembler_.actor_lost(id);
      });
      if (first_batch && seconds_since(batch_start) > kFirstFragmentTimeoutS) {
        give_up_on_silent_actors();
      }
      // Again while it waits: an actor may have missed them (a flood of
      // samples under this learner's id can replace them in its reader).
      if (seconds_since(last_weights_) > kRepublishS) publish_weights();
      const auto wait_start = Clock::now();
      const bool got = fragments_->take(message, 100ms);
      wait_s += seconds_since(wait_start);
      if (!got || !admit(message)) continue;
      offer(to_learner(std::move(message)));
    }
    return assembler_.complete();
  }

  // The first batch waits for every actor announced; one that announced
  // itself and has sent nothing after kFirstFragmentTimeoutS is not waited
  // for (its fragments still count when they come).
  void give_up_on_silent_actors() {
    const std::set<int> expected = assembler_.expected();  // actor_lost() changes it
    for (const int id : expected) {
      if (assembler_.fragments_of(id) > 0) continue;
      assembler_.actor_lost(id);
      say(logged_silent_.say(id),
          "swarmrl learner: actor %d announced itself but sent no fragment in %.0f s; the batch "
          "completes without it\n",
          id, kFirstFragmentTimeoutS);
    }
  }

  // Prints a line of a SaidOnce kind: the first of its key, or once that
  // further ones are only counted.
  template <class... Args>
  static void say(Say verdict, const char* format, Args... args) {
    if (verdict == Say::first) {
      std::fprintf(stderr, format, args...);
    } else if (verdict == Say::last) {
      std::fprintf(stderr,
                   "swarmrl learner: more senders of such samples; they are counted in "
                   "progress.csv, not printed\n");
    }
  }

  void train(Clock::time_point iteration_start, double wait_s) {
    VersionDiff diff;
    const auto batch = assembler_.take_batch(diff);
    for (const auto& f : batch) ledger_.trained(static_cast<std::int64_t>(f.size()));
    const double iteration_s = std::max(seconds_since(iteration_start), 1e-9);
    learner::TransportMetrics t;
    t.num_fragments = static_cast<int>(batch.size());
    t.alive_actors = roster_.count();
    drops_.report(t);
    watch_for_other_learners();
    t.other_learners = static_cast<int>(other_learners_.size());
    t.version_diff_min = diff.min;
    t.version_diff_avg = diff.avg;
    t.version_diff_max = diff.max;
    t.transport_wait_s = wait_s;
    // Share of the iteration's wall time spent waiting for fragments; the row
    // is written before this iteration's training is timed, so the previous
    // iteration's learn time stands in for it (the progress message is exact).
    t.transport_wait_share = wait_s / (iteration_s + last_learn_s_);
    t.steps = ledger_.counts();
    recorded_ = ledger_.to_proto();
    const auto row = session_.train_iteration(batch, t, {}, &recorded_);
    last_learn_s_ = row.training.learn_time_s;
    publish_progress(transport::LearnerState::training, &row.training, diff,
                     wait_s / std::max(seconds_since(iteration_start), 1e-9));
  }

  // Progress samples of this run from another learner id: a second learner.
  // Logged once each; the actors keep following the learner they follow.
  void watch_for_other_learners() {
    transport::TrainingProgress p;
    while (other_progress_->take(p, 0ms)) {
      if (p.run_id != identity_.run_id || p.learner_id == learner_id_) continue;
      if (other_learners_.size() < kMaxOtherLearners) other_learners_.insert(p.learner_id);
      say(logged_other_learners_.say(p.learner_id),
          "swarmrl learner: a second learner of run '%s' (id %s) is on the domain; this learner "
          "(%s) goes on, and its actors keep following it\n",
          identity_.run_id.c_str(), hex_id(p.learner_id).c_str(), hex_id(learner_id_).c_str());
    }
  }

  void publish_progress(transport::LearnerState state, const learner::TrainingMetrics* row,
                        const VersionDiff& diff, double wait_share) {
    transport::TrainingProgress p;
    stamp(p);
    p.iteration = static_cast<std::uint64_t>(session_.iteration());
    p.timesteps_total = static_cast<std::uint64_t>(session_.timesteps_total());
    if (row) {
      p.episode_reward_mean = row->episode_reward_mean;
      p.episode_len_mean = row->episode_len_mean;
      p.full_coverage_rate = row->full_coverage_rate;
      p.crash_rate = row->crash_rate;
      p.cross_bad = row->cross_bad;
      p.cross_good = row->cross_good;
      p.steps_per_s = row->steps_per_s;
    } else {
      p.cross_bad = p.cross_good = std::numeric_limits<double>::quiet_NaN();
    }
    p.transport_wait_share = wait_share;
    p.alive_actors = roster_.count();
    p.dropped_total = drops_.total();
    p.version_diff_min = diff.min;
    p.version_diff_avg = diff.avg;
    p.version_diff_max = diff.max;
    p.state = state;
    progress_writer_->write(p);
  }

  // Publishes the final weights (monitors, late evaluators) and tells the
  // actors of this run to end.
  void end_run() {
    publish_weights();
    publish_progress(transport::LearnerState::finished, nullptr, {}, 0);
    transport::Control c;
    stamp(c);
    c.command = transport::ControlCommand::stop;
    control_writer_->write(c);
    // Give TRANSIENT_LOCAL readers a moment to receive the stop.
    control_writer_->wait_for_matched(1, 200ms);
    std::this_thread::sleep_for(300ms);
  }

  const env::Scenario scenario_;
  learner::TrainingSession session_;
  const RunIdentity identity_;
  const std::uint64_t learner_id_;
  const FragmentValidator validator_;
  const int num_actors_;
  BatchAssembler assembler_;
  ShutdownWatchdog watchdog_;  // outlives the transport objects below
  std::unique_ptr<transport::Transport> transport_;
  std::unique_ptr<transport::Writer<transport::PolicyWeights>> weights_writer_;
  std::unique_ptr<transport::Writer<transport::TrainingProgress>> progress_writer_;
  std::unique_ptr<transport::Reader<transport::TrajectoryFragment>> fragments_;
  std::unique_ptr<transport::ActorStatusReader> statuses_;
  std::unique_ptr<transport::Reader<transport::Control>> control_;
  std::unique_ptr<transport::Writer<transport::Control>> control_writer_;
  std::unique_ptr<transport::Reader<transport::TrainingProgress>> other_progress_;
  ActorRoster roster_;
  StopRule should_stop_;
  DropCounts drops_;
  StepLedger ledger_;
  pb::StepLedger recorded_;  // the ledger as of the last row written
  const std::string ledger_path_;
  // Learner ids of this run heard besides this one (at most kMaxOtherLearners
  // are kept: progress.csv's other_learners says "at least").
  static constexpr std::size_t kMaxOtherLearners = transport::kMaxKeyedLearners;
  static constexpr double kFirstFragmentTimeoutS = 30;
  static constexpr double kRepublishS = 1;
  // Valid fragments taken while waiting for the actors, for the first batch.
  static constexpr std::size_t kMaxEarlyFragments = 64;
  std::vector<learner::TrajectoryFragment> early_;
  Clock::time_point last_weights_{};
  std::set<std::uint64_t> other_learners_;
  SaidOnce<std::uint64_t> logged_other_learners_;
  SaidOnce<std::uint64_t> logged_other_fragments_;
  SaidOnce<std::pair<int, int>> logged_drops_;  // (actor, fault)
  SaidOnce<int> logged_silent_;
  double last_learn_s_ = 0;
};

}  // namespace

int run_learner(const pb::Config& resolved, const LearnerSettings& settings,
                const std::atomic<bool>& stop) {
  return LearnerLoop(resolved, settings, stop).run();
}

}  // namespace swarmrl::process
