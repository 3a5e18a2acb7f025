// Adam (Kingma & Ba 2015) with PyTorch's defaults (beta1 0.9, beta2 0.999,
// eps 1e-8) over a flat parameter vector, and global-norm gradient clipping.
#pragma once

#include <cstdint>
#include <vector>

namespace swarmrl::learner {

class Adam {
 public:
  Adam() = default;
  Adam(std::size_t num_params, double lr, double beta1 = 0.9, double beta2 = 0.999,
       double eps = 1e-8);

  // params -= lr * m_hat / (sqrt(v_hat) + eps) with the bias-corrected moments.
  void step(float* params, const float* grad);

  void set_lr(double lr) { lr_ = lr; }
  double lr() const { return lr_; }
  std::int64_t steps() const { return t_; }
  const std::vector<float>& m() const { return m_; }
  const std::vector<float>& v() const { return v_; }
  // Restores moments and step count (from a checkpoint); sizes must match.
  void restore(std::vector<float> m, std::vector<float> v, std::int64_t steps);

 private:
  double lr_ = 1e-3, beta1_ = 0.9, beta2_ = 0.999, eps_ = 1e-8;
  std::int64_t t_ = 0;
  std::vector<float> m_, v_;
};

// Scales grad so its L2 norm is at most max_norm (max_norm <= 0: no clip).
// Returns the norm before clipping.
double clip_grad_norm(float* grad, std::size_t n, double max_norm);

}  // namespace swarmrl::learner
