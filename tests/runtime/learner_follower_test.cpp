// LearnerFollower without DDS: which weights an actor acts on, which learner
// it follows, and when it lets a learner that is gone be replaced.
#include "runtime/training/learner_follower.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace swarmrl::process {
namespace {

using namespace std::chrono_literals;
using Clock = LearnerFollower::Clock;

const RunIdentity kRun{"run", 77};
constexpr std::uint64_t kFirst = 0xF1, kSecond = 0x5EC;
constexpr std::int64_t kParams = 6;
constexpr auto kSilence = 10s;

transport::PolicyWeights weights(std::uint64_t learner, std::uint64_t version, float value = 0.5f) {
  transport::PolicyWeights w;
  w.run_id = kRun.run_id;
  w.config_hash = kRun.config_hash;
  w.learner_id = learner;
  w.policy_version = version;
  w.params.assign(kParams, value);
  w.checksum = weights_checksum(w.params);
  return w;
}

class LearnerFollowerTest : public ::testing::Test {
 protected:
  WeightsVerdict offer(transport::PolicyWeights w, int matched) {
    return follower_.offer(w, matched, now_);
  }
  LearnerFollower follower_{kRun, kParams, kSilence};
  Clock::time_point now_ = Clock::now();
};

TEST_F(LearnerFollowerTest, FollowsTheFirstLearnerWhoseWeightsItUses) {
  EXPECT_EQ(follower_.followed(), 0u);
  EXPECT_EQ(offer(weights(kFirst, 0), 1), WeightsVerdict::use);
  EXPECT_EQ(follower_.followed(), kFirst);
  EXPECT_EQ(offer(weights(kFirst, 1), 1), WeightsVerdict::use);
  EXPECT_EQ(offer(weights(kFirst, 1), 1), WeightsVerdict::use);  // the final weights, republished
}

TEST_F(LearnerFollowerTest, EachInvalidSampleIsDroppedAndCounted) {
  auto foreign = weights(kFirst, 0);
  foreign.run_id = "other";
  auto config = weights(kFirst, 0);
  config.config_hash ^= 1;
  auto size = weights(kFirst, 0);
  size.params.push_back(0.f);
  size.checksum = weights_checksum(size.params);
  auto nan = weights(kFirst, 0);
  nan.params[3] = std::nanf("");
  nan.checksum = weights_checksum(nan.params);  // consistent, still refused
  auto inf = weights(kFirst, 0, INFINITY);
  auto checksum = weights(kFirst, 0);
  checksum.checksum ^= 1;
  auto anonymous = weights(0, 0);
  int n = 0;
  for (const auto& w : {foreign, config, size, nan, inf, checksum, anonymous}) {
    EXPECT_EQ(offer(w, 1), WeightsVerdict::invalid) << "sample " << n;
    ++n;
  }
  EXPECT_EQ(follower_.dropped(), 7u);
  EXPECT_EQ(follower_.followed(), 0u);  // none of them chose a learner
}

TEST_F(LearnerFollowerTest, AVersionGoingBackwardsIsDropped) {
  ASSERT_EQ(offer(weights(kFirst, 5), 1), WeightsVerdict::use);
  EXPECT_EQ(offer(weights(kFirst, 4), 1), WeightsVerdict::backwards);
  EXPECT_EQ(follower_.dropped(), 1u);
  EXPECT_EQ(offer(weights(kFirst, 6), 1), WeightsVerdict::use);
}

TEST_F(LearnerFollowerTest, ASecondLearnerWhileTheFirstIsAliveIsIgnored) {
  ASSERT_EQ(offer(weights(kFirst, 3), 2), WeightsVerdict::use);
  now_ += 30s;  // long silence, but both writers are matched: the first is alive
  EXPECT_EQ(offer(weights(kSecond, 0), 2), WeightsVerdict::other_learner);
  EXPECT_EQ(offer(weights(kSecond, 9), 2), WeightsVerdict::other_learner);
  EXPECT_EQ(follower_.followed(), kFirst);
  EXPECT_EQ(follower_.other_learner(), 2u);
  EXPECT_FALSE(follower_.take_over(2, now_));
  EXPECT_EQ(offer(weights(kFirst, 4), 2), WeightsVerdict::use);
}

TEST_F(LearnerFollowerTest, ASecondLearnerThatQuitsDoesNotTakeOverARecentlyHeardFirst) {
  ASSERT_EQ(offer(weights(kFirst, 3), 2), WeightsVerdict::use);
  EXPECT_EQ(offer(weights(kSecond, 0), 2), WeightsVerdict::other_learner);
  now_ += 2s;  // the second left (one writer matched), the first spoke 2 s ago
  EXPECT_FALSE(follower_.take_over(1, now_));
  EXPECT_EQ(follower_.followed(), kFirst);
}

TEST_F(LearnerFollowerTest, ARestartedLearnerIsAdoptedOnceTheFirstIsGone) {
  ASSERT_EQ(offer(weights(kFirst, 3), 1), WeightsVerdict::use);
  now_ += 1s;  // the first was killed; its writer is still matched (lease)
  EXPECT_EQ(offer(weights(kSecond, 2), 2), WeightsVerdict::other_learner);
  EXPECT_FALSE(follower_.take_over(2, now_));
  now_ += kSilence;  // the lease ran out: only the new learner's writer is left
  const auto adopted = follower_.take_over(1, now_);
  ASSERT_TRUE(adopted);
  EXPECT_EQ(adopted->learner_id, kSecond);
  EXPECT_EQ(adopted->policy_version, 2u);  // older than the first's 3: a new learner's own count
  EXPECT_EQ(follower_.followed(), kSecond);
  EXPECT_EQ(offer(weights(kFirst, 4), 2), WeightsVerdict::other_learner);
}

// Issue 30 (found by the soak): a learner of the same run name but another
// config publishes weights this actor cannot use. Its writer is matched, but
// it must not keep the restarted learner from the actors.
TEST_F(LearnerFollowerTest, ALearnerOfAnotherConfigDoesNotBlockTheTakeOver) {
  constexpr std::uint64_t kRogue = 0xBAD;
  ASSERT_EQ(offer(weights(kFirst, 3), 2), WeightsVerdict::use);
  auto rogue = weights(kRogue, 7);
  rogue.config_hash ^= 1;
  now_ += 1s;  // the first was killed; the restarted learner and the rogue publish
  EXPECT_EQ(offer(rogue, 3), WeightsVerdict::invalid);
  EXPECT_EQ(offer(weights(kSecond, 2), 3), WeightsVerdict::other_learner);
  EXPECT_FALSE(follower_.take_over(3, now_)) << "the first's writer is still matched (lease)";
  now_ += kSilence;
  EXPECT_EQ(offer(rogue, 2), WeightsVerdict::invalid);
  const auto adopted = follower_.take_over(2, now_);  // the restarted learner and the rogue
  ASSERT_TRUE(adopted);
  EXPECT_EQ(adopted->learner_id, kSecond);
  // A second learner of this config still counts: two valid ones, no take-over.
  LearnerFollower other{kRun, kParams, kSilence};
  auto first = weights(kFirst, 3);
  ASSERT_EQ(other.offer(first, 1, now_), WeightsVerdict::use);
  auto second = weights(kSecond, 1);
  EXPECT_EQ(other.offer(second, 2, now_), WeightsVerdict::other_learner);
  EXPECT_FALSE(other.take_over(2, now_ + 2 * kSilence));
}

TEST_F(LearnerFollowerTest, ANewSampleOfTheOnlyLearnerLeftIsUsedAtOnce) {
  ASSERT_EQ(offer(weights(kFirst, 3), 1), WeightsVerdict::use);
  now_ += kSilence + 1s;
  EXPECT_EQ(offer(weights(kSecond, 0), 1), WeightsVerdict::use);
  EXPECT_EQ(follower_.followed(), kSecond);
}

}  // namespace
}  // namespace swarmrl::process
