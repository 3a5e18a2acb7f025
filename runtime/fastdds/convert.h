// Conversions between the runtime's messages (messages.h) and the types
// fastddsgen generates from idl/swarm.idl. The only place both meet.
#pragma once

#include "messages.h"
#include "swarm.h"

namespace swarmrl::fastdds {

void to_wire(const transport::PolicyWeights& in, wire::PolicyWeights& out);
void from_wire(wire::PolicyWeights& in, transport::PolicyWeights& out);
void to_wire(const transport::TrajectoryFragment& in, wire::TrajectoryFragment& out);
void from_wire(wire::TrajectoryFragment& in, transport::TrajectoryFragment& out);
void to_wire(const transport::ActorStatus& in, wire::ActorStatus& out);
void from_wire(wire::ActorStatus& in, transport::ActorStatus& out);
void to_wire(const transport::TrainingProgress& in, wire::TrainingProgress& out);
void from_wire(wire::TrainingProgress& in, transport::TrainingProgress& out);
void to_wire(const transport::Control& in, wire::Control& out);
void from_wire(wire::Control& in, transport::Control& out);

}  // namespace swarmrl::fastdds
