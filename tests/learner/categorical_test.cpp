#include "learner/categorical.h"

#include <gtest/gtest.h>

#include <cmath>

#include "env/rng.h"

namespace swarmrl::learner {
namespace {

TEST(Categorical, LogSoftmaxNormalisesAndIsShiftInvariant) {
  const double z[4] = {1000.0, 1001.0, 999.0, 1000.5};
  double lp[4];
  log_softmax(z, 4, lp);
  double sum = 0;
  for (double x : lp) sum += std::exp(x);
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_NEAR(lp[1] - lp[0], 1.0, 1e-12);
}

TEST(Categorical, SamplingFollowsTheProbabilities) {
  const float z[3] = {0.0f, std::log(2.0f), std::log(7.0f)};  // p = 0.1, 0.2, 0.7
  float lp[3];
  log_softmax(z, 3, lp);
  env::Rng rng(1);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 20000; ++i) ++counts[sample_action(lp, 3, rng)];
  EXPECT_NEAR(counts[0] / 20000.0, 0.1, 0.01);
  EXPECT_NEAR(counts[1] / 20000.0, 0.2, 0.015);
  EXPECT_NEAR(counts[2] / 20000.0, 0.7, 0.015);
  EXPECT_EQ(greedy_action(z, 3), 2);
}

TEST(Categorical, RngIsReproducibleAndReseedable) {
  env::Rng a(42), b(42);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.next(), b.next());
  const env::Rng::State s = a.state();
  const std::uint64_t next = a.next();
  b.set_state(s);
  EXPECT_EQ(b.next(), next);
  for (int i = 0; i < 1000; ++i) EXPECT_LT(a.uniform_int(7), 7u);
}

}  // namespace
}  // namespace swarmrl::learner
