#include "runtime/mission/uav_process.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <vector>

#include "actor/checkpoint_policy.h"
#include "env/coverage_env.h"
#include "idl/config_io.h"
#include "learner/checkpoint.h"
#include "runtime/mission/mission_codec.h"
#include "runtime/training/weights_subscription.h"
#include "runtime/transport/network_wait.h"

namespace swarmrl::process {

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// How long a UAV that has flown waits without any mission state before it
// concludes the mission has lost it (its link is cut) or is gone. The mission
// republishes its state at every command deadline while it waits, and loses a
// silent UAV after lost_after_missed deadlines, or once its health's lease
// runs out: the backends' participant lease, 2 x liveliness_lease_s, bounds
// that. One deadline more than the earlier of the two.
std::chrono::milliseconds silence_limit(const pb::Config& config,
                                        const transport::TransportOptions& t) {
  const auto by_deadlines = t.command_deadline * (config.mission().lost_after_missed() + 1);
  const auto by_lease = std::chrono::duration_cast<std::chrono::milliseconds>(
                            std::chrono::duration<double>(2 * t.liveliness_lease_s)) +
                        t.command_deadline;
  return std::min(by_deadlines, by_lease);
}

// The UAV's copy of the policy: its checkpoint, or an untrained model of the
// followed run's config until the run's weights arrive.
actor::CheckpointPolicy make_policy(const pb::Config& config, const UavSettings& settings,
                                    const env::Scenario& scenario) {
  const std::uint64_t seed =
      env::derive_seed(settings.seed, static_cast<std::uint64_t>(settings.uav_id));
  if (settings.follow_run.empty())
    return actor::CheckpointPolicy(settings.checkpoint, scenario, settings.deterministic, seed);
  const pb::Config run = settings.run_config.value_or(config);
  const int run_obs = env::Scenario::from_config(run.env()).obs_size();
  if (run_obs != scenario.obs_size()) {
    throw std::invalid_argument("--follow " + settings.follow_run +
                                ": the run's config (--run-config, else --config) "
                                "has observations of size " +
                                std::to_string(run_obs) + ", this mission's are " +
                                std::to_string(scenario.obs_size()) +
                                "; expected a run of this mission's field and swarm");
  }
  return actor::CheckpointPolicy(learner::untrained_checkpoint(run, 1), scenario,
                                 settings.deterministic, seed);
}

class Uav {
 public:
  Uav(const pb::Config& config, const UavSettings& settings, const std::atomic<bool>& stop)
      : settings_(settings),
        scenario_(env::Scenario::from_config(config.env())),
        env_(scenario_),
        policy_(make_policy(config, settings, scenario_)),
        obs_(static_cast<std::size_t>(scenario_.num_uavs) * scenario_.obs_size(), 0.0f),
        config_hash_(config::config_hash(config)),
        silence_limit_(silence_limit(config, settings.transport)),
        transport_(transport::make_transport_on_network(
            settings.transport, stop, ("swarmrl uav " + std::to_string(settings.uav_id)).c_str())),
        states_(transport_->make_mission_state_reader()),
        // Its own partition: the only one DDS-Security lets uav-I write to.
        commands_(transport_->make_uav_command_writer(
            transport::uav_partition(settings.mission, settings.uav_id))),
        health_writer_(transport_->make_uav_health_writer(
            transport::uav_partition(settings.mission, settings.uav_id))) {
    if (settings.uav_id < 0 || settings.uav_id >= scenario_.num_uavs) {
      throw std::invalid_argument("--id " + std::to_string(settings.uav_id) +
                                  ": this mission has UAVs 0.." +
                                  std::to_string(scenario_.num_uavs - 1));
    }
    health_.uav_id = command_.uav_id = settings.uav_id;
    health_.run_id = command_.run_id = settings.mission;
    health_.config_hash = command_.config_hash = config_hash_;
    health_.policy_version = command_.policy_version =
        static_cast<std::uint64_t>(policy_.checkpoint().policy_version());
    health_.pid = static_cast<std::int32_t>(::getpid());
    if (!settings.follow_run.empty()) {
      const pb::Config run = settings.run_config.value_or(config);
      weights_ = std::make_unique<WeightsSubscription>(
          *transport_, RunIdentity{settings.follow_run, config::config_hash(run)},
          policy_.num_params(), "swarmrl uav " + std::to_string(settings.uav_id));
    }
  }

  int run(const std::atomic<bool>& stop) {
    if (weights_ && !wait_for_weights(stop)) return 130;
    send_health(transport::UavState::starting, -1);
    transport::MissionState state;
    bool heard = false;  // armed by the first state: before it the mission may wait for joins
    auto last_state = Clock::now();
    while (!stop.load()) {
      if (weights_) adopt_newer_weights(weights_->poll(0ms));
      if (!states_->take(state, 100ms)) {
        if (heard && Clock::now() - last_state > silence_limit_) {
          std::fprintf(stderr,
                       "swarmrl uav %d: no mission state for %.1f s (by then the mission loses a "
                       "silent UAV): the mission has lost this UAV or is gone; stopping\n",
                       settings_.uav_id, std::chrono::duration<double>(silence_limit_).count());
          send_health(transport::UavState::stopping, health_.condition);
          return 1;
        }
        // Health is VOLATILE: until the mission answers, say it again, so a
        // mission whose reader matched after the first sample still sees us.
        if (health_.state == transport::UavState::starting) {
          sent_health_ = false;
          send_health(transport::UavState::starting, health_.condition);
        }
        continue;
      }
      if (state.run_id != settings_.mission || state.config_hash != config_hash_) {
        ++dropped_;
        continue;
      }
      heard = true;
      last_state = Clock::now();
      if (lost_by_mission(state)) {
        std::fprintf(stderr,
                     "swarmrl uav %d: mission '%s' has lost UAV %d earlier (it stays failed until "
                     "the mission ends): a UAV cannot rejoin a mission that lost it; stopping\n",
                     settings_.uav_id, settings_.mission.c_str(), settings_.uav_id);
        say_goodbye();
        return 1;
      }
      if (state.phase == transport::MissionPhase::finished) {
        send_health(transport::UavState::stopping, health_.condition);
        return 0;
      }
      if (state.phase == transport::MissionPhase::flying) answer(state);
    }
    send_health(transport::UavState::stopping, health_.condition);
    return 130;
  }

