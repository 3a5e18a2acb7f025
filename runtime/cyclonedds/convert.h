// Conversions between the runtime's messages (messages.h) and the C structs
// idlc generates from idl/swarm.idl. The only place both meet.
//
// to_wire() borrows: the wire struct points into `in`'s strings and vectors
// (sequences with _release = false), so a write serializes straight from the
// caller's buffers without a copy. `in` must outlive the wire struct.
// from_wire() copies into `out`, reusing its vectors' capacity.
#pragma once

#include "messages.h"
#include "swarm.h"

namespace swarmrl::cyclonedds {

void to_wire(const transport::PolicyWeights& in, swarmrl_wire_PolicyWeights& out);
void from_wire(const swarmrl_wire_PolicyWeights& in, transport::PolicyWeights& out);
void to_wire(const transport::TrajectoryFragment& in, swarmrl_wire_TrajectoryFragment& out);
void from_wire(const swarmrl_wire_TrajectoryFragment& in, transport::TrajectoryFragment& out);
void to_wire(const transport::ActorStatus& in, swarmrl_wire_ActorStatus& out);
void from_wire(const swarmrl_wire_ActorStatus& in, transport::ActorStatus& out);
void to_wire(const transport::TrainingProgress& in, swarmrl_wire_TrainingProgress& out);
void from_wire(const swarmrl_wire_TrainingProgress& in, transport::TrainingProgress& out);
void to_wire(const transport::Control& in, swarmrl_wire_Control& out);
void from_wire(const swarmrl_wire_Control& in, transport::Control& out);

// The idlc topic descriptor of each wire type (type name, CDR ops, keys).
inline const dds_topic_descriptor_t* descriptor(const swarmrl_wire_PolicyWeights&) {
  return &swarmrl_wire_PolicyWeights_desc;
}
inline const dds_topic_descriptor_t* descriptor(const swarmrl_wire_TrajectoryFragment&) {
  return &swarmrl_wire_TrajectoryFragment_desc;
}
inline const dds_topic_descriptor_t* descriptor(const swarmrl_wire_ActorStatus&) {
  return &swarmrl_wire_ActorStatus_desc;
}
inline const dds_topic_descriptor_t* descriptor(const swarmrl_wire_TrainingProgress&) {
  return &swarmrl_wire_TrainingProgress_desc;
}
inline const dds_topic_descriptor_t* descriptor(const swarmrl_wire_Control&) { return &swarmrl_wire_Control_desc; }

}  // namespace swarmrl::cyclonedds
