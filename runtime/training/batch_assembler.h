// Decides which fragments make up one training iteration's batch.
//   sync:  exactly `fragments_per_actor` fragments of the current policy
//          version from each expected actor; the batch is ordered by
//          (actor id, fragment seq), so a run with a fixed seed and actor
//          count trains on the same batch in the same order every time. An
//          actor lost mid-iteration stops being expected: the batch completes
//          from the others.
//   async: fragments at most `max_policy_lag` versions old, until the batch
//          holds train_batch_size steps; same ordering.
// Steps are transitions (agent-steps) or env steps, as ppo.count_steps_by says.
// Pure bookkeeping: no transport, no clock.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "learner/fragment.h"

namespace swarmrl::process {

struct AssemblyRules {
  bool sync = true;
  int fragments_per_actor = 1;  // sync quota per actor and version
  std::int64_t train_batch_size = 4000;
  int max_policy_lag = 2;       // async
  bool count_env_steps = false; // train_batch_size counts env steps, not transitions
};

// Sync quota: fragments each of `num_actors` actors contributes per iteration
// so that the batch reaches train_batch_size steps with every UAV alive;
// `steps_per_env_step`: num_uavs when counting agent-steps, 1 for env steps.
int fragments_per_actor(std::int64_t train_batch_size, int num_actors, int num_envs,
                        int fragment_length, int steps_per_env_step);

struct VersionDiff {
  int min = 0;
  double avg = 0;
  int max = 0;
};

class BatchAssembler {
 public:
  explicit BatchAssembler(const AssemblyRules& rules) : rules_(rules) {}

  // Starts collecting for `version`; `expected` are the actors alive now.
  // Returns the transitions of the fragments it held that are now too old
  // (async), which the caller counts as stale.
  std::int64_t begin(std::int64_t version, const std::set<int>& expected);
  // Offers a validated fragment. False: too old (or, in sync, not of this
  // version / beyond the quota) and not used; the caller counts it as stale.
  bool offer(learner::TrajectoryFragment&& fragment);
  void actor_lost(int actor_id);
  void actor_joined(int actor_id);

  bool complete() const;
  std::int64_t transitions() const { return transitions_; }
  std::int64_t counted_steps() const { return rules_.count_env_steps ? env_steps_ : transitions_; }
  const std::set<int>& expected() const { return expected_; }
  // Fragments of `actor_id` in the batch so far.
  int fragments_of(int actor_id) const {
    const auto it = per_actor_.find(actor_id);
    return it == per_actor_.end() ? 0 : it->second;
  }
  // The batch in (actor id, fragment seq) order, and the version differences
  // of its fragments; resets the assembler.
  std::vector<learner::TrajectoryFragment> take_batch(VersionDiff& diff);

 private:
  AssemblyRules rules_;
  std::int64_t version_ = 0;
  std::set<int> expected_;
  std::map<std::pair<int, std::int64_t>, learner::TrajectoryFragment> fragments_;
  std::map<int, int> per_actor_;
  std::int64_t transitions_ = 0;
  std::int64_t env_steps_ = 0;
};

}  // namespace swarmrl::process
