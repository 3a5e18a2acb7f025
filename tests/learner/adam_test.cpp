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
  std::vector<float> g{3.0f, 4.0f};
  EXPECT_NEAR(clip_grad_norm(g.data(), 2, 1.0), 5.0, 1e-9);
  EXPECT_NEAR(std::hypot(g[0], g[1]), 1.0, 1e-5);
  std::vector<float> h{3.0f, 4.0f};
  clip_grad_norm(h.data(), 2, 0.0);  // off
  EXPECT_FLOAT_EQ(h[0], 3.0f);
}

}  // namespace
}  // namespace swarmrl::learner
