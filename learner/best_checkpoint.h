// Which iteration's policy becomes best.ckpt (trainer.best_by,
// trainer.best_window_episodes): the one whose newest `window` finished
// training episodes scored highest. One iteration's ~100 episodes measure a
// 5% crash rate to about +-2 points, so late in an annealed run best-of-one-
// iteration is a coin toss between near-equal policies; a longer window
// picks steadily. The score of a window is its mean of the episodes' return
// (EPISODE_REWARD_MEAN) or of COMPLETE as 1 and anything else as 0
// (FULL_COVERAGE_RATE).
#pragma once

#include <cstddef>
#include <vector>

#include "idl/swarmrl.pb.h"
#include "learner/fragment.h"

namespace swarmrl::learner {

class BestCheckpointRule {
 public:
  BestCheckpointRule(pb::BestBy by, int window_episodes);

  pb::BestBy by() const { return by_; }
  int window_episodes() const { return static_cast<int>(ring_.size()); }

  // The best score of the run resumed from; windows that are not yet full
  // do not compete with it.
  void restore(double best_score);

  void add(const EpisodeStats& episode);  // one finished training episode

  // Once per iteration, after its episodes are added: is this iteration's
  // policy the new best? Until the window first fills, the partial windows
  // compete among themselves; the first full one replaces their best. Ties go
  // to the later policy (trained longer).
  bool update();

  bool has_best() const { return has_best_; }
  double best_score() const { return best_score_; }

 private:
  double value(const EpisodeStats& episode) const;

  pb::BestBy by_;
  std::vector<double> ring_;  // the newest episodes' values, preallocated
  std::size_t next_ = 0, count_ = 0;
  bool has_best_ = false, best_is_full_ = false;
  double best_score_ = 0.0;
};

}  // namespace swarmrl::learner
