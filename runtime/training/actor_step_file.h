// An actor's own count of its agent-steps (sampled, published to the
// learner, abandoned unsent), rewritten whole after every fragment into
// DIR/actor-<id>-<incarnation>.steps when `swarmrl actor --step-counts DIR`
// asks for it: what `bench/soak.sh` holds the learner's step ledger against
// (docs/design.md, "Agent-steps accounted"). A replace by rename, so a
// SIGKILLed actor leaves its last whole count.
#pragma once

#include <cstdint>
#include <string>

namespace swarmrl::process {

struct ActorStepCounts {
  std::int64_t sampled = 0;
  std::int64_t published = 0;  // sampled = published + abandoned + the fragment in flight
  std::int64_t abandoned = 0;  // newer work order, or stopped, before it went out
};

class ActorStepFile {
 public:
  // `dir` empty: counts nowhere. Throws std::invalid_argument if `dir` is
  // not a writable directory.
  ActorStepFile(const std::string& dir, int actor_id, std::uint64_t incarnation);
  // Rewrites the file; a failed write is said once on stderr, and the next
  // write tries again (the count is whole in every file that lands).
  void write(const ActorStepCounts& counts);

 private:
  std::string path_;
  std::string line_prefix_;
  bool failing_ = false;
};

}  // namespace swarmrl::process
