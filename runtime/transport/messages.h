// The runtime's vendor-free messages: plain C++ mirrors of idl/swarm.idl.
// Backends convert between these and their generated DDS types; nothing above
// the backends (learner/actor processes, monitor, tests) sees a DDS type.
// The fields, their order and meaning come from wire_fields.h (the one list
// of each message's fields); every field starts value-initialised (0, empty,
// the enum's first state).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/transport/wire_fields.h"

namespace swarmrl::transport {

enum class ActorState : std::uint8_t {
  starting = 0,
  waiting_for_weights = 1,
  running = 2,
  stopping = 3,
};

enum class LearnerState : std::uint8_t {
  starting = 0,
  training = 1,
  finished = 2,
  failed = 3,
};

enum class ControlCommand : std::uint8_t {
  none = 0,
  stop = 1,  // every process of the run ends cleanly
};

// Where a fielded mission is (MissionState.phase).
enum class MissionPhase : std::uint8_t {
  flying = 0,
  episode_over = 1,  // the next state starts the next episode
  finished = 2,      // every episode flown: UAVs stop
};

enum class UavState : std::uint8_t {
  starting = 0,  // waiting for the mission's first state
  flying = 1,
  stopping = 2,
};

#define SWARMRL_DECLARE_FIELD(type, name) type name{};
#define SWARMRL_DECLARE_MESSAGE(Message)                 \
  struct Message {                                       \
    SWARMRL_WIRE_FIELDS_##Message(SWARMRL_DECLARE_FIELD) \
  };
SWARMRL_WIRE_MESSAGES(SWARMRL_DECLARE_MESSAGE)
#undef SWARMRL_DECLARE_MESSAGE
#undef SWARMRL_DECLARE_FIELD

}  // namespace swarmrl::transport
