#include "runtime/mission/mission_codec.h"

#include <array>

#include "env/scenario.h"
#include "runtime/transport/enum_name.h"

namespace swarmrl::process {

// The arrays a FieldState and a MissionState share under the same names.
#define SWARMRL_FIELD_ARRAYS(X) X(visits) X(x) X(y) X(active) X(conditions) X(history)

void put_field(const env::FieldState& field, int width, int height, transport::MissionState& out) {
#define SWARMRL_PUT(name) out.name = field.name;
  SWARMRL_FIELD_ARRAYS(SWARMRL_PUT)
#undef SWARMRL_PUT
  out.step = field.steps;
  out.width = width;
  out.height = height;
  out.wind_x = field.wind[0];
  out.wind_y = field.wind[1];
}

void get_field(const transport::MissionState& in, env::FieldState& out) {
#define SWARMRL_GET(name) out.name = in.name;
  SWARMRL_FIELD_ARRAYS(SWARMRL_GET)
#undef SWARMRL_GET
  out.steps = in.step;
  out.wind = {in.wind_x, in.wind_y};
}

#undef SWARMRL_FIELD_ARRAYS

const char* command_verdict_name(CommandVerdict verdict) {
  constexpr std::array<const char*, 6> kNames{"accepted",    "foreign",    "stale",
                                              "unknown_uav", "bad_action", "other_uav"};
  return transport::name_in(kNames, verdict, "bad_action");
}

CommandVerdict judge_command(const transport::UavCommand& c, const CommandContext& context,
                             int from_uav) {
  if (c.run_id != context.run_id || c.config_hash != context.config_hash ||
      c.mission_id != context.mission_id) {
    return CommandVerdict::foreign;
  }
  if (c.uav_id < 0 || c.uav_id >= context.num_uavs) return CommandVerdict::unknown_uav;
  if (c.uav_id != from_uav) return CommandVerdict::other_uav;
  if (c.episode != context.episode || c.step != context.step) return CommandVerdict::stale;
  if (c.action < 0 || c.action >= env::kNumActions) return CommandVerdict::bad_action;
  return CommandVerdict::accepted;
}

}  // namespace swarmrl::process
