// `swarmrl mission`: the process standing in for the vehicles and the world
// of a fielded mission (docs/missions.md). It steps a CoverageEnv per
// episode (episode k reset with env::rollout_seed(seed, k), as a rollout),
// publishes the mission state before every step, waits for the command of
// every active UAV for that step, applies them and reports every reset, step
// and end to the sinks (the episode log). A UAV whose health lost liveliness
// (process killed, link cut) or that missed mission.lost_after_missed
// deadlines in a row is failed with CoverageEnv::fail_externally
// (ENV_SPEC.md "External failures") and stays lost for the mission.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "env/rollout.h"
#include "idl/swarmrl.pb.h"
#include "runtime/transport/transport.h"

namespace swarmrl::process {

struct MissionSettings {
  std::string mission;  // the mission's name: DDS partition and run_id
  transport::TransportOptions transport;
  int episodes = 1;
  std::uint64_t seed = 0;
  std::vector<env::EpisodeSink*> sinks;
  // Called before the state of step `step` (1-based) of episode `episode` is
  // published (--kill-uav); may be empty.
  std::function<void(int episode, int step)> before_step;
  // Fill MissionReport::step_latency_s (`swarmrl bench mission`); its buffer
  // is reserved for every step of every episode up front.
  bool record_step_latency = false;
};

struct MissionReport {
  int exit_code = 0;          // 0, 130 when stopped, 1 when the UAVs never joined
  std::vector<int> lost;      // UAV ids lost, in the order they were lost
  std::uint64_t dropped =
      0;                   // commands dropped (foreign, stale, unknown id, bad action, other UAV)
  std::uint64_t late = 0;  // commands for a step of this episode that has passed (also dropped)
  std::uint64_t missed = 0;   // deadlines missed, over all UAVs
  int refused = 0;            // UAV processes refused for an id already lost
  // With settings.record_step_latency: seconds from publishing a step's
  // state to the last command of it, for every step that every active UAV
  // answered in time (no deadline missed, no UAV lost).
  std::vector<double> step_latency_s;
  // When every UAV had joined (health seen, state and command readers
  // matched): the start of step 1; unset when they never did.
  std::optional<std::chrono::steady_clock::time_point> joined_at;
};

MissionReport run_mission(const pb::Config& config, const MissionSettings& settings,
                          const std::atomic<bool>& stop);

}  // namespace swarmrl::process
