// BestCheckpointRule: which iteration becomes best.ckpt, by hand-made
// episode sequences.
#include "learner/best_checkpoint.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace swarmrl::learner {
namespace {

EpisodeStats episode(double ret, bool complete) { return {ret, 0, complete, 0.0}; }

TEST(BestCheckpointRule, RewardAndCoverageDisagreeOnTheSameEpisodes) {
  // Iteration 1: high return, no mission complete; iteration 2: the reverse.
  BestCheckpointRule reward(pb::EPISODE_REWARD_MEAN, 2), coverage(pb::FULL_COVERAGE_RATE, 2);
  for (auto* rule : {&reward, &coverage}) {
    rule->add(episode(500, false));
    rule->add(episode(300, false));
  }
  EXPECT_TRUE(reward.update());
  EXPECT_TRUE(coverage.update());  // the first full window
  EXPECT_DOUBLE_EQ(reward.best_score(), 400.0);
  EXPECT_DOUBLE_EQ(coverage.best_score(), 0.0);
  for (auto* rule : {&reward, &coverage}) {
    rule->add(episode(100, true));
    rule->add(episode(-100, false));
  }
  EXPECT_FALSE(reward.update());   // mean 0 < 400
  EXPECT_TRUE(coverage.update());  // 0.5 > 0
  EXPECT_DOUBLE_EQ(reward.best_score(), 400.0);
  EXPECT_DOUBLE_EQ(coverage.best_score(), 0.5);
}

TEST(BestCheckpointRule, ALongWindowIsNotWonByOneLuckyIteration) {
  // Missions complete out of 4 per iteration: 2, 2, 4 (lucky), 2, 3, 3, 3.
  // One iteration's window crowns the lucky iteration 3; a window of three
  // iterations the policy that is good three times running (ties: later).
  const int complete[7] = {2, 2, 4, 2, 3, 3, 3};
  BestCheckpointRule one(pb::FULL_COVERAGE_RATE, 4), three(pb::FULL_COVERAGE_RATE, 12);
  int one_best = 0, three_best = 0;
  for (int it = 1; it <= 7; ++it) {
    for (auto* rule : {&one, &three}) {
      for (int m = 0; m < 4; ++m) rule->add(episode(0, m < complete[it - 1]));
    }
    if (one.update()) one_best = it;
    if (three.update()) three_best = it;
  }
  EXPECT_EQ(one_best, 3);
  EXPECT_DOUBLE_EQ(one.best_score(), 1.0);
  EXPECT_EQ(three_best, 7);
  EXPECT_DOUBLE_EQ(three.best_score(), 0.75);
}

TEST(BestCheckpointRule, TheFirstFullWindowReplacesThePartialOnes) {
  BestCheckpointRule rule(pb::EPISODE_REWARD_MEAN, 3);
  rule.add(episode(900, false));  // one lucky early episode
  EXPECT_TRUE(rule.update());
  EXPECT_DOUBLE_EQ(rule.best_score(), 900.0);
  rule.add(episode(0, false));
  EXPECT_FALSE(rule.update());  // partial 450 < partial 900
  rule.add(episode(0, false));
  EXPECT_TRUE(rule.update());  // full 300 replaces the partial 900
  EXPECT_DOUBLE_EQ(rule.best_score(), 300.0);
  rule.add(episode(0, false));  // window 0, 0, 0
  EXPECT_FALSE(rule.update());
}

TEST(BestCheckpointRule, TiesGoToTheLaterPolicy) {
  BestCheckpointRule rule(pb::FULL_COVERAGE_RATE, 1);
  rule.add(episode(0, true));
  EXPECT_TRUE(rule.update());
  rule.add(episode(0, true));
  EXPECT_TRUE(rule.update());
  rule.add(episode(0, false));
  EXPECT_FALSE(rule.update());
}

TEST(BestCheckpointRule, AfterAResumePartialWindowsDoNotCompete) {
  BestCheckpointRule rule(pb::FULL_COVERAGE_RATE, 2);
  rule.restore(0.75);
  EXPECT_FALSE(rule.update());  // no episode yet
  rule.add(episode(0, true));
  EXPECT_FALSE(rule.update());  // partial 1.0 does not beat the resumed full 0.75
  rule.add(episode(0, false));
  EXPECT_FALSE(rule.update());  // full 0.5 < 0.75
  rule.add(episode(0, true));
  EXPECT_FALSE(rule.update());  // 0.5
  rule.add(episode(0, true));
  EXPECT_TRUE(rule.update());  // 1.0
  EXPECT_DOUBLE_EQ(rule.best_score(), 1.0);
}

TEST(BestCheckpointRule, RefusesAnEmptyWindow) {
  EXPECT_THROW(BestCheckpointRule(pb::EPISODE_REWARD_MEAN, 0), std::invalid_argument);
}

}  // namespace
}  // namespace swarmrl::learner
