#include "learner/ppo_loss.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "env/rng.h"
#include "learner/actor_critic.h"
#include "learner/categorical.h"
#include "learner/mlp.h"

namespace swarmrl::learner {
namespace {

// A random minibatch whose behaviour policy differs from the current one
// enough that some ratios fall outside the clip range and some value errors
// exceed vf_clip_param (so every branch of the loss is exercised).
struct Fixture {
  static constexpr int kObs = 6, kActions = 4, kBatch = 24;
  ModelSpec spec{kObs, kActions, {7, 5}, Activation::kTanh, {}};
  ActorCritic model{spec};
  std::vector<double> params, obs, old_logits, old_log_probs, old_logp, adv, targets;
  std::vector<std::int32_t> actions;
  PpoLossParams loss{0.2, 1.5, 0.7, 0.05, 0.3};

  explicit Fixture(std::uint64_t seed) {
    env::Rng rng(seed);
    params.resize(model.num_params());
    for (auto& p : params) p = 0.6 * rng.normal();
    for (int i = 0; i < kObs * kBatch; ++i) obs.push_back(rng.normal());
    for (int i = 0; i < kActions * kBatch; ++i) old_logits.push_back(rng.normal());
    for (int t = 0; t < kBatch; ++t) {
      actions.push_back(static_cast<std::int32_t>(rng.uniform_int(kActions)));
      double lp[kActions];
      log_softmax(old_logits.data() + t * kActions, kActions, lp);
      old_log_probs.insert(old_log_probs.end(), lp, lp + kActions);
      old_logp.push_back(lp[actions.back()]);
      adv.push_back(rng.normal());
      targets.push_back(1.5 * rng.normal());
    }
  }

