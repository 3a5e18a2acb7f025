#include "runtime/process/fragment_codec.h"

#include <gtest/gtest.h>

#include <cmath>

#include "env/scenario.h"
#include "tests/common/fragment_builder.h"

namespace swarmrl::process {
namespace {

const RunIdentity kRun{"run", 99};
constexpr std::uint64_t kLearner = 0x1EA7;

// The message an actor following kLearner sends.
transport::TrajectoryFragment message_of(const learner::TrajectoryFragment& f) {
  auto m = to_message(f, kRun);
  m.learner_id = kLearner;
  return m;
}

// Two transitions of 3 observations and 4 actions, the last truncated.
learner::TrajectoryFragment sample() {
  return testing::learner_fragment(
      {.policy_version = 4, .actor_id = 2, .sequence = 6, .obs_size = 3, .num_actions = 4}, 2,
      {{12.5, 30, true, 0.95, 1, 20, 15, 30, 6}});
}

TEST(FragmentCodecTest, RoundTripsThroughTheMessage) {
  const auto f = sample();
  auto m = to_message(f, kRun);
  EXPECT_EQ(m.run_id, "run");
  EXPECT_EQ(m.config_hash, 99u);
  const auto g = to_learner(std::move(m));
  EXPECT_EQ(g.policy_version, f.policy_version);
  EXPECT_EQ(g.actor_id, f.actor_id);
  EXPECT_EQ(g.sequence, f.sequence);
  EXPECT_EQ(g.obs, f.obs);
  EXPECT_EQ(g.actions, f.actions);
  EXPECT_EQ(g.logits, f.logits);
  EXPECT_EQ(g.truncated, f.truncated);
  EXPECT_EQ(g.bootstrap_values, f.bootstrap_values);
  ASSERT_EQ(g.episodes.size(), 1u);
  EXPECT_EQ(g.episodes[0].length, 30);
  EXPECT_TRUE(g.episodes[0].complete);
  EXPECT_DOUBLE_EQ(g.episodes[0].coverage, 0.95);
  EXPECT_EQ(g.episodes[0].crashed_uavs, 1);
  EXPECT_EQ(g.episodes[0].moves_bad, 20);
  EXPECT_EQ(g.episodes[0].cross_bad, 15);
  EXPECT_EQ(g.episodes[0].moves_good, 30);
  EXPECT_EQ(g.episodes[0].cross_good, 6);
}

TEST(FragmentCodecTest, ValidatorAcceptsAGoodFragment) {
  const FragmentValidator v(kRun, kLearner, 3, 4);
  EXPECT_EQ(v.check(message_of(sample())), FragmentFault::none);
}

TEST(FragmentCodecTest, ValidatorNamesEachFault) {
  const FragmentValidator v(kRun, kLearner, 3, 4);
  auto m = message_of(sample());
  auto foreign = m;
  foreign.run_id = "other";
  EXPECT_EQ(v.check(foreign), FragmentFault::foreign_run);
  auto hash = m;
  hash.config_hash = 1;
  EXPECT_EQ(v.check(hash), FragmentFault::config_hash);
  auto second_learner = m;
  second_learner.learner_id = kLearner + 1;
  EXPECT_EQ(v.check(second_learner), FragmentFault::other_learner);
  auto no_learner = m;  // sampled before any weights: never sent by an actor
  no_learner.learner_id = 0;
  EXPECT_EQ(v.check(no_learner), FragmentFault::other_learner);
  auto obs = m;
  obs.obs.pop_back();
  EXPECT_EQ(v.check(obs), FragmentFault::bad_shape);
  auto action = m;
  action.actions[0] = 4;
  EXPECT_EQ(v.check(action), FragmentFault::bad_shape);
  auto negative = m;
  negative.actions[1] = -1;
  EXPECT_EQ(v.check(negative), FragmentFault::bad_shape);
  auto open_end = m;
  open_end.truncated.back() = 0;
  EXPECT_EQ(v.check(open_end), FragmentFault::bad_shape);
  auto crashes = m;  // one count per finished episode
  crashes.episode_crashed_uavs.push_back(0);
  EXPECT_EQ(v.check(crashes), FragmentFault::bad_shape);
  auto too_many = m;
  too_many.episode_crashed_uavs[0] = env::kMaxUavs + 1;  // a mission has at most kMaxUavs
  EXPECT_EQ(v.check(too_many), FragmentFault::bad_shape);
  auto moves = m;  // one count of moves per finished episode
  moves.episode_moves_good.push_back(0);
  EXPECT_EQ(v.check(moves), FragmentFault::bad_shape);
  auto more_cross = m;  // more crosswind moves than moves
  more_cross.episode_cross_bad[0] = 21;
  EXPECT_EQ(v.check(more_cross), FragmentFault::bad_shape);
  auto negative_cross = m;
  negative_cross.episode_cross_good[0] = -1;
  EXPECT_EQ(v.check(negative_cross), FragmentFault::bad_shape);
  auto empty = m;
  empty.actions.clear();
  EXPECT_EQ(v.check(empty), FragmentFault::bad_shape);
  auto nan = m;
  nan.values[0] = std::nanf("");
  EXPECT_EQ(v.check(nan), FragmentFault::non_finite);
  auto inf = m;
  inf.obs[1] = INFINITY;
  EXPECT_EQ(v.check(inf), FragmentFault::non_finite);
  auto reward = m;
  reward.rewards[1] = -INFINITY;
  EXPECT_EQ(v.check(reward), FragmentFault::non_finite);
  auto logp = m;
  logp.logp[0] = std::nanf("");
  EXPECT_EQ(v.check(logp), FragmentFault::non_finite);
}

TEST(FragmentCodecTest, DropCountsAddUp) {
  DropCounts d;
  d.count(FragmentFault::foreign_run);
  d.count(FragmentFault::non_finite);
  d.count(FragmentFault::none);
  d.count(FragmentFault::other_learner);
  ++d.stale;
  EXPECT_EQ(d.foreign_run, 1u);
  EXPECT_EQ(d.non_finite, 1u);
  EXPECT_EQ(d.other_learner, 1u);
  EXPECT_EQ(d.total(), 4u);
  learner::TransportMetrics t;
  d.report(t);
  EXPECT_EQ(t.dropped.foreign_run, 1u);
  EXPECT_EQ(t.dropped.non_finite, 1u);
  EXPECT_EQ(t.dropped.other_learner, 1u);
  EXPECT_EQ(t.dropped.stale, 1u);
  EXPECT_EQ(t.dropped.config_hash + t.dropped.bad_shape, 0u);
}

TEST(FragmentCodecTest, WeightsChecksumSeesEveryBit) {
  std::vector<float> w{1.f, 2.f, 3.f};
  const auto a = weights_checksum(w);
  EXPECT_EQ(a, weights_checksum(w));
  w[2] = std::nextafter(3.f, 4.f);
  EXPECT_NE(a, weights_checksum(w));
}

}  // namespace
}  // namespace swarmrl::process
