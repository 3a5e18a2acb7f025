#include "fragment_codec.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmrl::process {
namespace {

const RunIdentity kRun{"run", 99};

learner::TrajectoryFragment sample() {
  learner::TrajectoryFragment f;
  f.policy_version = 4;
  f.actor_id = 2;
  f.sequence = 6;
  f.obs_size = 3;
  f.num_actions = 4;
  f.env_steps = 2;
  const float obs[3] = {1, 2, 3};
  const float logits[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  f.push(obs, 1, 0.5f, -1.2f, logits, 0.3f, false, false, 0.f);
  f.push(obs, 3, -1.f, -1.1f, logits, 0.2f, false, true, 0.7f);
  f.episodes.push_back({12.5, 30, true, 0.95});
  return f;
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
}

TEST(FragmentCodecTest, ValidatorAcceptsAGoodFragment) {
  const FragmentValidator v(kRun, 3, 4);
  EXPECT_EQ(v.check(to_message(sample(), kRun)), FragmentFault::none);
}

TEST(FragmentCodecTest, ValidatorNamesEachFault) {
  const FragmentValidator v(kRun, 3, 4);
  auto m = to_message(sample(), kRun);
  auto foreign = m;
  foreign.run_id = "other";
  EXPECT_EQ(v.check(foreign), FragmentFault::foreign_run);
  auto hash = m;
  hash.config_hash = 1;
  EXPECT_EQ(v.check(hash), FragmentFault::config_hash);
  auto obs = m;
  obs.obs.pop_back();
  EXPECT_EQ(v.check(obs), FragmentFault::bad_shape);
  auto action = m;
  action.actions[0] = 4;
  EXPECT_EQ(v.check(action), FragmentFault::bad_shape);
  auto open_end = m;
  open_end.truncated.back() = 0;
  EXPECT_EQ(v.check(open_end), FragmentFault::bad_shape);
  auto empty = m;
  empty.actions.clear();
  EXPECT_EQ(v.check(empty), FragmentFault::bad_shape);
  auto nan = m;
  nan.values[0] = std::nanf("");
  EXPECT_EQ(v.check(nan), FragmentFault::non_finite);
  auto inf = m;
  inf.obs[1] = INFINITY;
  EXPECT_EQ(v.check(inf), FragmentFault::non_finite);
}

TEST(FragmentCodecTest, DropCountsAddUp) {
  DropCounts d;
  d.count(FragmentFault::foreign_run);
  d.count(FragmentFault::non_finite);
  d.count(FragmentFault::none);
  ++d.stale;
  EXPECT_EQ(d.foreign_run, 1u);
  EXPECT_EQ(d.non_finite, 1u);
  EXPECT_EQ(d.total(), 3u);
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