  PpoMinibatch<double> batch() const {
    return {kBatch,     kActions,      actions.data(), old_logp.data(), old_log_probs.data(),
            adv.data(), targets.data()};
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
      mlp_backward(model.value(), p.data() + model.value_offset(), obs.data(), kBatch, dv.data(),
                   vw, grad->data() + model.value_offset());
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
    const double numeric =
        (f.eval(plus, nullptr).total_loss - f.eval(minus, nullptr).total_loss) / (2 * eps);
    EXPECT_NEAR(grad[i], numeric, 1e-6 + 1e-5 * std::abs(numeric)) << "parameter " << i;
    ++checked;
  }
  EXPECT_EQ(checked, f.model.num_params());
}

TEST(PpoLoss, EachTermGradientMatchesFiniteDifferences) {
  // Switch the terms on one at a time, so an error in one cannot hide behind another.
  for (int term = 0; term < 4; ++term) {
    Fixture f(100 + term);
    f.loss = PpoLossParams{0.2, 1.5, term == 1 ? 1.0 : 0.0, term == 3 ? 1.0 : 0.0,
                           term == 2 ? 1.0 : 0.0};
    std::vector<double> grad;
    f.eval(f.params, &grad);
    for (std::size_t i = 0; i < f.params.size(); i += 3) {
      std::vector<double> plus = f.params, minus = f.params;
      plus[i] += 1e-6;
      minus[i] -= 1e-6;
      const double numeric =
          (f.eval(plus, nullptr).total_loss - f.eval(minus, nullptr).total_loss) / 2e-6;
      EXPECT_NEAR(grad[i], numeric, 1e-6 + 1e-5 * std::abs(numeric))
          << "term " << term << " parameter " << i;
    }
  }
}

TEST(PpoLoss, HandComputedSingleSample) {
  // Two actions, logits (0, log 3): p = (1/4, 3/4). Behaviour p_old = (1/2, 1/2), action 1, A = 2.
  // ratio = 1.5 > 1 + 0.2: clipped objective 1.2 * 2 = 2.4 is the min -> no surrogate gradient.
  const double logits[2] = {0.0, std::log(3.0)};
  const double old_log_probs[2] = {std::log(0.5), std::log(0.5)};
  const std::int32_t action = 1;
  const double old_logp = std::log(0.5), adv = 2.0, target = 1.0, value = 4.0;
  const PpoMinibatch<double> batch{1, 2, &action, &old_logp, old_log_probs, &adv, &target};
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
  const double logits[2] = {0, 0}, old_log_probs[2] = {std::log(0.5), std::log(0.5)};
  const std::int32_t action = 0;
  const double old_logp = std::log(0.5), adv = 1.0, target = 0.0, value = 5.0;  // error^2 = 25 > 10
  const PpoMinibatch<double> batch{1, 2, &action, &old_logp, old_log_probs, &adv, &target};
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

// A minibatch of two-action samples whose policy terms vanish (uniform
// logits equal to the behaviour's, zero advantages, kl_coeff 0), so the loss
// is vf_loss_coeff * L_vf alone.
struct ValueOnlyBatch {
  static constexpr int kActions = 2;
  std::vector<double> v_old, targets, logits, old_logp, adv;
  std::vector<std::int32_t> actions;
  std::vector<double> d_logits, d_values;
  ValueOnlyBatch(std::vector<double> old_values, std::vector<double> value_targets)
      : v_old(std::move(old_values)),
        targets(std::move(value_targets)),
        logits(v_old.size() * kActions, 0.0),
        old_logp(v_old.size(), std::log(0.5)),
        adv(v_old.size(), 0.0),
        actions(v_old.size(), 0),
        d_logits(v_old.size() * kActions),
        d_values(v_old.size()) {}
  PpoMinibatch<double> batch(bool with_old_values = true) const {
    PpoMinibatch<double> b{static_cast<int>(v_old.size()),
                           kActions,
                           actions.data(),
                           old_logp.data(),
                           logits.data(),
                           adv.data(),
                           targets.data()};
    if (with_old_values) b.old_values = v_old.data();
    return b;
  }
  PpoLossStats loss(const std::vector<double>& values, const PpoLossParams& p) {
    return ppo_loss(batch(), logits.data(), values.data(), p, d_logits.data(), d_values.data());
  }
};

PpoLossParams value_clip_params(VfClipMode mode, double vf_clip_param, double vf_loss_coeff) {
  PpoLossParams p;
  p.vf_clip_param = vf_clip_param;
  p.vf_loss_coeff = vf_loss_coeff;
  p.kl_coeff = 0.0;
  p.vf_clip = mode;
  return p;
}

// ppo.vf_clip by hand on three samples (V, V_old, R), vf_clip_param c = 0.5,
// vf_loss_coeff 1, so dLoss/dV = 2 * err / 3 on the branch taken:
//   (3, 1, 2):   change 2 -> 0.5, clipped V 1.5: max(1, 0.25) = 1, d = 2/3
//   (1.2, 1, 3): change 0.2 inside the clip: both 3.24, d = -3.6/3 = -1.2
//   (2.5, 1, 4): clipped V 1.5: max(2.25, 6.25) = 6.25 on the clipped
//                branch, which does not move with V: d = 0
// SQUARED_ERROR clamps each squared error to c instead (all three above 0.5:
// loss 0.5, no gradient); with c = 10 it is the plain mean (1 + 3.24 + 2.25) / 3.
TEST(PpoLoss, ValueClipModesByHand) {
  ValueOnlyBatch b({1, 1, 1}, {2, 3, 4});
  const std::vector<double> v = {3, 1.2, 2.5};
  PpoLossStats s = b.loss(v, value_clip_params(VfClipMode::kValueChange, 0.5, 1.0));
  EXPECT_NEAR(s.vf_loss, (1 + 3.24 + 6.25) / 3, 1e-12);
  EXPECT_NEAR(b.d_values[0], 2.0 / 3, 1e-12);
  EXPECT_NEAR(b.d_values[1], -1.2, 1e-12);
  EXPECT_EQ(b.d_values[2], 0.0);

  s = b.loss(v, value_clip_params(VfClipMode::kSquaredError, 0.5, 1.0));
  EXPECT_NEAR(s.vf_loss, 0.5, 1e-12);
  for (double d : b.d_values) EXPECT_EQ(d, 0.0);
  s = b.loss(v, value_clip_params(VfClipMode::kSquaredError, 10, 1.0));
  EXPECT_NEAR(s.vf_loss, (1 + 3.24 + 2.25) / 3, 1e-12);
  EXPECT_NEAR(b.d_values[2], 2 * -1.5 / 3, 1e-12);

  // VALUE_CHANGE needs the behaviour values.
  EXPECT_THROW(ppo_loss(b.batch(false), b.logits.data(), v.data(),
                        value_clip_params(VfClipMode::kValueChange, 0.5, 1.0), b.d_logits.data(),
                        b.d_values.data()),
               std::invalid_argument);
}

// The gradient of VALUE_CHANGE, away from its kinks, matches finite
// differences of the loss in V (samples: inside the clip, clipped branch
// taken, clip active but unclipped branch taken, inside).
TEST(PpoLoss, ValueChangeGradientMatchesFiniteDifferences) {
  ValueOnlyBatch b({0.0, 0.0, 1.0, 1.0}, {1.0, -3.0, 0.0, 1.5});
  const std::vector<double> v = {0.3, -1.0, 2.2, 0.9};
  const PpoLossParams p = value_clip_params(VfClipMode::kValueChange, 0.5, 0.7);
  b.loss(v, p);
  const std::vector<double> analytic = b.d_values;
  for (std::size_t t = 0; t < v.size(); ++t) {
    std::vector<double> plus = v, minus = v;
    plus[t] += 1e-6;
    minus[t] -= 1e-6;
    const double numeric = (b.loss(plus, p).total_loss - b.loss(minus, p).total_loss) / 2e-6;
    EXPECT_NEAR(analytic[t], numeric, 1e-6) << "sample " << t;
  }
}

}  // namespace
}  // namespace swarmrl::learner
