// Conversions between the runtime's messages (messages.h) and the types
// fastddsgen generates from idl/swarm.idl, one pair per message of
// SWARMRL_WIRE_MESSAGES (runtime/transport/wire_fields.h). The only place
// both meet.
#pragma once

#include "runtime/fastdds/generated/swarm.h"
#include "runtime/fastdds/generated/swarmPubSubTypes.h"
#include "runtime/transport/messages.h"

namespace swarmrl::fastdds {

// The generated class and its TopicDataType of each runtime message.
template <class Message>
struct WireOf;

#define SWARMRL_DECLARE_CONVERT(Message)                          \
  void to_wire(const transport::Message& in, wire::Message& out); \
  void from_wire(wire::Message& in, transport::Message& out);     \
  template <>                                                     \
  struct WireOf<transport::Message> {                             \
    using type = wire::Message;                                   \
    using pubsub = wire::Message##PubSubType;                     \
  };
SWARMRL_WIRE_MESSAGES(SWARMRL_DECLARE_CONVERT)
#undef SWARMRL_DECLARE_CONVERT

template <class Message>
using Wire = typename WireOf<Message>::type;

}  // namespace swarmrl::fastdds
