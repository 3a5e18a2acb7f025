// A distributed actor (`swarmrl actor`): a RolloutWorker (actor/) whose
// weights come from swarmrl/weights and whose fragments go to
// swarmrl/trajectories, with its status (steps/s, policy lag) on
// swarmrl/actor_status.
//   sync:  every weights sample received is a work order: exactly the
//          learner's per-actor quota of fragments with those weights, then
//          wait for the next sample. (A resumed learner republishes its
//          checkpoint's weights; that sample starts a new order.)
//   async: never waits for weights; acts with the newest it has.
// While no learner is matched the actor waits (bounded memory: one fragment
// buffer and the writer's bounded history).
#pragma once

#include <atomic>
#include <string>

#include "idl/swarmrl.pb.h"
#include "runtime/transport/transport.h"

namespace swarmrl::process {

struct ActorSettings {
  std::string run;
  int actor_id = 0;
  int num_envs = 0;  // 0: config actor.num_envs
  std::string step_counts_dir;  // --step-counts: where ActorStepFile writes (empty: nowhere)
  transport::TransportOptions transport;
};

int run_actor(const pb::Config& resolved, const ActorSettings& settings, const std::atomic<bool>& stop);

}  // namespace swarmrl::process
