#include "runtime/mission/mission_process.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <type_traits>

#include "env/coverage_env.h"
#include "idl/config_io.h"
#include "runtime/mission/mission_codec.h"
#include "runtime/process/random_id.h"
#include "runtime/transport/network_wait.h"

namespace swarmrl::process {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

class Mission {
 public:
  Mission(const pb::Config& config, const MissionSettings& settings, const std::atomic<bool>& stop)
      : settings_(settings),
        stop_(stop),
        scenario_(env::Scenario::from_config(config.env())),
        env_(scenario_),
        obs_(static_cast<std::size_t>(scenario_.num_uavs) * scenario_.obs_size()),
        actions_(scenario_.num_uavs, -1),
        answered_(scenario_.num_uavs, 0),
        misses_(scenario_.num_uavs, 0),
        lost_(scenario_.num_uavs, 0),
        stopped_(scenario_.num_uavs, 0),
        joined_pid_(scenario_.num_uavs, 0),
        refused_pid_(scenario_.num_uavs, 0),
        lost_after_(config.mission().lost_after_missed()),
        join_timeout_(std::chrono::duration<double>(config.mission().join_timeout_s())),
        transport_(
            transport::make_transport_on_network(settings.transport, stop, "swarmrl mission")),
        state_writer_(transport_->make_mission_state_writer()) {
    // One reader per UAV, in that UAV's own partition: with DDS-Security only
    // uav-I may write there, so what reader I takes comes from UAV I.
    for (int i = 0; i < scenario_.num_uavs; ++i) {
      const std::string partition = transport::uav_partition(settings.mission, i);
      commands_.push_back(transport_->make_uav_command_reader(partition));
      health_.push_back(transport_->make_uav_health_reader(partition));
    }
    context_.run_id = settings.mission;
    context_.config_hash = config::config_hash(config);
    context_.mission_id = random_process_id();
    context_.num_uavs = scenario_.num_uavs;
    state_.run_id = context_.run_id;
    state_.config_hash = context_.config_hash;
    state_.mission_id = context_.mission_id;
    // No allocation per step: room for every step of every episode.
    if (settings.record_step_latency) {
      report_.step_latency_s.reserve(static_cast<std::size_t>(settings.episodes) *
                                     static_cast<std::size_t>(scenario_.max_steps));
    }
  }

  MissionReport run() {
    if (!wait_for_uavs()) {
      report_.exit_code = stop_.load() ? 130 : 1;
      finish();
      return report_;
    }
    report_.joined_at = std::chrono::steady_clock::now();
    for (int k = 0; k < settings_.episodes && !stop_.load(); ++k) fly_episode(k);
    if (stop_.load()) report_.exit_code = 130;
    finish();
    return report_;
  }

 private:
  // Every UAV has said it is there (health), reads the state and writes
  // commands: the first state and commands are not published into the void.
  bool wait_for_uavs() {
    const int n = scenario_.num_uavs;
    const auto deadline = Clock::now() + join_timeout_;
    std::vector<std::uint8_t> seen(n, 0);
    int joined = 0;
    while (joined < n || state_writer_->matched() < n || !every_command_reader_matched()) {
      if (stop_.load()) return false;
      if (Clock::now() >= deadline) {
        std::string missing;
        for (int i = 0; i < n; ++i) {
          if (!seen[i]) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
        }
        std::fprintf(stderr,
                     "swarmrl mission: UAV(s) %s of mission '%s' did not join within %.0f s "
                     "(start them with `swarmrl uav --mission %s --id I`, or use --launch)\n",
                     missing.empty() ? "(their readers or writers)" : missing.c_str(),
                     settings_.mission.c_str(), join_timeout_.count(), settings_.mission.c_str());
        return false;
      }
      // Losses wait for the flight: a UAV gone before step 1 is lost there.
      drain_health([&](int i, const transport::UavHealth& health) {
        if (!seen[i]) ++joined;
        seen[i] = 1;
        joined_pid_[i] = health.pid;
      });
      std::this_thread::sleep_for(20ms);
    }
    return true;
  }

  bool every_command_reader_matched() const {
    for (const auto& reader : commands_) {
      if (reader->matched() < 1) return false;
    }
    return true;
  }

  // Health from UAV i's partition that speaks for UAV i of this mission.
  bool valid_health(int i, const transport::UavHealth& h) const {
    return h.run_id == context_.run_id && h.config_hash == context_.config_hash && h.uav_id == i;
  }

