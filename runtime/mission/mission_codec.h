// The pure pieces of a fielded mission's wire (docs/missions.md): the env's
// FieldState in and out of MissionState, and which UavCommand the mission
// process accepts for the step it waits on.
#pragma once

#include <cstdint>
#include <string>

#include "env/field_state.h"
#include "runtime/transport/messages.h"

namespace swarmrl::process {

// Fills the field part of `out` (step, sizes, map, UAVs, wind); the header,
// ids and phase are the caller's.
void put_field(const env::FieldState& field, int width, int height, transport::MissionState& out);
// The field part of `in`; restore_field() checks it against the scenario.
void get_field(const transport::MissionState& in, env::FieldState& out);

// What the mission waits on: step `step` (1-based) of episode `episode`.
struct CommandContext {
  std::string run_id;
  std::uint64_t config_hash = 0;
  std::uint64_t mission_id = 0;
  int episode = 0;
  int step = 1;
  int num_uavs = 0;
};

enum class CommandVerdict {
  accepted,
  foreign,      // another mission, config or mission process
  stale,        // another episode or step (one that has passed, or not yet come)
  unknown_uav,  // uav_id outside 0..num_uavs-1
  bad_action,   // not 0..3
  other_uav,    // names another UAV than the one whose partition it came in
};
const char* command_verdict_name(CommandVerdict verdict);

// `from_uav`: the UAV whose partition (transport::uav_partition) it came in.
CommandVerdict judge_command(const transport::UavCommand& command, const CommandContext& context,
                             int from_uav);

}  // namespace swarmrl::process
