// The checksum PolicyWeights carries (idl/swarm.idl): 64-bit FNV-1a over the
// bytes of the floats. Part of the wire contract, so it lives with it: the
// learner stamps it, actors check it, readers admit weights by it
// (admission.h), progress.csv records it.
#pragma once

#include <cstdint>
#include <span>

namespace swarmrl::transport {

std::uint64_t weights_checksum(std::span<const float> params);

}  // namespace swarmrl::transport
