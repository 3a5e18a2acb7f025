#include "learner/mlp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "env/rng.h"

namespace swarmrl::learner {
namespace {

// A loss with a known gradient: L = sum_ij c_ij * out_ij.
double weighted_output(const Mlp& mlp, const std::vector<double>& params, const std::vector<double>& x,
                       int batch, const std::vector<double>& c) {
  MlpWorkspace<double> ws(mlp, batch);
  mlp_forward(mlp, params.data(), x.data(), batch, ws);
  double loss = 0;
  for (int i = 0; i < mlp.output_size() * batch; ++i) loss += c[i] * ws.output()[i];
  return loss;
}

std::vector<double> random_vector(std::size_t n, env::Rng& rng, double scale = 1.0) {
  std::vector<double> v(n);
  for (auto& x : v) x = scale * rng.normal();
  return v;
}

void check_gradients(Activation activation) {
  env::Rng rng(7);
  const Mlp mlp(5, {6, 4}, 3, activation);
  const int batch = 7;
  std::vector<double> params = random_vector(mlp.num_params(), rng, 0.7);
  const std::vector<double> x = random_vector(5 * batch, rng);
  const std::vector<double> c = random_vector(3 * batch, rng);

  MlpWorkspace<double> ws(mlp, batch);
  mlp_forward(mlp, params.data(), x.data(), batch, ws);
  std::vector<double> grad(mlp.num_params(), 0.0);
  mlp_backward(mlp, params.data(), x.data(), batch, c.data(), ws, grad.data());

  // Every parameter of every layer (weights and biases) against central differences.
  const double eps = 1e-6;
  for (int l = 0; l < mlp.num_layers(); ++l) {
    const std::int64_t begin = mlp.weight_offset(l);
    const std::int64_t end = mlp.bias_offset(l) + mlp.layer_out(l);
    for (std::int64_t i = begin; i < end; ++i) {
      std::vector<double> plus = params, minus = params;
      plus[i] += eps;
      minus[i] -= eps;
      const double numeric = (weighted_output(mlp, plus, x, batch, c) - weighted_output(mlp, minus, x, batch, c)) / (2 * eps);
      EXPECT_NEAR(grad[i], numeric, 1e-6 * std::max(1.0, std::abs(numeric)))
          << "layer " << l << " param " << (i - begin) << (i >= mlp.bias_offset(l) ? " (bias)" : " (weight)");
    }
  }
}

TEST(Mlp, ParameterLayoutIsFlat) {
  const Mlp mlp(135, {256, 256}, 4, Activation::kTanh);
  EXPECT_EQ(mlp.num_layers(), 3);
  EXPECT_EQ(mlp.num_params(), 135 * 256 + 256 + 256 * 256 + 256 + 256 * 4 + 4);
  EXPECT_EQ(mlp.weight_offset(1), 135 * 256 + 256);
  EXPECT_EQ(mlp.bias_offset(2), mlp.weight_offset(2) + 256 * 4);
}

TEST(Mlp, ForwardMatchesScalarLoops) {
  env::Rng rng(3);
  const Mlp mlp(3, {4}, 2, Activation::kTanh);
  const std::vector<double> params = random_vector(mlp.num_params(), rng);
  const std::vector<double> x = random_vector(3 * 2, rng);
  MlpWorkspace<double> ws(mlp, 2);
  mlp_forward(mlp, params.data(), x.data(), 2, ws);
  for (int s = 0; s < 2; ++s) {
    double hidden[4];
    for (int i = 0; i < 4; ++i) {
      double z = params[mlp.bias_offset(0) + i];
      for (int j = 0; j < 3; ++j) z += params[mlp.weight_offset(0) + j * 4 + i] * x[s * 3 + j];  // column-major W
      hidden[i] = std::tanh(z);
    }
    for (int i = 0; i < 2; ++i) {
      double z = params[mlp.bias_offset(1) + i];
      for (int j = 0; j < 4; ++j) z += params[mlp.weight_offset(1) + j * 2 + i] * hidden[j];
      EXPECT_NEAR(ws.output()[s * 2 + i], z, 1e-12);
    }
  }
}

TEST(Mlp, TanhGradientsMatchFiniteDifferences) { check_gradients(Activation::kTanh); }
TEST(Mlp, ReluGradientsMatchFiniteDifferences) { check_gradients(Activation::kRelu); }

TEST(Mlp, LinearNetworkGradient) {
  // No hidden layer: out = W x + b, dL/dW = c x^T exactly.
  const Mlp mlp(2, {}, 1, Activation::kTanh);
  const std::vector<double> params{0.5, -1.0, 0.25};  // W = [0.5 -1], b = 0.25
  const std::vector<double> x{2.0, 3.0};
  MlpWorkspace<double> ws(mlp, 1);
  mlp_forward(mlp, params.data(), x.data(), 1, ws);
  EXPECT_DOUBLE_EQ(ws.output()[0], 0.5 * 2 - 3 + 0.25);
  std::vector<double> grad(3, 0.0);
  const double c = 2.0;
  mlp_backward(mlp, params.data(), x.data(), 1, &c, ws, grad.data());
  EXPECT_DOUBLE_EQ(grad[0], 4.0);
  EXPECT_DOUBLE_EQ(grad[1], 6.0);
  EXPECT_DOUBLE_EQ(grad[2], 2.0);
}

TEST(Mlp, FloatMatchesDouble) {
  env::Rng rng(11);
  const Mlp mlp(10, {16, 16}, 4, Activation::kTanh);
  std::vector<float> pf(mlp.num_params());
  mlp.init(pf.data(), rng, 1.0f, 0.5f);
  const std::vector<double> pd(pf.begin(), pf.end());
  const std::vector<double> xd = random_vector(10 * 5, rng);
  const std::vector<float> xf(xd.begin(), xd.end());
  MlpWorkspace<float> wf(mlp, 5);
  MlpWorkspace<double> wd(mlp, 5);
  mlp_forward(mlp, pf.data(), xf.data(), 5, wf);
  mlp_forward(mlp, pd.data(), xd.data(), 5, wd);
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(wf.output()[i], wd.output()[i], 1e-4);
}

TEST(Mlp, NormcInitGivesUnitRows) {
  env::Rng rng(5);
  const Mlp mlp(8, {6}, 3, Activation::kTanh);
  std::vector<float> p(mlp.num_params());
  mlp.init(p.data(), rng, 1.0f, 0.01f);
  Eigen::Map<Matrix<float>> w0(p.data() + mlp.weight_offset(0), 6, 8);
  Eigen::Map<Matrix<float>> w1(p.data() + mlp.weight_offset(1), 3, 6);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(w0.row(i).norm(), 1.0f, 1e-5);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(w1.row(i).norm(), 0.01f, 1e-7);
  EXPECT_EQ(p[mlp.bias_offset(0)], 0.0f);
}

}  // namespace
}  // namespace swarmrl::learner
