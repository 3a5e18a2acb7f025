// learner::TrajectoryFragment: push() appends one transition to every field
// in step, a segment end sets exactly its flag (bootstrap only when
// truncated), reserve makes room, clear empties transitions and episodes.
#include "learner/fragment.h"

#include <gtest/gtest.h>

#include <vector>

namespace swarmrl::learner {
namespace {

TrajectoryFragment empty(int obs_size, int num_actions) {
  TrajectoryFragment f;
  f.obs_size = obs_size;
  f.num_actions = num_actions;
  return f;
}

TEST(Fragment, PushAppendsOneTransitionToEveryField) {
  TrajectoryFragment f = empty(3, 2);
  const float obs0[3] = {1, 2, 3}, obs1[3] = {4, 5, 6};
  const float logits0[2] = {0.5f, -0.5f}, logits1[2] = {2, 3};
  f.push(obs0, 1, 0.25f, -0.7f, logits0, 0.125f, false, false, 9.0f);
  EXPECT_EQ(f.size(), 1u);
  f.push(obs1, 0, -1.0f, -0.1f, logits1, 0.75f, false, true, 4.5f);
  EXPECT_EQ(f.size(), 2u);
  EXPECT_EQ(f.obs, (std::vector<float>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(f.actions, (std::vector<std::int32_t>{1, 0}));
  EXPECT_EQ(f.rewards, (std::vector<float>{0.25f, -1.0f}));
  EXPECT_EQ(f.logp, (std::vector<float>{-0.7f, -0.1f}));
  EXPECT_EQ(f.logits, (std::vector<float>{0.5f, -0.5f, 2, 3}));
  EXPECT_EQ(f.values, (std::vector<float>{0.125f, 0.75f}));
}

TEST(Fragment, SegmentEndsSetTheirFlagAndBootstrapOnlyWhenTruncated) {
  TrajectoryFragment f = empty(1, 1);
  const float o = 0, l = 0;
  f.push(&o, 0, 0, 0, &l, 0, false, false, 3.0f);  // inside a segment
  f.push(&o, 0, 0, 0, &l, 0, true, false, 3.0f);   // episode ended
  f.push(&o, 0, 0, 0, &l, 0, false, true, 3.0f);   // cut: bootstrap
  EXPECT_EQ(f.terminated, (std::vector<std::uint8_t>{0, 1, 0}));
  EXPECT_EQ(f.truncated, (std::vector<std::uint8_t>{0, 0, 1}));
  // The bootstrap value is kept only where it is used.
  EXPECT_EQ(f.bootstrap_values, (std::vector<float>{0, 0, 3.0f}));
}

TEST(Fragment, SizesFollowTheRowWidths) {
  TrajectoryFragment f = empty(4, 5);
  const std::vector<float> obs(4, 1.0f), logits(5, 0.0f);
  for (int t = 0; t < 7; ++t) f.push(obs.data(), t % 5, 0, 0, logits.data(), 0, false, t == 6, 0);
  EXPECT_EQ(f.size(), 7u);
  EXPECT_EQ(f.obs.size(), 7u * 4);
  EXPECT_EQ(f.logits.size(), 7u * 5);
  for (const std::size_t n : {f.rewards.size(), f.logp.size(), f.values.size(), f.terminated.size(),
                              f.truncated.size(), f.bootstrap_values.size()}) {
    EXPECT_EQ(n, 7u);
  }
}

TEST(Fragment, ReserveMakesRoomForTheTransitions) {
  TrajectoryFragment f = empty(6, 4);
  f.reserve(10);
  EXPECT_GE(f.obs.capacity(), 60u);
  EXPECT_GE(f.logits.capacity(), 40u);
  EXPECT_GE(f.actions.capacity(), 10u);
  EXPECT_GE(f.bootstrap_values.capacity(), 10u);
  const float* obs_storage = f.obs.data();
  const std::vector<float> obs(6, 0.0f), logits(4, 0.0f);
  for (int t = 0; t < 10; ++t) f.push(obs.data(), 0, 0, 0, logits.data(), 0, false, t == 9, 0);
  EXPECT_EQ(f.obs.data(), obs_storage) << "pushing the reserved transitions reallocated";
  EXPECT_EQ(f.size(), 10u);
}

TEST(Fragment, ClearEmptiesTransitionsAndEpisodesButKeepsTheShape) {
  TrajectoryFragment f = empty(2, 3);
  f.policy_version = 5;
  f.actor_id = 1;
  f.env_steps = 40;
  const float obs[2] = {1, 2}, logits[3] = {0, 0, 0};
  f.push(obs, 2, 1, -1, logits, 0, true, false, 0);
  f.episodes.push_back({3.5, 12, true, 1.0});
  f.clear();
  EXPECT_EQ(f.size(), 0u);
  EXPECT_TRUE(f.obs.empty());
  EXPECT_TRUE(f.logits.empty());
  EXPECT_TRUE(f.terminated.empty());
  EXPECT_TRUE(f.bootstrap_values.empty());
  EXPECT_TRUE(f.episodes.empty());
  EXPECT_EQ(f.env_steps, 0);
  EXPECT_EQ(f.obs_size, 2);
  EXPECT_EQ(f.num_actions, 3);
  EXPECT_EQ(f.policy_version, 5);
}

}  // namespace
}  // namespace swarmrl::learner
