#include "runtime/training/batch_assembler.h"

#include <gtest/gtest.h>

namespace swarmrl::process {
namespace {

learner::TrajectoryFragment fragment(int actor, std::int64_t seq, std::int64_t version, int transitions = 10) {
  learner::TrajectoryFragment f;
  f.actor_id = actor;
  f.sequence = seq;
  f.policy_version = version;
  f.actions.assign(static_cast<std::size_t>(transitions), 0);
  return f;
}

TEST(BatchAssemblerTest, QuotaCoversTheBatchWithEveryUavAlive) {
  EXPECT_EQ(fragments_per_actor(4000, 2, 8, 50, 2), 3);  // 800 per fragment, 1600 per round
  EXPECT_EQ(fragments_per_actor(200, 2, 2, 25, 2), 1);
  EXPECT_EQ(fragments_per_actor(1, 4, 1, 1, 1), 1);
  // ppo.count_steps_by ENV_STEPS: 400 env steps per fragment, 800 per round.
  EXPECT_EQ(fragments_per_actor(4000, 2, 8, 50, 1), 5);
}

TEST(BatchAssemblerTest, SyncWaitsForTheQuotaOfEveryExpectedActorAndOrdersTheBatch) {
  BatchAssembler a({.sync = true, .fragments_per_actor = 2, .train_batch_size = 40, .max_policy_lag = 2});
  a.begin(5, {0, 1});
  EXPECT_TRUE(a.offer(fragment(1, 7, 5)));
  EXPECT_TRUE(a.offer(fragment(0, 3, 5)));
  EXPECT_TRUE(a.offer(fragment(1, 8, 5)));
  EXPECT_FALSE(a.complete());
  EXPECT_FALSE(a.offer(fragment(0, 2, 4)));  // stale version
  EXPECT_TRUE(a.offer(fragment(0, 4, 5)));
  EXPECT_TRUE(a.complete());
  EXPECT_FALSE(a.offer(fragment(0, 5, 5)));  // beyond the quota
  VersionDiff diff;
  const auto batch = a.take_batch(diff);
  ASSERT_EQ(batch.size(), 4u);
  EXPECT_EQ(batch[0].actor_id, 0);
  EXPECT_EQ(batch[0].sequence, 3);
  EXPECT_EQ(batch[1].sequence, 4);
  EXPECT_EQ(batch[2].actor_id, 1);
  EXPECT_EQ(batch[3].sequence, 8);
  EXPECT_EQ(diff.max, 0);
}

TEST(BatchAssemblerTest, SyncCompletesFromTheOthersWhenAnActorIsLost) {
  BatchAssembler a({.sync = true, .fragments_per_actor = 1, .train_batch_size = 40, .max_policy_lag = 2});
  a.begin(1, {0, 1, 2});
  EXPECT_TRUE(a.offer(fragment(0, 0, 1)));
  EXPECT_TRUE(a.offer(fragment(2, 0, 1)));
  EXPECT_FALSE(a.complete());
  a.actor_lost(1);
  EXPECT_TRUE(a.complete());
}

TEST(BatchAssemblerTest, SyncAddsARejoinedActorThatDeliversTheCurrentVersion) {
  BatchAssembler a({.sync = true, .fragments_per_actor = 1, .train_batch_size = 40, .max_policy_lag = 2});
  a.begin(3, {0});
  EXPECT_TRUE(a.offer(fragment(1, 0, 3)));
  EXPECT_EQ(a.expected(), (std::set<int>{0, 1}));
  EXPECT_FALSE(a.complete());
  EXPECT_TRUE(a.offer(fragment(0, 9, 3)));
  EXPECT_TRUE(a.complete());
}

TEST(BatchAssemblerTest, AsyncTakesFragmentsUpToMaxLagAndReportsVersionDiffs) {
  BatchAssembler a({.sync = false, .fragments_per_actor = 1, .train_batch_size = 30, .max_policy_lag = 2});
  a.begin(10, {});
  EXPECT_FALSE(a.offer(fragment(0, 0, 7)));   // 3 versions old
  EXPECT_FALSE(a.offer(fragment(0, 1, 11)));  // from the future
  EXPECT_TRUE(a.offer(fragment(0, 2, 8)));
  EXPECT_TRUE(a.offer(fragment(1, 0, 10)));
  EXPECT_FALSE(a.complete());
  EXPECT_TRUE(a.offer(fragment(1, 1, 9)));
  EXPECT_TRUE(a.complete());
  VersionDiff diff;
  const auto batch = a.take_batch(diff);
  EXPECT_EQ(batch.size(), 3u);
  EXPECT_EQ(diff.min, 0);
  EXPECT_EQ(diff.max, 2);
  EXPECT_DOUBLE_EQ(diff.avg, 1.0);
}

TEST(BatchAssemblerTest, AsyncKeepsLeftoversThatAreStillFreshEnough) {
  BatchAssembler a({.sync = false, .fragments_per_actor = 1, .train_batch_size = 100, .max_policy_lag = 1});
  a.begin(4, {});
  EXPECT_TRUE(a.offer(fragment(0, 0, 4)));
  EXPECT_TRUE(a.offer(fragment(0, 1, 3)));
  EXPECT_TRUE(a.offer(fragment(1, 0, 3, 7)));
  // The version-3 fragments are now 2 old: dropped, and their steps reported
  // so that the learner's step ledger counts them as stale.
  EXPECT_EQ(a.begin(5, {}), 17);
  EXPECT_EQ(a.transitions(), 10);
  EXPECT_EQ(a.begin(5, {}), 0);
}

}  // namespace
}  // namespace swarmrl::process
