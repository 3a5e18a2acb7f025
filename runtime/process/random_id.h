// A process's random id on the wire (a learner's learner_id, a mission's
// mission_id): nonzero and new for every start, so that a restarted process
// is a new one to its peers.
#pragma once

#include <cstdint>

namespace swarmrl::process {

std::uint64_t random_process_id();

}  // namespace swarmrl::process
