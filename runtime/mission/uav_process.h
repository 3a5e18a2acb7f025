// `swarmrl uav`: one UAV of a fielded mission, one DomainParticipant
// (docs/missions.md). It restores each mission state into its own
// CoverageEnv, writes its own observation there (the env's one observation
// writer), chooses its move with its copy of the checkpoint's policy and
// publishes the command for the next step (with follow_run: the policy being
// trained, updated whenever its learner publishes); its health (condition, state)
// goes out on swarmrl/uav_health, whose liveliness tells the mission it is
// alive. Ends when the mission says it is finished, when no mission state
// came for as long as the mission takes to lose a silent UAV (the mission
// has lost it, e.g. its link is cut, or is gone), or on stop.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

#include "idl/swarmrl.pb.h"
#include "runtime/transport/transport.h"

namespace swarmrl::process {

struct UavSettings {
  std::string mission;  // partition and run_id
  int uav_id = 0;
  transport::TransportOptions transport;
  // The policy: a checkpoint, or (follow_run set) the newest weights the
  // learner of training run follow_run publishes, for the model of
  // run_config (that run's config; unset: the mission's).
  std::string checkpoint;
  std::string follow_run;
  std::optional<pb::Config> run_config;
  bool deterministic = false;
  std::uint64_t seed = 0;  // sampling seed (mixed with uav_id)
};

// 0 when the mission finished, 1 when it stopped hearing the mission, 130
// when stopped first.
int run_uav(const pb::Config& config, const UavSettings& settings, const std::atomic<bool>& stop);

}  // namespace swarmrl::process
