// Adam (Kingma & Ba 2015) with PyTorch's defaults (beta1 0.9, beta2 0.999,
// eps 1e-8) over a flat parameter vector, and global-norm gradient clipping.
#pragma once

#include <cstdint>
#include <vector>

#include "learner/aligned_floats.h"

namespace swarmrl::learner {

class Adam {
 public:
  Adam() = default;
  Adam(std::size_t num_params, double lr, double beta1 = 0.9, double beta2 = 0.999,
       double eps = 1e-8);

  // params -= lr * m_hat / (sqrt(v_hat) + eps) with the bias-corrected moments.
  void step(float* params, const float* grad);
  // The same step in parts, for parameters updated on two threads: begin_step()
  // once, then update() over disjoint ranges [begin, end) that cover them all.
  void begin_step();
  void update(float* params, const float* grad, std::size_t begin, std::size_t end);

  void set_lr(double lr) { lr_ = lr; }
  double lr() const { return lr_; }
  std::int64_t steps() const { return t_; }
  const AlignedFloats& m() const { return m_; }
  const AlignedFloats& v() const { return v_; }
  // Restores moments and step count (from a checkpoint); sizes must match.
  void restore(std::vector<float> m, std::vector<float> v, std::int64_t steps);

 private:
  double lr_ = 1e-3, beta1_ = 0.9, beta2_ = 0.999, eps_ = 1e-8;
  std::int64_t t_ = 0;
  float step_size_ = 0.0f, inv_sqrt_bias2_ = 1.0f;  // of step t_, set by begin_step()
  AlignedFloats m_, v_;
};

// Global-norm gradient clipping in parts, for a gradient updated on two
// threads: the sum of squares of each part (in double), then the factor a
// gradient of L2 norm `norm` is scaled by so its norm is at most max_norm
// (1: within it, or max_norm <= 0, no clip).
double sum_of_squares(const float* grad, std::size_t n);
float clip_factor(double norm, double max_norm);

}  // namespace swarmrl::learner
