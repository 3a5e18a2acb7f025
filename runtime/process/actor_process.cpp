#include "runtime/process/actor_process.h"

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
#include "runtime/process/batch_assembler.h"
#include "runtime/process/fragment_codec.h"
#include "runtime/process/learner_follower.h"
#include "runtime/process/shutdown_watchdog.h"
#include "runtime/process/stop_rule.h"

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
  if (settings.actor_id < 0) {
    throw std::invalid_argument("--actor-id " + std::to_string(settings.actor_id) +
                                ": expected >= 0");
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

  const RunIdentity identity{settings.run, config::config_hash(resolved)};
  const bool sync = resolved.trainer().mode() == pb::SYNC;
  // The learner's quota uses the configured num_envs of every actor.
  const int quota = fragments_per_actor(
      ppo.train_batch_size, std::max(1, resolved.actor().num_actors()), resolved.actor().num_envs(),
      rollout.fragment_length, ppo.steps_per_env_step(scenario.num_uavs));

  ShutdownWatchdog watchdog;  // outlives the transport objects below
  auto transport = transport::make_transport(settings.transport);
  auto weights = transport->make_weights_reader();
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
  std::uint64_t latest_seen = 0;
  // A learner is gone once its participant's lease (twice the liveliness lease) has run out.
  LearnerFollower follower(
      identity, num_params,
      std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(2.0 * settings.transport.liveliness_lease_s)));
  std::uint64_t logged_other_learner = 0;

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
  // The newest valid weights sample, if one arrived within `timeout`.
  const auto poll_weights =
      [&](std::chrono::milliseconds timeout) -> std::optional<transport::PolicyWeights> {
    std::optional<transport::PolicyWeights> newest;
    transport::PolicyWeights w;
    auto wait = timeout;
    while (weights->take(w, wait)) {
      wait = 0ms;
      const std::uint64_t sender = w.learner_id;
      const std::uint64_t was_following = follower.followed();
      const WeightsVerdict verdict = follower.offer(w, weights->matched(), Clock::now());
      if (verdict == WeightsVerdict::use) {
        if (was_following != 0 && was_following != sender) {
          std::fprintf(stderr,
                       "swarmrl actor %d: learner %016llx is gone; following learner %016llx\n",
                       settings.actor_id, static_cast<unsigned long long>(was_following),
                       static_cast<unsigned long long>(sender));
        }
        latest_seen = std::max(latest_seen, w.policy_version);
        newest = std::move(w);
      } else if (verdict == WeightsVerdict::other_learner) {
        if (sender != logged_other_learner) {
          std::fprintf(
              stderr,
              "swarmrl actor %d: a second learner of run '%s' (id %016llx) publishes weights; "
              "following learner %016llx, which is still alive\n",
              settings.actor_id, identity.run_id.c_str(), static_cast<unsigned long long>(sender),
              static_cast<unsigned long long>(follower.followed()));
          logged_other_learner = sender;
        }
      } else {
        std::fprintf(stderr,
                     "swarmrl actor %d: dropped weights (run '%s', %zu params, version %llu: %s)\n",
                     settings.actor_id, w.run_id.c_str(), w.params.size(),
                     static_cast<unsigned long long>(w.policy_version), verdict_name(verdict));
      }
    }
    if (!newest) {
      const std::uint64_t was_following = follower.followed();
      newest = follower.take_over(weights->matched(), Clock::now());
      if (newest) {
        std::fprintf(stderr,
                     "swarmrl actor %d: learner %016llx is gone; following learner %016llx\n",
                     settings.actor_id, static_cast<unsigned long long>(was_following),
                     static_cast<unsigned long long>(newest->learner_id));
        latest_seen = std::max(latest_seen, newest->policy_version);
      }
    }
    return newest;
  };

  publish_status(true);
  learner::TrajectoryFragment fragment;
  bool have_weights = false;
  int remaining = 0;  // sync: fragments left in the current work order
  while (!should_stop()) {
    publish_status(false);
    auto fresh = poll_weights(have_weights && (!sync || remaining > 0) ? 0ms : 100ms);
    if (fresh) {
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
    auto message = to_message(fragment, identity);
    message.learner_id = follower.followed();
    // Retry a blocked write (back-pressure, learner restarting) until it goes
    // through, newer weights start a new order (sync), or we are told to stop.
    bool sent = false;
    while (!sent && !should_stop()) {
      sent = fragments->write(message);
      if (sent) break;
      publish_status(false);
      if (sync) {
        auto newer = poll_weights(0ms);
        if (newer) {
          worker.set_weights(newer->params, static_cast<std::int64_t>(newer->policy_version));
          remaining = quota + 1;  // this fragment is abandoned below
          break;
        }
      }
    }
    if (remaining > 0) --remaining;
  }
  watchdog.arm(10s, 0, "actor");  // never hang while leaving
  status.state = transport::ActorState::stopping;
  publish_status(true);
  if (follower.dropped() || follower.other_learner()) {
    std::fprintf(stderr,
                 "swarmrl actor %d: dropped %llu invalid weights samples, ignored %llu of a second "
                 "learner\n",
                 settings.actor_id, static_cast<unsigned long long>(follower.dropped()),
                 static_cast<unsigned long long>(follower.other_learner()));
  }
  return 0;
}

}  // namespace swarmrl::process
