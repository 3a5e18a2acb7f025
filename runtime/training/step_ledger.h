// Where every agent-step an actor published went: the distributed learner's
// account, so that sampled = trained + dropped holds across actor and learner
// restarts, with each drop counted by its reason (docs/design.md, "Agent-steps
// accounted"). Each fragment carries its actor process's random incarnation
// and the agent-steps that process published before it; the ledger keeps, per
// incarnation, how far its steps are accounted for (heard_until), so a gap is
// steps that never arrived. Only valid fragments of this run enter it.
// Pure bookkeeping: no transport, no clock.
#pragma once

#include <cstdint>
#include <map>

#include "idl/swarmrl.pb.h"
#include "learner/metrics_row.h"

namespace swarmrl::process {

class StepLedger {
 public:
  StepLedger() = default;
  // A resumed learner: the ledger of the checkpoint it resumed from. What that
  // learner held but had not trained is lost with it (lost_in_restart), and
  // what its senders published after the checkpoint shows as gaps.
  static StepLedger resumed(const pb::StepLedger& saved);

  // A valid fragment of `steps` agent-steps from incarnation `incarnation`
  // (of actor `actor_id`), which had published `published_before` before it.
  // False: steps already accounted for (a duplicate), counted as dropped; the
  // caller drops it. True: received, and the caller reports its fate below.
  bool heard(std::uint64_t incarnation, int actor_id, std::int64_t published_before,
             std::int64_t steps);
  void trained(std::int64_t steps) { counts_.trained += steps; }
  void stale(std::int64_t steps) { counts_.dropped_stale += steps; }
  // Sampled with another learner's weights (this learner's predecessor's).
  void other_learner(std::uint64_t incarnation, int actor_id, std::int64_t published_before,
                     std::int64_t steps);

  const learner::StepCounts& counts() const { return counts_; }
  pb::StepLedger to_proto() const;

  // Incarnations remembered at most; the least recently heard is forgotten
  // first (counted): a real run has one per actor (re)start.
  static constexpr std::size_t kMaxSenders = 4096;

 private:
  struct Sender {
    int actor_id = 0;
    std::int64_t heard_until = 0;
    std::uint64_t last_heard = 0;  // ledger clock, for forgetting the oldest
    bool heard_by_this = false;    // by this learner process (else restored)
  };
  Sender& sender(std::uint64_t incarnation, int actor_id);

  learner::StepCounts counts_;
  std::map<std::uint64_t, Sender> senders_;
  std::uint64_t clock_ = 0;
};

}  // namespace swarmrl::process
