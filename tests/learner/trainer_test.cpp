#include "learner/trainer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "idl/swarmrl.pb.h"
#include "learner/categorical.h"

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
                  0, 0.2, env::Rng(1).state(), 0);
  const TrainStats s = trainer.train({two_bandit_pulls()});
  EXPECT_EQ(s.num_samples, 2);
  EXPECT_EQ(s.num_updates, 1);
  EXPECT_NEAR(s.policy_loss, 0.0, 1e-7);
  EXPECT_NEAR(s.vf_loss, 1.0, 1e-7);
  EXPECT_NEAR(s.entropy, std::log(2.0), 1e-6);
  EXPECT_NEAR(s.kl, 0.0, 1e-7);
  const AlignedFloats& w = trainer.weights();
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
  env::Rng rng;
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

// The RLlib options map from the config, with today's behaviour as defaults.
TEST(PpoParams, RllibOptionsFromConfigAndTheirDefaults) {
  pb::PpoConfig ppo;
  PpoParams p = PpoParams::from_config(ppo);
  EXPECT_EQ(p.vf_clip, VfClip::kSquaredError);
  EXPECT_EQ(p.count_steps_by, StepCount::kAgentSteps);
  EXPECT_FALSE(p.max_steps_terminal);
  EXPECT_EQ(static_cast<float>(p.logits_init_std), 0.01f);
  EXPECT_EQ(p.value_init_std, 1.0);
  ppo.set_vf_clip(pb::PpoConfig::VALUE_CHANGE);
  ppo.set_count_steps_by(pb::PpoConfig::ENV_STEPS);
  ppo.set_max_steps_end(pb::PpoConfig::TERMINAL);
  ppo.set_value_init_std(0.01);
  p = PpoParams::from_config(ppo);
  EXPECT_EQ(p.vf_clip, VfClip::kValueChange);
  EXPECT_EQ(p.count_steps_by, StepCount::kEnvSteps);
  EXPECT_TRUE(p.max_steps_terminal);
  EXPECT_EQ(p.value_init_std, 0.01);
  ppo.set_logits_init_std(0);
  try {
    PpoParams::from_config(ppo);
    FAIL() << "logits_init_std 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ppo.logits_init_std"), std::string::npos) << e.what();
  }
}

// count_steps_by by hand: a fragment of 2 envs x 5 steps with 2 UAVs holds
// 10 env steps and up to 20 transitions (here 17: a UAV crashed).
TEST(PpoParams, CountedStepsOfAFragment) {
  TrajectoryFragment f;
  f.obs_size = 1;
  f.num_actions = 2;
  f.env_steps = 10;
  const float x = 0, logits[2] = {0, 0};
  for (int i = 0; i < 17; ++i) f.push(&x, 0, 0.0f, std::log(0.5f), logits, 0.0f, i == 16, false, 0.0f);
  PpoParams p;
  EXPECT_EQ(p.counted_steps(f), 17);
  EXPECT_EQ(p.steps_per_env_step(2), 2);
  p.count_steps_by = StepCount::kEnvSteps;
  EXPECT_EQ(p.counted_steps(f), 10);
  EXPECT_EQ(p.steps_per_env_step(2), 1);
}

// lr_schedule by hand: points (0, 1e-3), (1000, 1e-4), (3000, 0).
TEST(PpoParams, LrScheduleIsPiecewiseLinearThenItsLastValue) {
  pb::PpoConfig ppo;
  ppo.set_lr(0.5);
  EXPECT_EQ(PpoParams::from_config(ppo).lr_at(123456), 0.5) << "no schedule: lr throughout";
  for (double v : {0.0, 1e-3, 1000.0, 1e-4, 3000.0, 0.0}) ppo.add_lr_schedule(v);
  const PpoParams p = PpoParams::from_config(ppo);
  ASSERT_EQ(p.lr_schedule.size(), 3u);
  EXPECT_DOUBLE_EQ(p.lr_at(0), 1e-3);
  EXPECT_DOUBLE_EQ(p.lr_at(250), 1e-3 - 0.25 * 9e-4);  // 7.75e-4
  EXPECT_DOUBLE_EQ(p.lr_at(1000), 1e-4);
  EXPECT_DOUBLE_EQ(p.lr_at(2000), 5e-5);
  EXPECT_DOUBLE_EQ(p.lr_at(3000), 0.0);
  EXPECT_DOUBLE_EQ(p.lr_at(1000000), 0.0) << "past the last point: its lr";
  EXPECT_DOUBLE_EQ(Trainer(ModelSpec{1, 2, {}, Activation::kTanh, {}}, p, 0).adam().lr(), 1e-3)
      << "the first update uses the schedule at 0, not ppo.lr";
}