 private:
  // A following UAV joins the mission once it has a policy to fly.
  bool wait_for_weights(const std::atomic<bool>& stop) {
    const auto start = Clock::now();
    bool said = false;
    while (!stop.load()) {
      if (auto w = weights_->poll(100ms)) {
        adopt_newer_weights(std::move(w));
        return true;
      }
      if (!said && Clock::now() - start > 3s) {
        std::fprintf(stderr, "swarmrl uav %d: waiting for the weights of training run '%s'\n",
                     settings_.uav_id, settings_.follow_run.c_str());
        said = true;
      }
    }
    return false;
  }

  void adopt_newer_weights(std::optional<transport::PolicyWeights> w) {
    if (!w) return;
    policy_.set_weights(w->params, static_cast<std::int64_t>(w->policy_version));
    health_.policy_version = command_.policy_version = w->policy_version;
    sent_health_ = false;  // the new version goes out with the next health
    if (Clock::now() - last_weights_line_ > 5s) {
      std::fprintf(stderr, "swarmrl uav %d: flying policy version %llu of training run '%s'\n",
                   settings_.uav_id, static_cast<unsigned long long>(w->policy_version),
                   settings_.follow_run.c_str());
      last_weights_line_ = Clock::now();
    }
  }

  // The state can reach a new UAV before the mission's health reader has
  // matched it (health is VOLATILE): so that the mission hears who it
  // refused, the last health waits for that reader, and the process lingers
  // a moment for the reliable sample to be acknowledged before it ends.
  void say_goodbye() {
    health_writer_->wait_for_matched(1, 2s);
    sent_health_ = false;
    send_health(transport::UavState::stopping, health_.condition);
    std::this_thread::sleep_for(200ms);
  }

  bool lost_by_mission(const transport::MissionState& state) const {
    const auto i = static_cast<std::size_t>(settings_.uav_id);
    return i < state.lost.size() && state.lost[i] != 0;
  }

  void answer(const transport::MissionState& state) {
    const int i = settings_.uav_id;
    get_field(state, field_);
    try {
      env_.restore_field(field_);
    } catch (const std::invalid_argument& e) {
      if (dropped_++ == 0)
        std::fprintf(stderr, "swarmrl uav %d: dropped a mission state: %s\n", i, e.what());
      return;
    }
    send_health(transport::UavState::flying, env_.condition_hundredths(i));
    if (!env_.active(i)) return;
    const bool repeat = command_.mission_id == state.mission_id &&
                        command_.episode == state.episode && command_.step == state.step + 1;
    if (!repeat) {
      // Only row i is filled: the others are not this UAV's to see.
      env_.write_observation(i, obs_.data() + static_cast<std::size_t>(i) * scenario_.obs_size());
      command_.action = policy_.act_one(obs_.data(), scenario_.num_uavs, i);
      command_.mission_id = state.mission_id;
      command_.episode = state.episode;
      command_.step = state.step + 1;
    }
    // A republished state (the mission did not get our command in time) gets
    // the same command again.
    if (!commands_->write(command_))
      std::fprintf(stderr, "swarmrl uav %d: sending a command failed\n", i);
  }

  void send_health(transport::UavState state, std::int32_t condition) {
    if (state == health_.state && condition == health_.condition && sent_health_) return;
    health_.state = state;
    health_.condition = condition;
    sent_health_ = health_writer_->write(health_);
  }

  const UavSettings& settings_;
  env::Scenario scenario_;
  env::CoverageEnv env_;
  actor::CheckpointPolicy policy_;
  std::vector<float> obs_;
  std::uint64_t config_hash_;
  std::chrono::milliseconds silence_limit_;
  env::FieldState field_;
  transport::UavCommand command_;
  transport::UavHealth health_;
  bool sent_health_ = false;
  std::uint64_t dropped_ = 0;
  std::unique_ptr<transport::Transport> transport_;
  std::unique_ptr<transport::Reader<transport::MissionState>> states_;
  std::unique_ptr<transport::Writer<transport::UavCommand>> commands_;
  std::unique_ptr<transport::Writer<transport::UavHealth>> health_writer_;
  std::unique_ptr<WeightsSubscription> weights_;  // following a training run
  Clock::time_point last_weights_line_{};
};

}  // namespace

int run_uav(const pb::Config& config, const UavSettings& settings, const std::atomic<bool>& stop) {
  Uav uav(config, settings, stop);
  return uav.run(stop);
}

}  // namespace swarmrl::process
