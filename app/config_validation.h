// The one validator of a resolved config: every section, each rule's message
// naming the field, its value and what was expected. resolve_config() calls
// it once per command; what it accepts, every process accepts.
#pragma once

#include "idl/swarmrl.pb.h"

namespace swarmrl::cli {

// Throws env::ScenarioError (env section) or std::invalid_argument.
void validate_config(const pb::Config& resolved);

// Which processes of a training run the command will run on this host.
enum class MemoryRole {
  kNone,                 // no training (eval, rollout, ...)
  kLocalTraining,        // train --local: learner and actor.num_actors worker threads
  kDistributedTraining,  // train: a DDS learner and actor.num_actors actor processes
  kLearner,              // one DDS learner
  kActor,                // one DDS actor
};

// Refuses (std::invalid_argument) a config whose estimated memory
// (learner/memory_estimate.h) for `role` exceeds what this host has left
// (learner/memory_limit.h), naming the figure, the limit and the largest term.
void check_memory(const pb::Config& resolved, MemoryRole role);

}  // namespace swarmrl::cli
