#include "runtime/process/stop_rule.h"

#include <algorithm>
#include <chrono>

namespace swarmrl::process {

bool StopRule::operator()() {
  const std::uint64_t leader = leader_();
  transport::Control c;
  while (control_.take(c, std::chrono::milliseconds(0))) {
    if (c.run_id != run_id_ || c.command != transport::ControlCommand::stop) continue;
    if (leader != 0 && c.learner_id == leader) stopped_ = true;
    if (std::find(stop_issuers_.begin(), stop_issuers_.end(), c.learner_id) != stop_issuers_.end())
      continue;
    if (stop_issuers_.size() == kMaxIssuers) stop_issuers_.erase(stop_issuers_.begin());
    stop_issuers_.push_back(c.learner_id);
  }
  if (!stopped_) {
    stopped_ = leader != 0 &&
               std::find(stop_issuers_.begin(), stop_issuers_.end(), leader) != stop_issuers_.end();
  }
  return signal_.load() || stopped_;
}

}  // namespace swarmrl::process
