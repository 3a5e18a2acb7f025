#include "ppo_loss.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "actor_critic.h"
#include "categorical.h"
#include "mlp.h"
#include "random.h"

namespace swarmrl::learner {
namespace {

// A random minibatch whose behaviour policy differs from the current one
// enough that some ratios fall outside the clip range and some value errors
// exceed vf_clip_param (so every branch of the loss is exercised).
struct Fixture {
  static constexpr int kObs = 6, kActions = 4, kBatch = 24;
  ModelSpec spec{kObs, kActions, {7, 5}, Activation::kTanh, {}};
  ActorCritic model{spec};
  std::vector<double> params, obs, old_logits, old_logp, adv, targets;
  std::vector<std::int32_t> actions;
  PpoLossParams loss{0.2, 1.5, 0.7, 0.05, 0.3};

  explicit Fixture(std::uint64_t seed) {
    Rng rng(seed);
    params.resize(model.num_params());
    for (auto& p : params) p = 0.6 * rng.normal();
    for (int i = 0; i < kObs * kBatch; ++i) obs.push_back(rng.normal());
    for (int i = 0; i < kActions * kBatch; ++i) old_logits.push_back(rng.normal());
    for (int t = 0; t < kBatch; ++t) {
      actions.push_back(static_cast<std::int32_t>(rng.below(kActions)));
      double lp[kActions];
      log_softmax(old_logits.data() + t * kActions, kActions, lp);
      old_logp.push_back(lp[actions.back()]);
      adv.push_back(rng.normal());
      targets.push_back(1.5 * rng.normal());
    }
  }

  PpoMinibatch<double> batch() const {
    return {kBatch, kActions, actions.data(), old_logp.data(), old_logits.data(), adv.data(), targets.data()};
  }

