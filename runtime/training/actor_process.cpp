#include "runtime/training/actor_process.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "actor/rollout_worker.h"
#include "env/scenario.h"
#include "idl/config_io.h"
#include "learner/actor_critic.h"
#include "learner/trainer.h"
#include "runtime/process/random_id.h"
#include "runtime/process/shutdown_watchdog.h"
#include "runtime/process/stop_rule.h"
#include "runtime/training/actor_step_file.h"
#include "runtime/training/batch_assembler.h"
#include "runtime/training/fragment_codec.h"
#include "runtime/training/learner_follower.h"
#include "runtime/training/weights_subscription.h"
#include "runtime/transport/admission.h"
#include "runtime/transport/network_wait.h"
#include "runtime/transport/topics.h"

namespace swarmrl::process {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof(buf) - 1) != 0) return "?";
  return buf;
}

}  // namespace

int run_actor(const pb::Config& resolved, const ActorSettings& settings,
              const std::atomic<bool>& stop) {
  // Readers keep this many actor ids apart and admit no other
  // (runtime/transport/admission.h).
  if (!transport::member_id(settings.actor_id)) {
    throw std::invalid_argument("--actor-id " + std::to_string(settings.actor_id) +
                                ": expected 0 to " +
                                std::to_string(transport::kMaxKeyedMembers - 1));
  }
  const env::Scenario scenario = env::Scenario::from_config(resolved.env());
  const auto spec = learner::ModelSpec::from_config(resolved);
  const std::int64_t num_params = learner::ActorCritic(spec).num_params();
  actor::RolloutConfig rollout;
  rollout.num_envs = settings.num_envs > 0 ? settings.num_envs : resolved.actor().num_envs();
  rollout.fragment_length = resolved.actor().fragment_length();
  rollout.seed = resolved.trainer().seed();
  rollout.actor_id = settings.actor_id;
  const learner::PpoParams ppo = learner::PpoParams::from_config(resolved.ppo());
  rollout.max_steps_terminal = ppo.max_steps_terminal;
  actor::RolloutWorker worker(scenario, spec, rollout);
  // This process's id on its fragments: the learner's step ledger counts
  // each (re)start of an actor apart.
  const std::uint64_t incarnation = random_process_id();
  ActorStepFile step_file(settings.step_counts_dir, settings.actor_id, incarnation);
  ActorStepCounts steps;

  const RunIdentity identity{settings.run, config::config_hash(resolved)};
  const bool sync = resolved.trainer().mode() == pb::SYNC;
  // The learner's quota uses the configured num_envs of every actor.
  const int quota = fragments_per_actor(
      ppo.train_batch_size, std::max(1, resolved.actor().num_actors()), resolved.actor().num_envs(),
      rollout.fragment_length, ppo.steps_per_env_step(scenario.num_uavs));

  ShutdownWatchdog watchdog;  // outlives the transport objects below
  auto transport = transport::make_transport_on_network(
      settings.transport, stop, ("swarmrl actor " + std::to_string(settings.actor_id)).c_str());
  auto control = transport->make_control_reader();
  auto status_writer = transport->make_actor_status_writer();
  auto fragments = transport->make_trajectory_writer();

  transport::ActorStatus status;
  status.actor_id = settings.actor_id;
  status.run_id = identity.run_id;
  status.config_hash = identity.config_hash;
  status.num_envs = rollout.num_envs;
  status.pid = static_cast<std::int32_t>(::getpid());
  status.hostname = host_name();
  status.state = transport::ActorState::waiting_for_weights;
  auto last_status = Clock::now() - 10s;
  auto rate_start = Clock::now();
  std::uint64_t rate_steps = 0;
  WeightsSubscription weights(*transport, identity, num_params,
                              "swarmrl actor " + std::to_string(settings.actor_id));
  const LearnerFollower& follower = weights.follower();

  const auto publish_status = [&](bool force) {
    if (!force && Clock::now() - last_status < 1s) return;
    const double dt = std::chrono::duration<double>(Clock::now() - rate_start).count();
    if (dt > 0.5) {
      status.steps_per_s = static_cast<double>(status.steps_total - rate_steps) / dt;
      rate_steps = status.steps_total;
      rate_start = Clock::now();
    }
    status.policy_version =
        static_cast<std::uint64_t>(std::max<std::int64_t>(0, worker.policy_version()));
    const std::uint64_t latest_seen = weights.latest_seen();
    status.policy_lag =
        static_cast<std::int32_t>(latest_seen - std::min(latest_seen, status.policy_version));
    status.learner_id = follower.followed();
    status.dropped_weights = follower.dropped();
    status.other_learner_weights = follower.other_learner();
    status_writer->write(status);
    last_status = Clock::now();
  };
  StopRule should_stop(*control, identity.run_id, stop,
                       [&follower] { return follower.followed(); });

  publish_status(true);
  learner::TrajectoryFragment fragment;
  bool have_weights = false;
  int remaining = 0;  // sync: fragments left in the current work order
  // The learner republishes its weights while it waits for a batch (a flood
  // may have replaced them before this actor took them): the same learner's
  // same version again is no new work order.
  std::uint64_t acting_for = 0;
  const auto is_new = [&](const std::optional<transport::PolicyWeights>& w) {
    return w && !(have_weights && w->learner_id == acting_for &&
                  static_cast<std::int64_t>(w->policy_version) == worker.policy_version());
  };
  while (!should_stop()) {
    publish_status(false);
    auto fresh = weights.poll(have_weights && (!sync || remaining > 0) ? 0ms : 100ms);
    if (is_new(fresh)) {
      acting_for = fresh->learner_id;
      worker.set_weights(fresh->params, static_cast<std::int64_t>(fresh->policy_version));
      have_weights = true;
      remaining = quota;
      status.state = transport::ActorState::running;
      publish_status(true);
    }
    if (!have_weights || (sync && remaining == 0)) continue;
    if (fragments->matched() == 0) {  // learner gone: wait, keep nothing
      std::this_thread::sleep_for(50ms);
      continue;
    }
    worker.sample(fragment);
    status.steps_total += static_cast<std::uint64_t>(fragment.env_steps);
    const auto fragment_steps = static_cast<std::int64_t>(fragment.size());
    steps.sampled += fragment_steps;
    // Before the write: killed after it, the file still covers what the
    // learner may have heard (sampled - published - abandoned is in flight).
    step_file.write(steps);
    auto message = to_message(fragment, identity);
    message.learner_id = follower.followed();
    message.incarnation = incarnation;
    message.published_before = static_cast<std::uint64_t>(steps.published);
    // Retry a blocked write (back-pressure, learner restarting) until it goes
    // through, newer weights start a new order (sync), or we are told to stop.
    bool sent = false;
    while (!sent && !should_stop()) {
      sent = fragments->write(message);
      if (sent) break;
      publish_status(false);
      if (sync) {
        auto newer = weights.poll(0ms);
        if (is_new(newer)) {
          acting_for = newer->learner_id;
          worker.set_weights(newer->params, static_cast<std::int64_t>(newer->policy_version));
          remaining = quota + 1;  // this fragment is abandoned below
          break;
        }
      }
    }
    (sent ? steps.published : steps.abandoned) += fragment_steps;
    step_file.write(steps);
    if (remaining > 0) --remaining;
  }
  watchdog.arm(10s, 0, "actor");  // never hang while leaving
  status.state = transport::ActorState::stopping;
  publish_status(true);
  weights.report_drops();
  return 0;
}

}  // namespace swarmrl::process
