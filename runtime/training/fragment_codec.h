// Converts between the learner's DDS-free fragment (learner/fragment.h) and
// the transport message, and checks incoming fragments before they can be
// trained on: a fragment of another run, another config, the wrong
// observation size, inconsistent arrays or a non-finite number is dropped and
// counted (docs/design.md "Error policy": expected runtime faults are return values).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "learner/fragment.h"
#include "learner/metrics_row.h"
#include "runtime/transport/messages.h"
#include "runtime/transport/weights_checksum.h"

namespace swarmrl::process {

// The identity every message of a run carries.
struct RunIdentity {
  std::string run_id;
  std::uint64_t config_hash = 0;
};

transport::TrajectoryFragment to_message(const learner::TrajectoryFragment& fragment,
                                         const RunIdentity& identity);
// Moves the arrays out of `message`.
learner::TrajectoryFragment to_learner(transport::TrajectoryFragment&& message);

enum class FragmentFault { none, foreign_run, config_hash, other_learner, bad_shape, non_finite };
const char* fault_name(FragmentFault fault);

// Counters of dropped fragments, as written to progress.csv.
struct DropCounts : learner::DroppedFragments {
  void count(FragmentFault fault);
  // Into the learner's metrics row (progress.csv's dropped_* columns).
  void report(learner::TransportMetrics& t) const { t.dropped = *this; }
};

class FragmentValidator {
 public:
  // `learner_id`: this learner's; a fragment sampled with another's weights is
  // of a second learner of the run.
  FragmentValidator(RunIdentity identity, std::uint64_t learner_id, int obs_size, int num_actions);
  // The first fault found, or none.
  FragmentFault check(const transport::TrajectoryFragment& fragment) const;

 private:
  RunIdentity identity_;
  std::uint64_t learner_id_;
  int obs_size_;
  int num_actions_;
};

using transport::weights_checksum;  // the weights checksum of the wire contract

}  // namespace swarmrl::process
