#include "runtime/training/batch_assembler.h"

#include <algorithm>
#include <limits>

namespace swarmrl::process {

int fragments_per_actor(std::int64_t train_batch_size, int num_actors, int num_envs,
                        int fragment_length, int steps_per_env_step) {
  const std::int64_t per_fragment = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(num_envs) * fragment_length * steps_per_env_step);
  const std::int64_t per_round = per_fragment * std::max(1, num_actors);
  return static_cast<int>(
      std::max<std::int64_t>(1, (train_batch_size + per_round - 1) / per_round));
}

std::int64_t BatchAssembler::begin(std::int64_t version, const std::set<int>& expected) {
  version_ = version;
  std::int64_t dropped = 0;
  expected_ = expected;
  // Async keeps what it holds if still fresh enough; sync starts empty.
  for (auto it = fragments_.begin(); it != fragments_.end();) {
    const bool keep = !rules_.sync && version_ - it->second.policy_version <= rules_.max_policy_lag;
    if (keep) {
      ++it;
    } else {
      dropped += static_cast<std::int64_t>(it->second.size());
      transitions_ -= static_cast<std::int64_t>(it->second.size());
      env_steps_ -= it->second.env_steps;
      per_actor_[it->first.first]--;
      it = fragments_.erase(it);
    }
  }
  return dropped;
}

bool BatchAssembler::offer(learner::TrajectoryFragment&& f) {
  const std::int64_t lag = version_ - f.policy_version;
  if (rules_.sync) {
    if (lag != 0) return false;
    if (!expected_.count(f.actor_id)) expected_.insert(f.actor_id);  // a (re)joined actor
    if (per_actor_[f.actor_id] >= rules_.fragments_per_actor) return false;
  } else if (lag < 0 || lag > rules_.max_policy_lag) {
    return false;
  }
  const auto key = std::make_pair(f.actor_id, f.sequence);
  if (fragments_.count(key)) return false;  // duplicate
  per_actor_[f.actor_id]++;
  transitions_ += static_cast<std::int64_t>(f.size());
  env_steps_ += f.env_steps;
  fragments_.emplace(key, std::move(f));
  return true;
}

void BatchAssembler::actor_lost(int actor_id) {
  expected_.erase(actor_id);
  // Its fragments already here stay in the batch: they are valid data.
}

void BatchAssembler::actor_joined(int actor_id) { expected_.insert(actor_id); }

bool BatchAssembler::complete() const {
  if (!rules_.sync) return counted_steps() >= rules_.train_batch_size;
  if (expected_.empty()) return false;
  for (const int actor : expected_) {
    const auto it = per_actor_.find(actor);
    if (it == per_actor_.end() || it->second < rules_.fragments_per_actor) return false;
  }
  return true;
}

std::vector<learner::TrajectoryFragment> BatchAssembler::take_batch(VersionDiff& diff) {
  std::vector<learner::TrajectoryFragment> batch;
  batch.reserve(fragments_.size());
  int lo = std::numeric_limits<int>::max();
  int hi = 0;
  double sum = 0;
  for (auto& [key, f] : fragments_) {
    const int d = static_cast<int>(version_ - f.policy_version);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    sum += d;
    batch.push_back(std::move(f));
  }
  diff =
      batch.empty() ? VersionDiff{} : VersionDiff{lo, sum / static_cast<double>(batch.size()), hi};
  fragments_.clear();
  per_actor_.clear();
  transitions_ = 0;
  env_steps_ = 0;
  return batch;
}

}  // namespace swarmrl::process