TEST(PpoParams, LrScheduleRefusesWhatIsNoSchedule) {
  const auto message = [](std::vector<double> points) {
    pb::PpoConfig ppo;
    for (double v : points) ppo.add_lr_schedule(v);
    try {
      PpoParams::from_config(ppo);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({0, 1e-3, 100}).find("expected pairs timestep, lr"), std::string::npos);
  EXPECT_NE(message({10, 1e-3}).find("point 1: expected the first timestep to be 0"),
            std::string::npos);
  EXPECT_NE(message({0, 1e-3, 100, 1e-4, 100, 1e-5})
                .find("point 3: expected timesteps in increasing order"),
            std::string::npos);
  EXPECT_NE(message({0, 1e-3, 0.5, 1e-4}).find("point 2: expected a timestep, a whole number"),
            std::string::npos);
  EXPECT_NE(message({0, -1e-3}).find("point 1: expected a learning rate >= 0"), std::string::npos);
  EXPECT_EQ(message({0, 1e-3, 100, 0}), "accepted");
}

// The learning rate the session sets is the one the update uses: lr 0
// leaves every weight where it was.
TEST(Trainer, ALearningRateOfZeroLeavesTheWeights) {
  const ModelSpec spec{1, 2, {}, Activation::kTanh, {}};
  Trainer trainer(spec, small_params(), 0);
  const AlignedFloats before = trainer.weights();
  trainer.set_lr(0.0);
  const TrainStats s = trainer.train({two_bandit_pulls()});
  EXPECT_EQ(s.lr, 0.0);
  EXPECT_EQ(trainer.weights(), before);
  trainer.set_lr(0.01);
  EXPECT_EQ(trainer.train({two_bandit_pulls()}).lr, 0.01);
  EXPECT_NE(trainer.weights(), before);
}

// logits_init_std / value_init_std: normc sets each output unit's weight row
// to that norm; the defaults give today's weights bit for bit.
TEST(Trainer, OutputLayerInitialisationStds) {
  ModelSpec spec;
  spec.obs_size = 5;
  spec.num_actions = 4;
  spec.hidden_sizes = {6};
  PpoParams p = small_params();
  const ActorCritic model(spec);
  {
    const AlignedFloats w = Trainer(spec, p, 9).weights();
    EXPECT_EQ(std::vector<float>(w.begin(), w.end()), model.initial_params(9));
  }
  p.logits_init_std = 0.5;
  p.value_init_std = 0.01;
  const Trainer t(spec, p, 9);
  const auto row_norm = [&](const Mlp& mlp, std::int64_t base, int unit) {
    const int l = mlp.num_layers() - 1;
    double n2 = 0;
    for (int j = 0; j < mlp.layer_in(l); ++j) {
      const double w = t.weights()[base + mlp.weight_offset(l) + static_cast<std::int64_t>(j) * mlp.layer_out(l) + unit];
      n2 += w * w;
    }
    return std::sqrt(n2);
  };
  for (int a = 0; a < 4; ++a) EXPECT_NEAR(row_norm(model.policy(), 0, a), 0.5, 1e-6);
  EXPECT_NEAR(row_norm(model.value(), model.value_offset(), 0), 0.01, 1e-8);
  // Hidden layers keep norm 1.0, drawn from the same stream as the default.
  EXPECT_EQ(t.weights()[0], model.initial_params(9)[0]);
}

// A fragment of 200 transitions sampled from `sampler`'s policy.
TrajectoryFragment sampled_fragment(Sampler& sampler) {
  TrajectoryFragment f;
  f.obs_size = 3;
  f.num_actions = 4;
  float logits[4], logp, value;
  for (int i = 0; i < 200; ++i) {
    const float obs[3] = {std::sin(0.1f * i), std::cos(0.3f * i), 0.01f * (i % 17)};
    const int a = sampler.act(obs, logits, &logp, &value);
    f.push(obs, a, a == 2 ? 1.0f : -0.1f, logp, logits, value, i % 20 == 19, false, 0.0f);
  }
  return f;
}

PpoParams three_epochs() {
  PpoParams p;
  p.lr = 1e-3;
  p.minibatch_size = 50;
  p.num_epochs = 3;
  p.entropy_coeff = 0.01;
  return p;
}

// trainer.learner_threads 2: the policy and the value net's updates of each
// minibatch run on two threads; the weights, Adam moments and statistics
// after several iterations equal one thread's bit for bit, with and without
// the global-norm clip (which steps Adam in a second round).
TEST(Trainer, TwoThreadsGiveTheSameResultBitForBit) {
  const ModelSpec spec{3, 4, {32, 32}, Activation::kTanh, {}};
  for (const double grad_clip : {0.0, 0.05}) {
    PpoParams p = three_epochs();
    p.grad_clip = grad_clip;
    Trainer one(spec, p, 4, 1), two(spec, p, 4, 2);
    Sampler sampler(spec, 3);
    double clipped_norm = 0.0;
    for (int it = 0; it < 4; ++it) {
      sampler.model.set_weights(one.weights(), one.policy_version());
      const TrajectoryFragment f = sampled_fragment(sampler);
      const TrainStats s1 = one.train({f});
      const TrainStats s2 = two.train({f});
      ASSERT_EQ(one.weights(), two.weights()) << "iteration " << it << ", grad_clip " << grad_clip;
      EXPECT_EQ(s1.policy_loss, s2.policy_loss);
      EXPECT_EQ(s1.vf_loss, s2.vf_loss);
      EXPECT_EQ(s1.kl, s2.kl);
      EXPECT_EQ(s1.grad_norm, s2.grad_norm);
      clipped_norm = std::max(clipped_norm, s1.grad_norm);
    }
    EXPECT_EQ(one.adam().m(), two.adam().m());
    EXPECT_NE(one.weights(), Trainer(spec, p, 4, 2).weights());  // it did train
    if (grad_clip > 0) {
      EXPECT_GT(clipped_norm, grad_clip);  // the clip was active
    }
  }
}

// The same training on buffers the heap placed differently (other
// allocations before each trainer) gives the same weights bit for bit. Eigen
// treats an operand's first and last elements by its address, so before the
// buffers were aligned (learner/aligned_floats.h) two such trainers differed
// within one update in most placements.
TEST(Trainer, TheResultDoesNotDependOnWhereTheHeapPutItsBuffers) {
  const ModelSpec spec{3, 4, {32, 32}, Activation::kTanh, {}};
  const PpoParams p = three_epochs();
  Sampler sampler(spec, 3);
  sampler.model.set_weights(Trainer(spec, p, 4).weights(), 0);
  const TrajectoryFragment f = sampled_fragment(sampler);
  AlignedFloats first;
  std::vector<std::vector<char>> shifts;
  for (int placement = 0; placement < 8; ++placement) {
    shifts.emplace_back(static_cast<std::size_t>(4 * placement + 4), 'x');
    Trainer trainer(spec, p, 4, 1 + placement % 2);
    trainer.train({f});
    trainer.train({f});
    if (placement == 0) {
      first = trainer.weights();
    } else {
      ASSERT_EQ(trainer.weights(), first) << "placement " << placement;
    }
  }
}

}  // namespace
}  // namespace swarmrl::learner
