#include "learner/adam.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swarmrl::learner {
namespace {

TEST(Adam, FirstStepMovesEachParameterByLrAgainstTheGradientSign) {
  Adam adam(3, 0.01);
  std::vector<float> p{1.0f, 2.0f, 3.0f};
  const std::vector<float> g{0.5f, -4.0f, 0.0f};
  adam.step(p.data(), g.data());
  EXPECT_NEAR(p[0], 1.0f - 0.01f, 1e-6);
  EXPECT_NEAR(p[1], 2.0f + 0.01f, 1e-6);
  EXPECT_FLOAT_EQ(p[2], 3.0f);
  EXPECT_EQ(adam.steps(), 1);
}

TEST(Adam, SecondStepMatchesHandComputation) {
  Adam adam(1, 0.1);
  std::vector<float> p{0.0f};
  float g = 1.0f;
  adam.step(p.data(), &g);
  g = 3.0f;
  adam.step(p.data(), &g);
  // m = 0.9*0.1 + 0.1*3 = 0.39; v = 0.999*0.001 + 0.001*9 = 0.009999
  const double m_hat = 0.39 / (1 - 0.81), v_hat = 0.009999 / (1 - 0.998001);
  EXPECT_NEAR(p[0], -0.1 - 0.1 * m_hat / (std::sqrt(v_hat) + 1e-8), 1e-5);  // float moments
}

TEST(Adam, RestoreRejectsWrongSizes) {
  Adam adam(4, 0.1);
  EXPECT_THROW(adam.restore(std::vector<float>(3), std::vector<float>(4), 1), std::invalid_argument);
}

TEST(Adam, GradNormClip) {
  const std::vector<float> g{3.0f, 4.0f};
  const double norm = std::sqrt(sum_of_squares(g.data(), 2));
  EXPECT_NEAR(norm, 5.0, 1e-9);
  const float scale = clip_factor(norm, 1.0);
  EXPECT_NEAR(std::hypot(g[0] * scale, g[1] * scale), 1.0, 1e-5);
  EXPECT_EQ(clip_factor(norm, 0.0), 1.0f);   // off
  EXPECT_EQ(clip_factor(norm, 10.0), 1.0f);  // within the limit
}

// Adam in parts (begin_step, then update over disjoint ranges) is step().
TEST(Adam, StepInTwoRangesEqualsOneStep) {
  Adam whole(5, 0.01), parts(5, 0.01);
  std::vector<float> p{1, 2, 3, 4, 5}, q = p;
  const std::vector<float> g{0.5f, -1.0f, 2.0f, -0.25f, 3.0f};
  for (int s = 0; s < 3; ++s) {
    whole.step(p.data(), g.data());
    parts.begin_step();
    parts.update(q.data(), g.data(), 3, 5);
    parts.update(q.data(), g.data(), 0, 3);
  }
  EXPECT_EQ(p, q);
  EXPECT_NE(p[0], 1.0f);
  EXPECT_EQ(parts.steps(), 3);
}

}  // namespace
}  // namespace swarmrl::learner
