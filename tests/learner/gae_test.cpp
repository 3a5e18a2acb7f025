#include "gae.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace swarmrl::learner {
namespace {

TEST(Gae, TerminalEndHasNoBootstrap) {
  // Three steps ending terminally, gamma 0.9, lambda 0.5, by hand:
  // delta2 = 3 - 0.3 = 2.7;                A2 = 2.7
  // delta1 = 2 + 0.9*0.3 - 0.2 = 2.07;     A1 = 2.07 + 0.45*2.7 = 3.285
  // delta0 = 1 + 0.9*0.2 - 0.1 = 1.08;     A0 = 1.08 + 0.45*3.285 = 2.55825
  const std::vector<float> r{1, 2, 3}, v{0.1f, 0.2f, 0.3f}, boot{0, 0, 99};
  const std::vector<std::uint8_t> term{0, 0, 1}, trunc{0, 0, 0};
  std::vector<float> adv(3), ret(3);
  ASSERT_TRUE(compute_gae(3, r.data(), v.data(), term.data(), trunc.data(), boot.data(), 0.9f, 0.5f,
                          adv.data(), ret.data()));
  EXPECT_NEAR(adv[2], 2.7, 1e-5);
  EXPECT_NEAR(adv[1], 3.285, 1e-5);
  EXPECT_NEAR(adv[0], 2.55825, 1e-5);
  EXPECT_NEAR(ret[0], 2.55825 + 0.1, 1e-5);
}

TEST(Gae, TruncatedEndBootstrapsFromItsValue) {
  // Same steps, truncated with V(next) = 10: delta2 = 3 + 9 - 0.3 = 11.7.
  const std::vector<float> r{1, 2, 3}, v{0.1f, 0.2f, 0.3f}, boot{0, 0, 10};
  const std::vector<std::uint8_t> term{0, 0, 0}, trunc{0, 0, 1};
  std::vector<float> adv(3), ret(3);
  ASSERT_TRUE(compute_gae(3, r.data(), v.data(), term.data(), trunc.data(), boot.data(), 0.9f, 0.5f,
                          adv.data(), ret.data()));
  EXPECT_NEAR(adv[2], 11.7, 1e-5);
  EXPECT_NEAR(adv[1], 2.07 + 0.45 * 11.7, 1e-5);
  EXPECT_NEAR(adv[0], 1.08 + 0.45 * (2.07 + 0.45 * 11.7), 1e-5);
}

TEST(Gae, SegmentsDoNotLeakIntoEachOther) {
  // Two one-step segments: the second's value must not bootstrap the first.
  const std::vector<float> r{1, 5}, v{0.5f, 2.0f}, boot{0, 0};
  const std::vector<std::uint8_t> term{1, 1}, trunc{0, 0};
  std::vector<float> adv(2), ret(2);
  ASSERT_TRUE(compute_gae(2, r.data(), v.data(), term.data(), trunc.data(), boot.data(), 0.99f, 1.0f,
                          adv.data(), ret.data()));
  EXPECT_FLOAT_EQ(adv[0], 0.5f);
  EXPECT_FLOAT_EQ(adv[1], 3.0f);
  EXPECT_FLOAT_EQ(ret[0], 1.0f);
  EXPECT_FLOAT_EQ(ret[1], 5.0f);
}

TEST(Gae, LambdaOneIsDiscountedReturnMinusValue) {
  const std::vector<float> r{1, 1, 1, 1}, v{0.3f, -0.2f, 0.7f, 0.1f}, boot{0, 0, 0, 2};
  const std::vector<std::uint8_t> term{0, 0, 0, 0}, trunc{0, 0, 0, 1};
  std::vector<float> adv(4), ret(4);
  ASSERT_TRUE(compute_gae(4, r.data(), v.data(), term.data(), trunc.data(), boot.data(), 0.5f, 1.0f,
                          adv.data(), ret.data()));
  // R_0 = 1 + .5 + .25 + .125 + .0625 * 2
  EXPECT_NEAR(ret[0], 2.0, 1e-6);
  EXPECT_NEAR(adv[0], 2.0 - 0.3, 1e-6);
}

TEST(Gae, RejectsAnOpenLastSegment) {
  const std::vector<float> r{1}, v{0}, boot{0};
  const std::vector<std::uint8_t> term{0}, trunc{0};
  std::vector<float> adv(1), ret(1);
  EXPECT_FALSE(compute_gae(1, r.data(), v.data(), term.data(), trunc.data(), boot.data(), 0.9f, 1.0f,
                           adv.data(), ret.data()));
}

}  // namespace
}  // namespace swarmrl::learner
