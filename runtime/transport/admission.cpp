#include "runtime/transport/admission.h"

#include "runtime/transport/topics.h"
#include "runtime/transport/weights_checksum.h"

namespace swarmrl::transport {

namespace {

template <class Enum>
bool at_most(Enum value, Enum last) {
  return static_cast<int>(value) <= static_cast<int>(last);
}

}  // namespace

bool member_id(std::int32_t id) { return id >= 0 && id < kMaxKeyedMembers; }

bool admitted_weights(std::uint64_t learner_id, std::uint64_t checksum,
                      std::span<const float> params) {
  return learner_id != 0 && checksum == weights_checksum(params);
}

bool admitted(const PolicyWeights& w) {
  return admitted_weights(w.learner_id, w.checksum, w.params);
}

bool admitted(const Control& c) {
  return c.learner_id != 0 && at_most(c.command, ControlCommand::stop);
}

bool admitted(const ActorStatus& s) {
  return member_id(s.actor_id) && at_most(s.state, ActorState::stopping);
}

bool admitted(const UavCommand& c) { return member_id(c.uav_id); }

bool admitted(const UavHealth& h) {
  return member_id(h.uav_id) && at_most(h.state, UavState::stopping);
}

}  // namespace swarmrl::transport
