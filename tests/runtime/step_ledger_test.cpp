#include "runtime/training/step_ledger.h"

#include <gtest/gtest.h>

namespace swarmrl::process {
namespace {

constexpr std::uint64_t kA = 0xa;
constexpr std::uint64_t kB = 0xb;

// Every step below a sender's heard_until is received or lost, and every
// received one trained, dropped or pending.
void expect_balanced(const StepLedger& l) {
  const auto& c = l.counts();
  std::int64_t heard = 0;
  const pb::StepLedger p = l.to_proto();
  for (const auto& s : p.senders()) heard += s.heard_until();
  EXPECT_EQ(heard, c.received + c.lost_in_transit + c.lost_before_heard + c.lost_in_restart);
  EXPECT_EQ(c.received, c.trained + c.dropped_stale + c.dropped_other_learner + c.pending());
  EXPECT_GE(c.pending(), 0);
}

TEST(StepLedger, CountsEachFragmentsFateAndTheGapsBetweenFragments) {
  StepLedger l;
  ASSERT_TRUE(l.heard(kA, 0, 0, 100));
  l.trained(100);
  ASSERT_TRUE(l.heard(kA, 0, 100, 100));
  l.stale(100);
  ASSERT_TRUE(l.heard(kA, 0, 300, 100));  // 200..300 never came
  ASSERT_TRUE(l.heard(kB, 1, 50, 100));   // its first 50 went before it was heard
  l.other_learner(kB, 1, 150, 20);
  const auto& c = l.counts();
  EXPECT_EQ(c.received, 420);
  EXPECT_EQ(c.trained, 100);
  EXPECT_EQ(c.dropped_stale, 100);
  EXPECT_EQ(c.dropped_other_learner, 20);
  EXPECT_EQ(c.pending(), 200);
  EXPECT_EQ(c.lost_in_transit, 100);
  EXPECT_EQ(c.lost_before_heard, 50);
  expect_balanced(l);
}

TEST(StepLedger, AFragmentAlreadyAccountedForIsADuplicate) {
  StepLedger l;
  ASSERT_TRUE(l.heard(kA, 0, 0, 100));
  EXPECT_FALSE(l.heard(kA, 0, 0, 100));
  EXPECT_FALSE(l.heard(kA, 0, 50, 100));
  EXPECT_EQ(l.counts().received, 100);
  EXPECT_EQ(l.counts().dropped_duplicate, 200);
  expect_balanced(l);
}

TEST(StepLedger, AResumedLearnerLosesWhatItsPredecessorHeldAndCountsTheGapsAfter) {
  StepLedger before;
  ASSERT_TRUE(before.heard(kA, 0, 0, 100));
  before.trained(100);
  ASSERT_TRUE(before.heard(kA, 0, 100, 40));  // pending in the checkpoint
  const pb::StepLedger saved = before.to_proto();

  StepLedger after = StepLedger::resumed(saved);
  EXPECT_EQ(after.counts().pending(), 0);
  EXPECT_EQ(after.counts().lost_in_restart, 40);
  EXPECT_EQ(after.counts().trained, 100);
  // The predecessor went on past its checkpoint, then was killed: what the
  // sender published meanwhile is the first gap this learner sees of it.
  ASSERT_TRUE(after.heard(kA, 0, 400, 100));
  EXPECT_EQ(after.counts().lost_before_heard, 260);
  ASSERT_TRUE(after.heard(kA, 0, 550, 10));
  EXPECT_EQ(after.counts().lost_in_transit, 50);
  expect_balanced(after);
}

TEST(StepLedger, ForgetsTheLeastRecentlyHeardSenderBeyondItsBound) {
  StepLedger l;
  for (std::uint64_t i = 0; i < StepLedger::kMaxSenders; ++i) ASSERT_TRUE(l.heard(i, 0, 0, 1));
  ASSERT_TRUE(l.heard(0, 0, 1, 1));  // sender 0 heard again: 1 is now the oldest
  ASSERT_TRUE(l.heard(StepLedger::kMaxSenders, 0, 0, 1));
  EXPECT_EQ(l.counts().senders_forgotten, 1);
  const auto p = l.to_proto();
  EXPECT_EQ(static_cast<std::size_t>(p.senders_size()), StepLedger::kMaxSenders);
  for (const auto& s : p.senders()) EXPECT_NE(s.incarnation(), 1u);
}

}  // namespace
}  // namespace swarmrl::process
