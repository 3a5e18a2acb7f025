// Conversions between the runtime's messages (messages.h) and the C structs
// idlc generates from idl/swarm.idl, one pair per message of
// SWARMRL_WIRE_MESSAGES (runtime/transport/wire_fields.h). The only place
// both meet.
//
// to_wire() borrows: the wire struct points into `in`'s strings and vectors
// (sequences with _release = false), so a write serializes straight from the
// caller's buffers without a copy. `in` must outlive the wire struct.
// from_wire() copies into `out`, reusing its strings' and vectors' capacity.
#pragma once

#include "runtime/cyclonedds/generated/swarm.h"
#include "runtime/transport/messages.h"

namespace swarmrl::cyclonedds {

// The idlc C struct of each runtime message.
template <class Message>
struct WireOf;

// Declares to_wire / from_wire, names the C struct and gives its idlc topic
// descriptor (type name, CDR ops, keys).
#define SWARMRL_DECLARE_CONVERT(Message)                                           \
  void to_wire(const transport::Message& in, swarmrl_wire_##Message& out);         \
  void from_wire(const swarmrl_wire_##Message& in, transport::Message& out);       \
  template <>                                                                      \
  struct WireOf<transport::Message> {                                              \
    using type = swarmrl_wire_##Message;                                           \
  };                                                                               \
  inline const dds_topic_descriptor_t* descriptor(const swarmrl_wire_##Message&) { \
    return &swarmrl_wire_##Message##_desc;                                         \
  }
SWARMRL_WIRE_MESSAGES(SWARMRL_DECLARE_CONVERT)
#undef SWARMRL_DECLARE_CONVERT

template <class Message>
using Wire = typename WireOf<Message>::type;

// The @key of the keyed wire types (valid in key-only samples too).
inline std::int32_t wire_key(const swarmrl_wire_ActorStatus& s) { return s.actor_id; }
inline std::int32_t wire_key(const swarmrl_wire_UavHealth& s) { return s.uav_id; }

}  // namespace swarmrl::cyclonedds
