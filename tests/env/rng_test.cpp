#include "rng.h"

#include <gtest/gtest.h>

#include <array>

namespace swarmrl::env {
namespace {

TEST(Rng, KnownSplitmix64Output) {
  // splitmix64 reference: the first output for state 0 is 0xe220a8397b1dcdaf.
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
}

TEST(Rng, SameSeedSameSequenceDifferentSeedDiffers) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs |= x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, UniformIntCoversRangeEvenly) {
  Rng rng(7);
  std::array<int, 5> counts{};
  for (int i = 0; i < 50000; ++i) {
    const auto v = rng.uniform_int(5);
    ASSERT_LT(v, 5u);
    counts[v]++;
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(Rng, Uniform01InHalfOpenUnitInterval) {
  Rng rng(9);
  double sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 10000, 0.5, 0.02);
}

TEST(Rng, EpisodeSeedDependsOnEveryInput) {
  const auto base = episode_seed(1, 2, 3, 4);
  EXPECT_NE(base, episode_seed(0, 2, 3, 4));
  EXPECT_NE(base, episode_seed(1, 0, 3, 4));
  EXPECT_NE(base, episode_seed(1, 2, 0, 4));
  EXPECT_NE(base, episode_seed(1, 2, 3, 0));
  EXPECT_EQ(base, mix64(mix64(mix64(mix64(1) ^ 2) ^ 3) ^ 4));
}

}  // namespace
}  // namespace swarmrl::env