  // Full loss at `p`; with grad != nullptr also its gradient (backprop).
  PpoLossStats eval(const std::vector<double>& p, std::vector<double>* grad) const {
    MlpWorkspace<double> pw(model.policy(), kBatch), vw(model.value(), kBatch);
    mlp_forward(model.policy(), p.data(), obs.data(), kBatch, pw);
    mlp_forward(model.value(), p.data() + model.value_offset(), obs.data(), kBatch, vw);
    std::vector<double> dl(kActions * kBatch), dv(kBatch);
    const PpoLossStats s = ppo_loss(batch(), pw.output(), vw.output(), loss, dl.data(), dv.data());
    if (grad) {
      grad->assign(p.size(), 0.0);
      mlp_backward(model.policy(), p.data(), obs.data(), kBatch, dl.data(), pw, grad->data());
      mlp_backward(model.value(), p.data() + model.value_offset(), obs.data(), kBatch, dv.data(), vw,
                   grad->data() + model.value_offset());
    }
    return s;
  }
};

TEST(PpoLoss, FullLossGradientMatchesFiniteDifferences) {
  const Fixture f(17);
  std::vector<double> grad;
  const PpoLossStats s = f.eval(f.params, &grad);
  EXPECT_GT(s.clip_fraction, 0.0) << "fixture should clip some ratios";
  EXPECT_LT(s.vf_loss, f.loss.vf_clip_param);
  const double eps = 1e-6;
  int checked = 0;
  for (std::size_t i = 0; i < f.params.size(); ++i) {
    std::vector<double> plus = f.params, minus = f.params;
    plus[i] += eps;
    minus[i] -= eps;
    const double numeric = (f.eval(plus, nullptr).total_loss - f.eval(minus, nullptr).total_loss) / (2 * eps);
    EXPECT_NEAR(grad[i], numeric, 1e-6 + 1e-5 * std::abs(numeric)) << "parameter " << i;
    ++checked;
  }
  EXPECT_EQ(checked, f.model.num_params());
}

TEST(PpoLoss, EachTermGradientMatchesFiniteDifferences) {
  // Switch the terms on one at a time, so an error in one cannot hide behind another.
  for (int term = 0; term < 4; ++term) {
    Fixture f(100 + term);
    f.loss = PpoLossParams{0.2, 1.5, term == 1 ? 1.0 : 0.0, term == 3 ? 1.0 : 0.0, term == 2 ? 1.0 : 0.0};
    std::vector<double> grad;
    f.eval(f.params, &grad);
    for (std::size_t i = 0; i < f.params.size(); i += 3) {
      std::vector<double> plus = f.params, minus = f.params;
      plus[i] += 1e-6;
      minus[i] -= 1e-6;
      const double numeric = (f.eval(plus, nullptr).total_loss - f.eval(minus, nullptr).total_loss) / 2e-6;
      EXPECT_NEAR(grad[i], numeric, 1e-6 + 1e-5 * std::abs(numeric)) << "term " << term << " parameter " << i;
    }
  }
}

TEST(PpoLoss, HandComputedSingleSample) {
  // Two actions, logits (0, log 3): p = (1/4, 3/4). Behaviour p_old = (1/2, 1/2), action 1, A = 2.
  // ratio = 1.5 > 1 + 0.2: clipped objective 1.2 * 2 = 2.4 is the min -> no surrogate gradient.
  const double logits[2] = {0.0, std::log(3.0)};
  const double old_logits[2] = {0.0, 0.0};
  const std::int32_t action = 1;
  const double old_logp = std::log(0.5), adv = 2.0, target = 1.0, value = 4.0;
  const PpoMinibatch<double> batch{1, 2, &action, &old_logp, old_logits, &adv, &target};
  const PpoLossParams params{0.2, 10.0, 0.5, 0.1, 0.2};
  double dl[2], dv;
  const PpoLossStats s = ppo_loss(batch, logits, &value, params, dl, &dv);
  const double kl = 0.5 * std::log(0.5 / 0.25) + 0.5 * std::log(0.5 / 0.75);
  const double h = -(0.25 * std::log(0.25) + 0.75 * std::log(0.75));
  EXPECT_NEAR(s.policy_loss, -2.4, 1e-12);
  EXPECT_NEAR(s.vf_loss, 9.0, 1e-12);
  EXPECT_NEAR(s.kl, kl, 1e-12);
  EXPECT_NEAR(s.entropy, h, 1e-12);
  EXPECT_NEAR(s.total_loss, -2.4 + 0.5 * 9.0 + 0.2 * kl - 0.1 * h, 1e-12);
  EXPECT_DOUBLE_EQ(s.clip_fraction, 1.0);
  // dL/dz0 = beta (p0 - p_old0) + c_ent p0 (log p0 + H) (no surrogate term: clipped)
  EXPECT_NEAR(dl[0], 0.2 * (0.25 - 0.5) + 0.1 * 0.25 * (std::log(0.25) + h), 1e-12);
  EXPECT_NEAR(dl[0] + dl[1], 0.0, 1e-12);  // softmax gradients sum to zero
  EXPECT_NEAR(dv, 0.5 * 2 * 3.0, 1e-12);
}

TEST(PpoLoss, ValueClipStopsTheGradient) {
  const double logits[2] = {0, 0}, old_logits[2] = {0, 0};
  const std::int32_t action = 0;
  const double old_logp = std::log(0.5), adv = 1.0, target = 0.0, value = 5.0;  // error^2 = 25 > 10
  const PpoMinibatch<double> batch{1, 2, &action, &old_logp, old_logits, &adv, &target};
  double dl[2], dv;
  const PpoLossStats s = ppo_loss(batch, logits, &value, PpoLossParams{}, dl, &dv);
  EXPECT_DOUBLE_EQ(s.vf_loss, 10.0);
  EXPECT_DOUBLE_EQ(dv, 0.0);
  // Unclipped ratio 1: surrogate gradient -A (1 - p) on the taken action.
  EXPECT_NEAR(dl[0], -0.5, 1e-12);
}

TEST(PpoLoss, KlCoefficientAdaptsLikeRllib) {
  EXPECT_DOUBLE_EQ(adapt_kl_coeff(0.2, 0.021, 0.01), 0.30000000000000004);  // > 2x target: x1.5
  EXPECT_DOUBLE_EQ(adapt_kl_coeff(0.2, 0.0049, 0.01), 0.1);                 // < target/2: x0.5
  EXPECT_DOUBLE_EQ(adapt_kl_coeff(0.2, 0.01, 0.01), 0.2);                   // in between: unchanged
  EXPECT_DOUBLE_EQ(adapt_kl_coeff(0.2, 0.02, 0.01), 0.2);                   // boundaries unchanged
  EXPECT_DOUBLE_EQ(adapt_kl_coeff(0.2, 0.005, 0.01), 0.2);
}

}  // namespace
}  // namespace swarmrl::learner
