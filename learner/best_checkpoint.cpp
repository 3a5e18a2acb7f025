#include "learner/best_checkpoint.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace swarmrl::learner {

BestCheckpointRule::BestCheckpointRule(pb::BestBy by, int window_episodes) : by_(by) {
  if (window_episodes < 1) {
    throw std::invalid_argument("best_window_episodes: " + std::to_string(window_episodes) +
                                "; expected at least 1");
  }
  ring_.assign(static_cast<std::size_t>(window_episodes), 0.0);
}

void BestCheckpointRule::restore(double best_score) {
  has_best_ = true;
  best_is_full_ = true;
  best_score_ = best_score;
}

double BestCheckpointRule::value(const EpisodeStats& episode) const {
  return by_ == pb::FULL_COVERAGE_RATE ? (episode.complete ? 1.0 : 0.0) : episode.episode_return;
}

void BestCheckpointRule::add(const EpisodeStats& episode) {
  ring_[next_] = value(episode);
  next_ = (next_ + 1) % ring_.size();
  count_ = std::min(count_ + 1, ring_.size());
}

bool BestCheckpointRule::update() {
  if (count_ == 0) return false;
  const double score =
      std::accumulate(ring_.begin(), ring_.begin() + static_cast<std::ptrdiff_t>(count_), 0.0) /
      static_cast<double>(count_);
  const bool full = count_ == ring_.size();
  // A window competes with a best of its own kind (partial or full); the
  // first full one wins outright.
  const bool best =
      !has_best_ || (full && !best_is_full_) || (full == best_is_full_ && score >= best_score_);
  if (best) {
    has_best_ = true;
    best_is_full_ = full;
    best_score_ = score;
  }
  return best;
}

}  // namespace swarmrl::learner
