// What a reader takes into its DDS history at all, on the keyed topics
// (docs/design.md, "What a reader admits"). A keyed sample makes an instance
// that the reader keeps for as long as its writer lives, so a participant that
// writes under ever new keys (a broken or hostile one, `swarmrl flood`) fills
// the reader's instance limit; Cyclone DDS 0.10 then retries the refused
// sample every millisecond on its receive thread and the whole participant
// stops receiving (Cyclone issue #1912). A sample that fails its rule here is
// malformed or of another run whoever sent it, and is dropped before it
// becomes an instance. The rules read only the sample: a reader's partition
// already keeps other runs out, and the processes' own checks (run id, config
// hash, the learner an actor follows, the mission) come after, on what was
// admitted.
#pragma once

#include <cstdint>
#include <span>

#include "runtime/transport/messages.h"

namespace swarmrl::transport {

// Weights from a learner (id not 0) whose checksum matches them.
bool admitted(const PolicyWeights& w);
// The same on the fields, for a backend that checks a sample where it lies.
bool admitted_weights(std::uint64_t learner_id, std::uint64_t checksum,
                      std::span<const float> params);
// A known command from a learner (id not 0).
bool admitted(const Control& c);
// A status in a known state, keyed by a member id.
bool admitted(const ActorStatus& s);
// A command keyed by a member id.
bool admitted(const UavCommand& c);
// Health in a known state, keyed by a member id.
bool admitted(const UavHealth& h);

// A member id (actor, UAV) that a reader keeps apart: 0 <= id <
// kMaxKeyedMembers (topics.h). The ids admitted are as many as a reader's
// instances, so the instance limit is never what refuses a sample.
bool member_id(std::int32_t id);

// Whether samples of Message are admitted by a rule above (the keyed topics);
// the keyless ones have one instance and need none.
template <class Message>
concept Admitted = requires(const Message& m) {
  admitted(m);
};

}  // namespace swarmrl::transport
