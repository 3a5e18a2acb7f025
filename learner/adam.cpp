#include "learner/adam.h"

#include <Eigen/Core>

#include <cmath>
#include <stdexcept>
#include <string>

namespace swarmrl::learner {

Adam::Adam(std::size_t num_params, double lr, double beta1, double beta2, double eps)
    : lr_(lr),
      beta1_(beta1),
      beta2_(beta2),
      eps_(eps),
      m_(num_params, 0.0f),
      v_(num_params, 0.0f) {}

void Adam::step(float* params, const float* grad) {
  begin_step();
  update(params, grad, 0, m_.size());
}

void Adam::begin_step() {
  ++t_;
  const double bias1 = 1.0 - std::pow(beta1_, static_cast<double>(t_));
  const double bias2 = 1.0 - std::pow(beta2_, static_cast<double>(t_));
  // PyTorch's form: p -= (lr / bias1) * m / (sqrt(v) / sqrt(bias2) + eps).
  step_size_ = static_cast<float>(lr_ / bias1);
  inv_sqrt_bias2_ = static_cast<float>(1.0 / std::sqrt(bias2));
}

void Adam::update(float* params, const float* grad, std::size_t begin, std::size_t end) {
  const auto n = static_cast<Eigen::Index>(end - begin);
  Eigen::Map<Eigen::ArrayXf> p(params + begin, n);
  Eigen::Map<const Eigen::ArrayXf> g(grad + begin, n);
  Eigen::Map<Eigen::ArrayXf> m(m_.data() + begin, n);
  Eigen::Map<Eigen::ArrayXf> v(v_.data() + begin, n);
  const float b1 = static_cast<float>(beta1_);
  const float b2 = static_cast<float>(beta2_);
  m = b1 * m + (1.0f - b1) * g;
  v = b2 * v + (1.0f - b2) * g.square();
  const float eps = static_cast<float>(eps_);
  p -= step_size_ * m / (v.sqrt() * inv_sqrt_bias2_ + eps);
}

void Adam::restore(std::vector<float> m, std::vector<float> v, std::int64_t steps) {
  if (m.size() != m_.size() || v.size() != v_.size()) {
    throw std::invalid_argument("Adam state has " + std::to_string(m.size()) +
                                " moments, the model has " + std::to_string(m_.size()) +
                                " parameters");
  }
  m_.assign(m.begin(), m.end());
  v_.assign(v.begin(), v.end());
  t_ = steps;
}

double sum_of_squares(const float* grad, std::size_t n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += double{grad[i]} * grad[i];
  return sum;
}

float clip_factor(double norm, double max_norm) {
  return max_norm > 0.0 && norm > max_norm ? static_cast<float>(max_norm / (norm + 1e-6)) : 1.0f;
}

}  // namespace swarmrl::learner
