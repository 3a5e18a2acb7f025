#include "learner/adam.h"

#include <Eigen/Core>

#include <cmath>
#include <stdexcept>
#include <string>

namespace swarmrl::learner {

Adam::Adam(std::size_t num_params, double lr, double beta1, double beta2, double eps)
    : lr_(lr), beta1_(beta1), beta2_(beta2), eps_(eps), m_(num_params, 0.0f), v_(num_params, 0.0f) {}

void Adam::step(float* params, const float* grad) {
  ++t_;
  const auto n = static_cast<Eigen::Index>(m_.size());
  Eigen::Map<Eigen::ArrayXf> p(params, n);
  Eigen::Map<const Eigen::ArrayXf> g(grad, n);
  Eigen::Map<Eigen::ArrayXf> m(m_.data(), n);
  Eigen::Map<Eigen::ArrayXf> v(v_.data(), n);
  const float b1 = static_cast<float>(beta1_);
  const float b2 = static_cast<float>(beta2_);
  m = b1 * m + (1.0f - b1) * g;
  v = b2 * v + (1.0f - b2) * g.square();
  const double bias1 = 1.0 - std::pow(beta1_, static_cast<double>(t_));
  const double bias2 = 1.0 - std::pow(beta2_, static_cast<double>(t_));
  // PyTorch's form: p -= (lr / bias1) * m / (sqrt(v) / sqrt(bias2) + eps).
  const float step_size = static_cast<float>(lr_ / bias1);
  const float inv_sqrt_bias2 = static_cast<float>(1.0 / std::sqrt(bias2));
  const float eps = static_cast<float>(eps_);
  p -= step_size * m / (v.sqrt() * inv_sqrt_bias2 + eps);
}

void Adam::restore(std::vector<float> m, std::vector<float> v, std::int64_t steps) {
  if (m.size() != m_.size() || v.size() != v_.size()) {
    throw std::invalid_argument("Adam state has " + std::to_string(m.size()) +
                                " moments, the model has " + std::to_string(m_.size()) +
                                " parameters");
  }
  m_ = std::move(m);
  v_ = std::move(v);
  t_ = steps;
}

double clip_grad_norm(float* grad, std::size_t n, double max_norm) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += double{grad[i]} * grad[i];
  const double norm = std::sqrt(sum);
  if (max_norm > 0.0 && norm > max_norm) {
    const float scale = static_cast<float>(max_norm / (norm + 1e-6));
    for (std::size_t i = 0; i < n; ++i) grad[i] *= scale;
  }
  return norm;
}

}  // namespace swarmrl::learner
