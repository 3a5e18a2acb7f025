#include "runtime/training/learner_follower.h"

#include <array>
#include <cmath>
#include <iterator>
#include <utility>

#include "runtime/transport/enum_name.h"

namespace swarmrl::process {

const char* verdict_name(WeightsVerdict verdict) {
  constexpr std::array<const char*, 4> kNames{
      "used", "another run or config, wrong size, non-finite or checksum mismatch",
      "older than the weights in use", "from a second learner of this run"};
  return transport::name_in(kNames, verdict, "unknown");
}

LearnerFollower::LearnerFollower(RunIdentity identity, std::int64_t num_params,
                                 Clock::duration silence)
    : identity_(std::move(identity)), num_params_(num_params), silence_(silence) {}

bool LearnerFollower::valid(const transport::PolicyWeights& w) const {
  if (w.run_id != identity_.run_id || w.config_hash != identity_.config_hash || w.learner_id == 0)
    return false;
  if (static_cast<std::int64_t>(w.params.size()) != num_params_) return false;
  for (const float v : w.params) {
    if (!std::isfinite(v)) return false;
  }
  return weights_checksum(w.params) == w.checksum;
}

void LearnerFollower::follow(const transport::PolicyWeights& w, Clock::time_point now) {
  followed_ = w.learner_id;
  last_version_ = w.policy_version;
  last_heard_ = now;
}

bool LearnerFollower::followed_gone(int matched_learners, Clock::time_point now) const {
  if (followed_ == 0) return true;
  int invalid = 0;
  for (const auto& [id, heard] : invalid_learners_) {
    if (now - heard <= silence_) ++invalid;
  }
  return matched_learners - invalid <= 1 && now - last_heard_ > silence_;
}

// Only those heard within the silence count, so older ones are forgotten: a
// flood of ever new learner ids keeps at most kMaxInvalidLearners.
void LearnerFollower::note_invalid(std::uint64_t learner_id, Clock::time_point now) {
  for (auto it = invalid_learners_.begin(); it != invalid_learners_.end();) {
    it = now - it->second > silence_ ? invalid_learners_.erase(it) : std::next(it);
  }
  if (invalid_learners_.size() >= kMaxInvalidLearners && !invalid_learners_.count(learner_id)) {
    return;  // enough to know the matched writers include invalid ones
  }
  invalid_learners_[learner_id] = now;
}

WeightsVerdict LearnerFollower::offer(transport::PolicyWeights& w, int matched_learners,
                                      Clock::time_point now) {
  if (!valid(w)) {
    ++dropped_;
    if (w.run_id == identity_.run_id && w.learner_id != 0 && w.learner_id != followed_)
      note_invalid(w.learner_id, now);
    return WeightsVerdict::invalid;
  }
  if (w.learner_id != followed_ && followed_gone(matched_learners, now)) {
    follow(w, now);
    held_.reset();
    return WeightsVerdict::use;
  }
  if (w.learner_id != followed_) {
    ++other_learner_;
    if (!held_ || held_->learner_id != w.learner_id || held_->policy_version <= w.policy_version) {
      held_ = std::move(w);
    }
    return WeightsVerdict::other_learner;
  }
  if (w.policy_version < last_version_) {
    ++dropped_;
    return WeightsVerdict::backwards;
  }
  last_version_ = w.policy_version;
  last_heard_ = now;
  return WeightsVerdict::use;
}

std::optional<transport::PolicyWeights> LearnerFollower::take_over(int matched_learners,
                                                                   Clock::time_point now) {
  if (!held_ || !followed_gone(matched_learners, now)) return std::nullopt;
  auto w = std::move(held_);
  held_.reset();
  follow(*w, now);
  return w;
}

}  // namespace swarmrl::process
