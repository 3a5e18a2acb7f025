// Which learner an actor follows, and which weights samples it acts on.
//
// A weights sample is used only if it is of the actor's run and config, has
// the model's parameter count, finite values and a matching checksum, and is
// not older than the last one used from the same learner. The actor follows
// the first learner whose sample it uses. A sample of another learner of the
// same run is held, not used, while more than one learner's weights writer is
// matched, or while the followed learner was heard from within `silence`: a
// second learner (started by mistake or by an intruder) never takes the actors
// over. Once only one writer is matched and the followed learner has been
// silent for longer, it is gone (a learner restarted after a crash): the
// newest held sample is adopted and its learner followed from then on. A
// writer whose samples are invalid for this actor (a learner of the same run
// name but another config, heard within `silence`) does not count as matched:
// such a learner, a mistake or a rogue, must not keep a restarted learner from
// its actors (found by bench/soak.sh).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>

#include "runtime/training/fragment_codec.h"
#include "runtime/transport/messages.h"

namespace swarmrl::process {

enum class WeightsVerdict { use, invalid, backwards, other_learner };
const char* verdict_name(WeightsVerdict verdict);

class LearnerFollower {
 public:
  using Clock = std::chrono::steady_clock;
  LearnerFollower(RunIdentity identity, std::int64_t num_params, Clock::duration silence);

  // Judges one sample. `matched_learners`: weights writers matched now. On
  // `use` the caller acts on `w`; on `other_learner` it is held (moved from).
  WeightsVerdict offer(transport::PolicyWeights& w, int matched_learners, Clock::time_point now);
  // The held sample of another learner once the followed one is gone, else
  // nothing. Call when no new sample arrived: a restarted learner publishes
  // its weights once and then waits for fragments.
  std::optional<transport::PolicyWeights> take_over(int matched_learners, Clock::time_point now);

  // 0 until a sample was used.
  std::uint64_t followed() const { return followed_; }
  std::uint64_t dropped() const { return dropped_; }
  std::uint64_t other_learner() const { return other_learner_; }

 private:
  bool valid(const transport::PolicyWeights& w) const;
  void follow(const transport::PolicyWeights& w, Clock::time_point now);
  bool followed_gone(int matched_learners, Clock::time_point now) const;
  void note_invalid(std::uint64_t learner_id, Clock::time_point now);
  static constexpr std::size_t kMaxInvalidLearners = 64;

  RunIdentity identity_;
  std::int64_t num_params_;
  Clock::duration silence_;
  Clock::time_point last_heard_{};
  std::uint64_t followed_ = 0;
  std::uint64_t last_version_ = 0;
  std::optional<transport::PolicyWeights> held_;
  // Learners of this run name whose samples were invalid, when last heard.
  std::map<std::uint64_t, Clock::time_point> invalid_learners_;
  std::uint64_t dropped_ = 0;
  std::uint64_t other_learner_ = 0;
};

}  // namespace swarmrl::process
