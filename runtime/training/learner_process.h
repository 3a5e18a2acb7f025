// The distributed learner (`swarmrl learner`): one TrainingSession (learner/
// training_session.h, shared with `swarmrl train --local`) fed by the actors'
// fragments over the transport. Per iteration: publish the weights, collect a
// batch (batch_assembler.h) from validated fragments while tracking which
// actors are alive, train, record, publish progress.
#pragma once

#include <atomic>
#include <string>

#include "idl/swarmrl.pb.h"
#include "runtime/transport/transport.h"

namespace swarmrl::process {

struct LearnerSettings {
  std::string run;                // run name = DDS partition = run id
  std::string runs_dir = "runs";  // the run writes runs_dir/run/
  bool resume = false;
  bool progress_line = true;
  transport::TransportOptions transport;
};

// Runs until trainer.iterations / time budget, `stop`, or a Control stop.
// Returns the exit code (0: finished or stopped cleanly). Throws for bad
// config, unusable checkpoint or transport setup failure.
int run_learner(const pb::Config& resolved, const LearnerSettings& settings, const std::atomic<bool>& stop);

}  // namespace swarmrl::process
