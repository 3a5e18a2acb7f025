#include "learner/gae.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace swarmrl::learner {
namespace {

// Transitions of one or more segments, as compute_gae reads them.
struct Steps {
  std::vector<float> rewards, values, bootstrap;
  std::vector<std::uint8_t> terminated, truncated;
};

struct Estimate {
  std::vector<float> advantages, value_targets;
};

// compute_gae over every step; nullopt where it refuses the input.
std::optional<Estimate> gae(const Steps& s, float gamma, float lambda, float reward_scale = 1.0f) {
  const std::size_t n = s.rewards.size();
  Estimate e{std::vector<float>(n), std::vector<float>(n)};
  if (!compute_gae(n, s.rewards.data(), s.values.data(), s.terminated.data(), s.truncated.data(),
                   s.bootstrap.data(), gamma, lambda, reward_scale, e.advantages.data(),
                   e.value_targets.data())) {
    return std::nullopt;
  }
  return e;
}

TEST(Gae, TerminalEndHasNoBootstrap) {
  // Three steps ending terminally, gamma 0.9, lambda 0.5, by hand:
  // delta2 = 3 - 0.3 = 2.7;                A2 = 2.7
  // delta1 = 2 + 0.9*0.3 - 0.2 = 2.07;     A1 = 2.07 + 0.45*2.7 = 3.285
  // delta0 = 1 + 0.9*0.2 - 0.1 = 1.08;     A0 = 1.08 + 0.45*3.285 = 2.55825
  const auto e = gae({{1, 2, 3}, {0.1f, 0.2f, 0.3f}, {0, 0, 99}, {0, 0, 1}, {0, 0, 0}}, 0.9f, 0.5f);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->advantages[2], 2.7, 1e-5);
  EXPECT_NEAR(e->advantages[1], 3.285, 1e-5);
  EXPECT_NEAR(e->advantages[0], 2.55825, 1e-5);
  EXPECT_NEAR(e->value_targets[0], 2.55825 + 0.1, 1e-5);
}

TEST(Gae, TruncatedEndBootstrapsFromItsValue) {
  // Same steps, truncated with V(next) = 10: delta2 = 3 + 9 - 0.3 = 11.7.
  const auto e = gae({{1, 2, 3}, {0.1f, 0.2f, 0.3f}, {0, 0, 10}, {0, 0, 0}, {0, 0, 1}}, 0.9f, 0.5f);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->advantages[2], 11.7, 1e-5);
  EXPECT_NEAR(e->advantages[1], 2.07 + 0.45 * 11.7, 1e-5);
  EXPECT_NEAR(e->advantages[0], 1.08 + 0.45 * (2.07 + 0.45 * 11.7), 1e-5);
}

TEST(Gae, SegmentsDoNotLeakIntoEachOther) {
  // Two one-step segments: the second's value must not bootstrap the first.
  const auto e = gae({{1, 5}, {0.5f, 2.0f}, {0, 0}, {1, 1}, {0, 0}}, 0.99f, 1.0f);
  ASSERT_TRUE(e);
  EXPECT_FLOAT_EQ(e->advantages[0], 0.5f);
  EXPECT_FLOAT_EQ(e->advantages[1], 3.0f);
  EXPECT_FLOAT_EQ(e->value_targets[0], 1.0f);
  EXPECT_FLOAT_EQ(e->value_targets[1], 5.0f);
}

TEST(Gae, LambdaOneIsDiscountedReturnMinusValue) {
  const auto e =
      gae({{1, 1, 1, 1}, {0.3f, -0.2f, 0.7f, 0.1f}, {0, 0, 0, 2}, {0, 0, 0, 0}, {0, 0, 0, 1}}, 0.5f,
          1.0f);
  ASSERT_TRUE(e);
  // R_0 = 1 + .5 + .25 + .125 + .0625 * 2
  EXPECT_NEAR(e->value_targets[0], 2.0, 1e-6);
  EXPECT_NEAR(e->advantages[0], 2.0 - 0.3, 1e-6);
}

TEST(Gae, RejectsAnOpenLastSegment) { EXPECT_FALSE(gae({{1}, {0}, {0}, {0}, {0}}, 0.9f, 1.0f)); }

// ppo.max_steps_end by hand: rewards 1, 2; values 0.5, 0.5; V(final obs) 2;
// gamma 0.9, lambda 1. BOOTSTRAP (truncated): delta_1 = 2 + 0.9 * 2 - 0.5 =
// 3.3, A_0 = (1 + 0.9 * 0.5 - 0.5) + 0.9 * 3.3 = 3.92. TERMINAL (the actor
// marks the cut terminated, bootstrap 0): delta_1 = 1.5, A_0 = 0.95 + 1.35 = 2.3.
TEST(Gae, MaxStepsEndBootstrapOrTerminal) {
  const float r[] = {1, 2}, v[] = {0.5f, 0.5f};
  const std::uint8_t none[] = {0, 0}, last[] = {0, 1};
  const float boot[] = {0, 2}, zero[] = {0, 0};
  float adv[2], ret[2];
  ASSERT_TRUE(compute_gae(2, r, v, none, last, boot, 0.9f, 1.0f, 1.0f, adv, ret));
  EXPECT_NEAR(adv[1], 3.3, 1e-6);
  EXPECT_NEAR(adv[0], 3.92, 1e-6);
  EXPECT_NEAR(ret[0], 4.42, 1e-6);
  ASSERT_TRUE(compute_gae(2, r, v, last, none, zero, 0.9f, 1.0f, 1.0f, adv, ret));
  EXPECT_NEAR(adv[1], 1.5, 1e-6);
  EXPECT_NEAR(adv[0], 2.3, 1e-6);
  EXPECT_NEAR(ret[1], 2.0, 1e-6);
}

// ppo.reward_scale c multiplies the rewards only: with values V in scaled units,
// delta_1 = c r_1 - V_1 = 0.01 * 200 - 0.5 = 1.5 (terminal), delta_0 = 0.01 * 100
// + 0.9 * 0.5 - 0.5 = 0.95, A_0 = 0.95 + 0.9 * 1.5 = 2.3; R_0 = 2.8.
TEST(Gae, RewardScaleMultipliesTheRewardsNotTheValues) {
  Steps s;
  s.rewards = {100, 200};
  s.values = {0.5f, 0.5f};
  s.terminated = {0, 1};
  s.truncated = {0, 0};
  s.bootstrap = {0, 0};
  const auto e = gae(s, 0.9f, 1.0f, 0.01f);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->advantages[1], 1.5, 1e-5);
  EXPECT_NEAR(e->advantages[0], 2.3, 1e-5);
  EXPECT_NEAR(e->value_targets[0], 2.8, 1e-5);
}

}  // namespace
}  // namespace swarmrl::learner
