#include "trainer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "categorical.h"

namespace swarmrl::learner {
namespace {

PpoParams small_params() {
  PpoParams p;
  p.lr = 0.01;
  p.train_batch_size = 2;
  p.minibatch_size = 2;
  p.num_epochs = 1;
  return p;
}

// A fragment of two one-step terminal episodes of a linear policy on a 1-d
// observation, everything zero: pi = (1/2, 1/2), V = 0.
TrajectoryFragment two_bandit_pulls() {
  TrajectoryFragment f;
  f.obs_size = 1;
  f.num_actions = 2;
  const float zero_logits[2] = {0, 0};
  const float x1 = 1.0f, x2 = 2.0f;
  f.push(&x1, 0, 1.0f, std::log(0.5f), zero_logits, 0.0f, true, false, 0.0f);
  f.push(&x2, 1, -1.0f, std::log(0.5f), zero_logits, 0.0f, true, false, 0.0f);
  return f;
}

TEST(Trainer, OneUpdateMatchesHandComputation) {
  // Linear nets (no hidden layer), zero weights. Advantages r - V = (1, -1),
  // standardised: still (1, -1). dL/dlogits: sample 1 (a=0, A=1): (-1/4, 1/4);
  // sample 2 (a=1, A=-1): (-1/4, 1/4). Policy: dW = sum dz x = (-3/4, 3/4),
  // db = (-1/2, 1/2). Value: dL/dV = (2 e / 2) = (-1, 1): dw = -1*1 + 1*2 = 1,
  // dc = 0. Adam's first step moves each parameter by lr against its gradient
  // sign (0 for a zero gradient).
  const ModelSpec spec{1, 2, {}, Activation::kTanh, {}};
  Trainer trainer(spec, small_params(), 0);
  const std::int64_t n = trainer.model().num_params();
  ASSERT_EQ(n, 2 + 2 + 1 + 1);
  trainer.restore(std::vector<float>(n, 0.0f), std::vector<float>(n, 0.0f), std::vector<float>(n, 0.0f),
                  0, 0.2, Rng(1).state(), 0);
  const TrainStats s = trainer.train({two_bandit_pulls()});
  EXPECT_EQ(s.num_samples, 2);
  EXPECT_EQ(s.num_updates, 1);
  EXPECT_NEAR(s.policy_loss, 0.0, 1e-7);
  EXPECT_NEAR(s.vf_loss, 1.0, 1e-7);
  EXPECT_NEAR(s.entropy, std::log(2.0), 1e-6);
  EXPECT_NEAR(s.kl, 0.0, 1e-7);
  const std::vector<float>& w = trainer.weights();
  // layout: policy W (2x1), policy b (2), value w (1x1), value c (1)
  EXPECT_NEAR(w[0], 0.01f, 1e-6);
  EXPECT_NEAR(w[1], -0.01f, 1e-6);
  EXPECT_NEAR(w[2], 0.01f, 1e-6);
  EXPECT_NEAR(w[3], -0.01f, 1e-6);
  EXPECT_NEAR(w[4], -0.01f, 1e-6);
  EXPECT_FLOAT_EQ(w[5], 0.0f);
  // KL 0 < target / 2: the coefficient halves.
  EXPECT_DOUBLE_EQ(s.kl_coeff, 0.1);
  EXPECT_EQ(trainer.policy_version(), 1);
}

TEST(Trainer, KlCoefficientGrowsWhenUpdatesOvershoot) {
  // A huge learning rate moves the policy far in one iteration: KL > 2 x target.
  PpoParams p = small_params();
  p.lr = 0.5;
  p.num_epochs = 10;
  p.kl_coeff = 0.2;
  Trainer trainer({1, 2, {}, Activation::kTanh, {}}, p, 3);
  const TrainStats s = trainer.train({two_bandit_pulls()});
  EXPECT_GT(s.kl, 0.02);
  EXPECT_DOUBLE_EQ(s.kl_coeff, 0.30000000000000004);
}

TEST(Trainer, RejectsMalformedFragments) {
  Trainer trainer({1, 2, {}, Activation::kTanh, {}}, small_params(), 0);
  TrajectoryFragment f = two_bandit_pulls();
  f.terminated.back() = 0;  // last segment left open
  EXPECT_THROW(trainer.train({f}), std::invalid_argument);
  TrajectoryFragment g = two_bandit_pulls();
  g.obs_size = 3;
  EXPECT_THROW(trainer.train({g}), std::invalid_argument);
  TrajectoryFragment h = two_bandit_pulls();
  h.actions[0] = 7;
  EXPECT_THROW(trainer.train({h}), std::invalid_argument);
  EXPECT_THROW(trainer.train({}), std::invalid_argument);
}

// Samples one action for `obs` with the trainer's current weights.
struct Sampler {
  InferenceModel model;
  Rng rng;
  Sampler(const ModelSpec& spec, std::uint64_t seed) : model(spec, 1), rng(seed) {}
  int act(const float* obs, float* logits, float* logp, float* value) {
    model.evaluate(obs, 1);
    const int k = model.model().spec().num_actions;
    std::copy(model.logits(), model.logits() + k, logits);
    float lp[8];
    log_softmax(logits, k, lp);
    const int a = sample_action(lp, k, rng);
    *logp = lp[a];
    *value = model.values()[0];
    return a;
  }
};

TEST(Trainer, SolvesATwoArmedBandit) {
  // Arm 1 pays 1, arm 0 pays 0; one-step episodes.
  const ModelSpec spec{1, 2, {16}, Activation::kTanh, {}};
  PpoParams p;
  p.lr = 3e-3;
  p.minibatch_size = 64;
  p.num_epochs = 4;
  Trainer trainer(spec, p, 1);
  Sampler sampler(spec, 2);
  const float obs = 1.0f;
  float logits[2], logp, value;
  for (int it = 0; it < 15; ++it) {
    sampler.model.set_weights(trainer.weights(), trainer.policy_version());
    TrajectoryFragment f;
    f.obs_size = 1;
    f.num_actions = 2;
    for (int i = 0; i < 256; ++i) {
      const int a = sampler.act(&obs, logits, &logp, &value);
      f.push(&obs, a, a == 1 ? 1.0f : 0.0f, logp, logits, value, true, false, 0.0f);
    }
    trainer.train({f});
  }
  sampler.model.set_weights(trainer.weights(), trainer.policy_version());
  sampler.model.evaluate(&obs, 1);
  float lp[2];
  log_softmax(sampler.model.logits(), 2, lp);
  EXPECT_GT(std::exp(lp[1]), 0.95);
  EXPECT_NEAR(sampler.model.values()[0], std::exp(lp[1]), 0.15);  // V ~ expected payoff
}

TEST(Trainer, SolvesAShortCorridor) {
  // Cells 0..5, start at 0, actions left/right, reward 1 at cell 5 (terminal),
  // -0.05 per step, truncated after 12 steps (bootstrapped). Optimal: 5 x right.
  constexpr int kCells = 6;
  const ModelSpec spec{kCells, 2, {32}, Activation::kTanh, {}};
  PpoParams p;
  p.lr = 3e-3;
  p.gamma = 0.95;
  p.lambda = 0.95;
  p.minibatch_size = 64;
  p.num_epochs = 6;
  Trainer trainer(spec, p, 4);
  Sampler sampler(spec, 5);
  float logits[2], logp, value;
  const auto one_hot = [](int cell, float* obs) {
    for (int i = 0; i < kCells; ++i) obs[i] = i == cell ? 1.0f : 0.0f;
  };
  for (int it = 0; it < 30; ++it) {
    sampler.model.set_weights(trainer.weights(), trainer.policy_version());
    TrajectoryFragment f;
    f.obs_size = kCells;
    f.num_actions = 2;
    for (int episode = 0; episode < 32; ++episode) {
      int cell = 0;
      float obs[kCells];
      for (int t = 0; t < 12; ++t) {
        one_hot(cell, obs);
        const int a = sampler.act(obs, logits, &logp, &value);
        cell = std::max(0, cell + (a == 1 ? 1 : -1));
        const bool goal = cell == kCells - 1;
        const bool cut = !goal && t == 11;
        float boot = 0.0f;
        if (cut) {
          float next[kCells];
          one_hot(cell, next);
          sampler.model.evaluate(next, 1);
          boot = sampler.model.values()[0];
        }
        f.push(obs, a, goal ? 1.0f : -0.05f, logp, logits, value, goal, cut, boot);
        if (goal) break;
      }
    }
    trainer.train({f});
  }
  // The greedy policy walks straight to the goal.
  sampler.model.set_weights(trainer.weights(), trainer.policy_version());
  int cell = 0, steps = 0;
  float obs[kCells];
  while (cell != kCells - 1 && steps < 12) {
    one_hot(cell, obs);
    sampler.model.evaluate_policy(obs, 1);
    cell = std::max(0, cell + (greedy_action(sampler.model.logits(), 2) == 1 ? 1 : -1));
    ++steps;
  }
  EXPECT_EQ(cell, kCells - 1);
  EXPECT_EQ(steps, kCells - 1);
}

}  // namespace
}  // namespace swarmrl::learner
