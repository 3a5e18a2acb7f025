// `swarmrl train` without --local: one learner and N actor processes of this
// binary (visible in `ps` as `swarmrl learner ...` / `swarmrl actor ...`),
// supervised (supervisor.h) until the learner ends.
#pragma once

#include <atomic>
#include <string>
#include <vector>

namespace swarmrl::process {

struct DistributedTrainRequest {
  std::string config_path;  // the resolved config (RUN/config.pbtxt): no --set follows
  std::string run;
  std::string runs_dir = "runs";
  bool resume = false;
  int actors = 2;
  std::vector<std::string> transport_args;  // --transport/--domain/--discovery-server
  std::string actor_vendor;  // non-empty: the actors' --transport (a mixed-vendor swarm)
};

// The path of the running executable (/proc/self/exe resolved).
std::string self_executable();

// Returns the learner's exit code (0: training finished).
int run_distributed_training(const DistributedTrainRequest& request, const std::atomic<bool>& stop);

}  // namespace swarmrl::process
