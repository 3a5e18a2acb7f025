// When a process of a run stops: a signal (StopSignals' flag) or a `stop`
// Control of this run on swarmrl/control sent by the run's leader: for an
// actor the learner it follows, for a learner itself. A stop from another
// learner of the run (a second learner, started by mistake or by an intruder)
// stops nothing. The learner and every actor follow the same rule; once true
// it stays true.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "runtime/transport/transport.h"

namespace swarmrl::process {

class StopRule {
 public:
  // `leader()`: the learner id whose stop counts now (0: none yet).
  StopRule(transport::Reader<transport::Control>& control, std::string run_id,
           const std::atomic<bool>& signal, std::function<std::uint64_t()> leader)
      : control_(control),
        run_id_(std::move(run_id)),
        signal_(signal),
        leader_(std::move(leader)) {}

  // Drains the pending Control samples; true once the leader's stop of this
  // run arrived (also one that arrived before the leader was known) or the
  // signal flag is set.
  bool operator()();

 private:
  // Issuers of stops seen before their sender was the leader, newest last;
  // a flood of forged stops keeps only the most recent few (the leader's own
  // stop, once it leads, is seen as it arrives).
  static constexpr std::size_t kMaxIssuers = 16;

  transport::Reader<transport::Control>& control_;
  std::string run_id_;
  const std::atomic<bool>& signal_;
  std::function<std::uint64_t()> leader_;
  std::vector<std::uint64_t> stop_issuers_;
  bool stopped_ = false;
};

}  // namespace swarmrl::process