  // Every valid health sample that arrived, as on_health(i, health); with
  // on_lost, then every UAV i whose health lost liveliness, as on_lost(i).
  template <class OnHealth, class OnLost = std::nullptr_t>
  void drain_health(OnHealth&& on_health, OnLost&& on_lost = nullptr) {
    for (int i = 0; i < scenario_.num_uavs; ++i) {
      while (health_[i]->take(health_sample_, 0ms)) {
        if (valid_health(i, health_sample_)) on_health(i, health_sample_);
      }
      if constexpr (!std::is_same_v<std::decay_t<OnLost>, std::nullptr_t>) {
        for (const int id : health_[i]->take_lost()) {
          if (id == i) on_lost(i);
        }
      }
    }
  }

  void fly_episode(int k) {
    env_.reset(env::rollout_seed(settings_.seed, k), obs_.data());
    context_.episode = k;
    // A UAV lost earlier stays lost: inactive from the start of step 1.
    for (int i = 0; i < scenario_.num_uavs; ++i) {
      misses_[i] = 0;
      if (lost_[i]) env_.fail_externally(i);
    }
    for (auto* sink : settings_.sinks) sink->on_begin(env_, k, obs_.data());
    while (!env_.done()) {
      if (stop_.load()) return;
      const int step = env_.steps() + 1;
      if (settings_.before_step) settings_.before_step(k, step);
      context_.step = step;
      collect_commands();
      if (stop_.load()) return;  // stopped while waiting: the step's commands are not all in
      const env::StepResult result = env_.step(actions_.data(), obs_.data(), nullptr);
      for (auto* sink : settings_.sinks) sink->on_step(env_, result, obs_.data());
    }
    for (auto* sink : settings_.sinks) sink->on_end(env_, k);
    publish(k + 1 < settings_.episodes ? transport::MissionPhase::episode_over
                                       : transport::MissionPhase::finished);
  }

  bool waiting_on(int i) const {
    return env_.active(i) && !env_.external_failure_pending(i) && !answered_[i];
  }

  // Until every active UAV answered step context_.step or was lost: the
  // state goes out again at every deadline, each silent UAV counts a miss.
  void collect_commands() {
    const int n = scenario_.num_uavs;
    std::fill(answered_.begin(), answered_.end(), 0);
    std::fill(actions_.begin(), actions_.end(), -1);
    const std::size_t lost_before = report_.lost.size();
    const auto published = Clock::now();
    publish(transport::MissionPhase::flying);
    auto deadline = published + settings_.transport.command_deadline;
    bool in_time = true;  // no deadline passed for this step
    while (!stop_.load()) {
      int waiting = 0;
      for (int i = 0; i < n; ++i) waiting += waiting_on(i);
      if (waiting == 0) {
        if (settings_.record_step_latency && in_time && report_.lost.size() == lost_before) {
          report_.step_latency_s.push_back(
              std::chrono::duration<double>(Clock::now() - published).count());
        }
        break;
      }
      take_commands();
      drain_health(
          [this](int i, const transport::UavHealth& health) {
            if (lost_[i]) {
              refuse_returning(health);
            } else if (health.state == transport::UavState::stopping) {
              lose(i, "stopped");
            }
          },
          [this](int i) { lose(i, "its health lost liveliness (process or link gone)"); });
      if (Clock::now() < deadline) continue;
      in_time = false;
      for (int i = 0; i < n; ++i) {
        if (!waiting_on(i)) continue;
        ++report_.missed;
        if (++misses_[i] >= lost_after_) {
          lose(i, ("missed " + std::to_string(misses_[i]) + " command deadlines").c_str());
        }
      }
      publish(transport::MissionPhase::flying);
      deadline = Clock::now() + settings_.transport.command_deadline;
    }
  }

  // What has come from every UAV (judged and counted even from one not
  // waited on); when nothing has, waits (a few ms) on the first UAV still
  // waited on: the step needs every one anyway.
  void take_commands() {
    int first_waiting = -1;
    bool took = false;
    for (int i = 0; i < scenario_.num_uavs; ++i) {
      if (first_waiting < 0 && waiting_on(i)) first_waiting = i;
      while (commands_[i]->take(command_sample_, 0ms)) {
        accept(i, command_sample_);
        took = true;
      }
    }
    if (!took && first_waiting >= 0 && commands_[first_waiting]->take(command_sample_, 5ms))
      accept(first_waiting, command_sample_);
  }

