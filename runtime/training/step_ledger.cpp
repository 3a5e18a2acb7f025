#include "runtime/training/step_ledger.h"

#include <algorithm>

namespace swarmrl::process {

StepLedger StepLedger::resumed(const pb::StepLedger& saved) {
  StepLedger l;
  learner::StepCounts& c = l.counts_;
  c.received = saved.received();
  c.trained = saved.trained();
  c.dropped_stale = saved.dropped_stale();
  c.dropped_other_learner = saved.dropped_other_learner();
  c.dropped_duplicate = saved.dropped_duplicate();
  c.lost_in_transit = saved.lost_in_transit();
  c.lost_before_heard = saved.lost_before_heard();
  c.lost_in_restart = saved.lost_in_restart();
  c.senders_forgotten = saved.senders_forgotten();
  // Held by the learner that wrote the checkpoint, never trained: gone with it.
  const std::int64_t pending = c.pending();
  c.lost_in_restart += pending;
  c.received -= pending;
  for (const auto& s : saved.senders()) {
    Sender& to = l.senders_[s.incarnation()];
    to.actor_id = s.actor_id();
    to.heard_until = s.heard_until();
    to.last_heard = ++l.clock_;
  }
  return l;
}

StepLedger::Sender& StepLedger::sender(std::uint64_t incarnation, int actor_id) {
  auto it = senders_.find(incarnation);
  if (it == senders_.end()) {
    if (senders_.size() >= kMaxSenders) {
      const auto oldest = std::min_element(
          senders_.begin(), senders_.end(),
          [](const auto& a, const auto& b) { return a.second.last_heard < b.second.last_heard; });
      senders_.erase(oldest);
      ++counts_.senders_forgotten;
    }
    it = senders_.emplace(incarnation, Sender{}).first;
    it->second.actor_id = actor_id;
  }
  it->second.last_heard = ++clock_;
  return it->second;
}

bool StepLedger::heard(std::uint64_t incarnation, int actor_id, std::int64_t published_before,
                       std::int64_t steps) {
  Sender& s = sender(incarnation, actor_id);
  if (published_before < s.heard_until) {
    counts_.dropped_duplicate += steps;  // counted already (or a replay)
    return false;
  }
  const std::int64_t gap = published_before - s.heard_until;
  // The first gap this learner process sees of a sender: published while no
  // learner heard it (this one not yet started, its predecessor killed after
  // its last checkpoint) or before its first fragment got through. Later
  // gaps: lost between two fragments this learner heard.
  (s.heard_by_this ? counts_.lost_in_transit : counts_.lost_before_heard) += gap;
  s.heard_by_this = true;
  s.heard_until = published_before + steps;
  counts_.received += steps;
  return true;
}

void StepLedger::other_learner(std::uint64_t incarnation, int actor_id,
                               std::int64_t published_before, std::int64_t steps) {
  if (heard(incarnation, actor_id, published_before, steps)) {
    counts_.dropped_other_learner += steps;
  }
}

pb::StepLedger StepLedger::to_proto() const {
  pb::StepLedger p;
  p.set_received(counts_.received);
  p.set_trained(counts_.trained);
  p.set_dropped_stale(counts_.dropped_stale);
  p.set_dropped_other_learner(counts_.dropped_other_learner);
  p.set_dropped_duplicate(counts_.dropped_duplicate);
  p.set_lost_in_transit(counts_.lost_in_transit);
  p.set_lost_before_heard(counts_.lost_before_heard);
  p.set_lost_in_restart(counts_.lost_in_restart);
  p.set_senders_forgotten(counts_.senders_forgotten);
  for (const auto& [incarnation, s] : senders_) {
    auto* to = p.add_senders();
    to->set_incarnation(incarnation);
    to->set_actor_id(s.actor_id);
    to->set_heard_until(s.heard_until);
  }
  return p;
}

}  // namespace swarmrl::process
