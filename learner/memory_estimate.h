// The memory a training config needs, item by item, computed from the config
// before anything is allocated, so that `swarmrl train`, the learner and the
// actor refuse what cannot fit (a train_batch_size of 2e9 would otherwise
// grow the learner to an out-of-memory kill) and the run directory records
// what was expected (RUN/resources.json). Each term counts the big buffers of
// the code it names (trainer.h, fragment.h, rollout_worker.h, mlp.h); the
// allocator, libraries and DDS internals beyond the fragment samples are not
// in it.
#pragma once

#include <cstdint>
#include <string>

#include "learner/actor_critic.h"

namespace swarmrl::pb {
class Config;
}

namespace swarmrl::learner {

// What the config does not say: where the learner's fragments come from.
struct MemoryPlan {
  bool local = true;  // train --local: the actors are threads of the learner's process
  // Fragments a DDS learner may hold received but not yet in a batch (the
  // trajectory reader's history, runtime/transport/transport.h), and the
  // fragments an actor's writer holds unacknowledged.
  int learner_fragments_in_flight = 0;
  int actor_fragments_in_flight = 0;
};

struct LearnerMemory {
  std::int64_t batch_transitions = 0;    // most agent-steps one iteration can hold
  std::int64_t batch_fragments = 0;      // the batch as fragments (fragment.h)
  std::int64_t train_batch = 0;          // the trainer's assembled arrays (trainer.h)
  std::int64_t fragments_in_flight = 0;  // received, not yet in a batch
  std::int64_t network = 0;              // weights and gradient
  std::int64_t adam = 0;                 // Adam's m and v
  std::int64_t checkpoint = 0;           // the checkpoint message and its serialized bytes
  std::int64_t minibatch = 0;            // the gathered minibatch and both MLP workspaces
  // Every term in bytes, once: term(name, bytes).
  template <class F>
  void visit(F&& term) const {
    term("batch_fragments", batch_fragments);
    term("train_batch", train_batch);
    term("fragments_in_flight", fragments_in_flight);
    term("network", network);
    term("adam", adam);
    term("checkpoint", checkpoint);
    term("minibatch", minibatch);
  }
  std::int64_t total() const;
};

struct ActorMemory {
  std::int64_t envs = 0;                 // the env batch: per-cell state and observations
  std::int64_t rollout_buffers = 0;      // one fragment, step-major (rollout_worker.h)
  std::int64_t fragment = 0;             // the fragment it sends
  std::int64_t fragments_in_flight = 0;  // written, not yet acknowledged
  std::int64_t network = 0;              // the weights and the inference workspaces
  template <class F>
  void visit(F&& term) const {
    term("envs", envs);
    term("rollout_buffers", rollout_buffers);
    term("fragment", fragment);
    term("fragments_in_flight", fragments_in_flight);
    term("network", network);
  }
  std::int64_t total() const;
};

struct MemoryEstimate {
  LearnerMemory learner;
  ActorMemory actor;  // one actor (one rollout worker)
  int num_actors = 1;
  // The learner and actor.num_actors actors on one host, as `swarmrl train` runs them.
  std::int64_t total() const { return learner.total() + num_actors * actor.total(); }
};

// Bytes of one transition in a TrajectoryFragment (obs, logits, and the
// per-transition scalars).
std::int64_t fragment_bytes_per_transition(int obs_size, int num_actions);

// From a resolved, valid config and its model.
MemoryEstimate estimate_memory(const pb::Config& resolved, const ModelSpec& spec,
                               const MemoryPlan& plan);

// "1.23 GB" (powers of 10, as free(1) -h --si).
std::string format_bytes(std::int64_t bytes);

// RUN/resources.json: every term, the totals and the limit it was checked against.
std::string resources_json(const MemoryEstimate& estimate, std::int64_t limit_bytes,
                           const std::string& limit_source);

}  // namespace swarmrl::learner