  // A command taken from UAV `from`'s partition.
  void accept(int from, const transport::UavCommand& command) {
    const CommandVerdict verdict = judge_command(command, context_, from);
    if (verdict != CommandVerdict::accepted) {
      // A step of this episode that has passed: a repeated answer to a
      // republished state, or one too late; counted apart from the faults.
      const bool late = verdict == CommandVerdict::stale && command.episode == context_.episode &&
                        command.step < context_.step;
      ++(late ? report_.late : report_.dropped);
      return;
    }
    const int i = from;  // == command.uav_id (other_uav otherwise)
    if (!env_.active(i) || env_.external_failure_pending(i) || answered_[i]) return;
    actions_[i] = command.action;
    answered_[i] = 1;
    misses_[i] = 0;
  }

  void lose(int i, const char* why) {
    if (lost_[i]) return;
    lost_[i] = 1;
    report_.lost.push_back(i);
    std::fprintf(stderr, "swarmrl mission: UAV %d lost in episode %d before step %d: %s\n", i,
                 context_.episode, context_.step, why);
    if (env_.active(i) && !env_.done() && !env_.external_failure_pending(i))
      env_.fail_externally(i);
  }

  // A UAV process speaking for a lost id (restarted, or its link back): it
  // stays failed; the state it reads tells it so, and it stops.
  void refuse_returning(const transport::UavHealth& health) {
    const int i = health.uav_id;
    if (refused_pid_[i] == health.pid) return;
    // The lost process itself saying goodbye is not a return.
    if (health.pid == joined_pid_[i] && health.state == transport::UavState::stopping) return;
    refused_pid_[i] = health.pid;
    ++report_.refused;
    std::fprintf(stderr,
                 "swarmrl mission: UAV %d (pid %d) is back after being lost: refused, it stays "
                 "failed for the rest of this mission\n",
                 i, health.pid);
  }

  void publish(transport::MissionPhase phase) {
    env_.field_state(field_);
    put_field(field_, scenario_.width, scenario_.height, state_);
    state_.lost = lost_;  // same size every time: no allocation after the first
    state_.episode = context_.episode;
    state_.seq = ++seq_;
    state_.phase = phase;
    if (!state_writer_->write(state_)) {
      std::fprintf(stderr, "swarmrl mission: publishing the state of step %d failed\n",
                   context_.step);
    }
  }

  // Tells the UAVs the mission is over and waits (briefly) until each has
  // stopped or is gone, so that the last state is not lost with the writer.
  void finish() {
    const int n = scenario_.num_uavs;
    const auto deadline = Clock::now() + 3s;
    auto republish = Clock::now();
    publish(transport::MissionPhase::finished);
    while (Clock::now() < deadline) {
      drain_health(
          [this](int i, const transport::UavHealth& health) {
            if (health.state == transport::UavState::stopping) stopped_[i] = 1;
          },
          [this](int i) { stopped_[i] = 1; });
      std::this_thread::sleep_for(20ms);
      int open = 0;
      for (int i = 0; i < n; ++i) open += !stopped_[i] && !lost_[i];
      if (open == 0 || state_writer_->matched() == 0) break;
      if (Clock::now() - republish > 200ms) {
        publish(transport::MissionPhase::finished);
        republish = Clock::now();
      }
    }
  }

  const MissionSettings& settings_;
  const std::atomic<bool>& stop_;
  env::Scenario scenario_;
  env::CoverageEnv env_;
  std::vector<float> obs_;
  std::vector<std::int32_t> actions_;
  std::vector<std::uint8_t> answered_;
  std::vector<int> misses_;
  std::vector<std::uint8_t> lost_, stopped_;
  std::vector<std::int32_t> joined_pid_;   // the process each UAV id joined with
  std::vector<std::int32_t> refused_pid_;  // the last pid refused per UAV id
  int lost_after_;
  std::chrono::duration<double> join_timeout_;
  CommandContext context_;
  env::FieldState field_;
  transport::MissionState state_;
  // Reused for every sample taken: no allocation per step.
  transport::UavCommand command_sample_;
  transport::UavHealth health_sample_;
  std::uint64_t seq_ = 0;
  MissionReport report_;
  // Entities after the transport: destroyed before it.
  std::unique_ptr<transport::Transport> transport_;
  std::unique_ptr<transport::Writer<transport::MissionState>> state_writer_;
  std::vector<std::unique_ptr<transport::Reader<transport::UavCommand>>> commands_;  // per UAV
  std::vector<std::unique_ptr<transport::UavHealthReader>> health_;                  // per UAV
};

}  // namespace

MissionReport run_mission(const pb::Config& config, const MissionSettings& settings,
                          const std::atomic<bool>& stop) {
  Mission mission(config, settings, stop);
  return mission.run();
}

}  // namespace swarmrl::process
