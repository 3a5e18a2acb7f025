// The weights a process acts on: the learner's `weights` topic of one run,
// each sample judged by a LearnerFollower (which learner, which samples), and
// one line on stderr when the followed learner changes, a second learner
// speaks or a sample is dropped. An actor follows its own run; a UAV of a
// fielded mission can follow a training run to fly the policy being trained.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "runtime/process/said_once.h"
#include "runtime/training/fragment_codec.h"
#include "runtime/training/learner_follower.h"
#include "runtime/transport/transport.h"

namespace swarmrl::process {

class WeightsSubscription {
 public:
  // `who` starts each line ("swarmrl actor 3"); the reader is in partition
  // identity.run_id. A learner is gone once its participant's lease (twice
  // transport.liveliness_lease_s) has run out.
  WeightsSubscription(transport::Transport& transport, const RunIdentity& identity,
                      std::int64_t num_params, std::string who);

  // The newest sample to act on that arrived within `timeout`, if any.
  std::optional<transport::PolicyWeights> poll(std::chrono::milliseconds timeout);

  const LearnerFollower& follower() const { return follower_; }
  // The newest policy version used so far (0: none).
  std::uint64_t latest_seen() const { return latest_seen_; }
  // One line with the dropped and ignored counts, if there were any.
  void report_drops() const;

 private:
  std::string who_;
  std::string run_;
  std::unique_ptr<transport::Reader<transport::PolicyWeights>> reader_;
  LearnerFollower follower_;
  std::uint64_t latest_seen_ = 0;
  SaidOnce<std::uint64_t> logged_other_learners_;
  SaidOnce<std::pair<std::uint64_t, int>> logged_drops_;  // (sender, verdict)
  transport::PolicyWeights scratch_;
};

}  // namespace swarmrl::process
