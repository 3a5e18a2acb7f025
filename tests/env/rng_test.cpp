#include "env/rng.h"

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

// The learner used a copy of this generator until both became one: its
// stream (and so every seeded run and the rollout states a checkpoint stores)
// must not change. Reference values printed by the former
// learner/random.h (derive_seed, next_u64, uniform_float, below, normal).
TEST(Rng, TheLearnersStreamIsUnchanged) {
  EXPECT_EQ(derive_seed(7, 0x1417), 1420904921914366961ULL);
  EXPECT_EQ(derive_seed(3, 2, 5), 13475150721818473286ULL);
  EXPECT_EQ(derive_seed(0xFFFFFFFFFFFFFFFFULL, 0xAC7, 9), 2295140354843037134ULL);
  Rng rng(42);
  EXPECT_EQ(rng.next(), 1546998764402558742ULL);
  EXPECT_EQ(rng.next(), 6990951692964543102ULL);
  EXPECT_FLOAT_EQ(rng.uniform01_float(), 0.680043399f);
  EXPECT_EQ(rng.uniform_int(7), 4u);
  EXPECT_DOUBLE_EQ(rng.normal(), 0.015871293375984964);
}

TEST(Rng, StateRoundTripsAndShuffleIsAPermutation) {
  Rng a(5);
  a.next();
  Rng b;
  b.set_state(a.state());
  EXPECT_EQ(a.next(), b.next());
  int v[10] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  a.shuffle(v, 10);
  int seen = 0;
  for (int x : v) seen |= 1 << x;
  EXPECT_EQ(seen, (1 << 10) - 1);
  EXPECT_NE(v[0] * 10 + v[1], 1) << "a shuffle of 10 left the first two in place (1 in 90)";
}

}  // namespace
}  // namespace swarmrl::env
