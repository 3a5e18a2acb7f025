#include "learner/mlp.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "env/rng.h"

namespace swarmrl::learner {

Mlp::Mlp(int input_size, std::vector<int> hidden_sizes, int output_size, Activation activation)
    : activation_(activation) {
  sizes_.clear();
  sizes_.push_back(input_size);
  for (int h : hidden_sizes) sizes_.push_back(h);
  sizes_.push_back(output_size);
  for (int s : sizes_) {
    if (s <= 0)
      throw std::invalid_argument("Mlp: layer sizes must be positive, got " + std::to_string(s));
  }
  offsets_.assign(1, 0);
  for (int l = 0; l + 1 < static_cast<int>(sizes_.size()); ++l) {
    offsets_.push_back(offsets_.back() + std::int64_t{sizes_[l]} * sizes_[l + 1] + sizes_[l + 1]);
  }
}

std::int64_t Mlp::macs_per_sample() const {
  std::int64_t macs = 0;
  for (int l = 0; l < num_layers(); ++l) macs += std::int64_t{layer_in(l)} * layer_out(l);
  return macs;
}

void Mlp::init(float* params, env::Rng& rng, float hidden_std, float output_std) const {
  for (int l = 0; l < num_layers(); ++l) {
    const int in = layer_in(l);
    const int out = layer_out(l);
    const float std = l + 1 == num_layers() ? output_std : hidden_std;
    Eigen::Map<Matrix<float>> w(params + weight_offset(l), out, in);
    for (int i = 0; i < out; ++i) {
      double norm2 = 0.0;
      for (int j = 0; j < in; ++j) {
        const double v = rng.normal();
        w(i, j) = static_cast<float>(v);
        norm2 += v * v;
      }
      const float scale = static_cast<float>(std / std::sqrt(std::max(norm2, 1e-12)));
      w.row(i) *= scale;
    }
    Eigen::Map<Eigen::VectorXf>(params + bias_offset(l), out).setZero();
  }
}

template <typename Scalar>
MlpWorkspace<Scalar>::MlpWorkspace(const Mlp& mlp, int max_batch) : max_batch_(max_batch) {
  for (int l = 0; l < mlp.num_layers(); ++l) {
    activations_.emplace_back(mlp.layer_out(l), max_batch);
    deltas_.emplace_back(mlp.layer_out(l), max_batch);
  }
}

template <typename Scalar>
void mlp_forward(const Mlp& mlp, const Scalar* params, const Scalar* input, int batch,
                 MlpWorkspace<Scalar>& ws) {
  using Mat = Matrix<Scalar>;
  using Vec = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  if (batch > ws.max_batch_) throw std::invalid_argument("mlp_forward: batch exceeds workspace");
  for (int l = 0; l < mlp.num_layers(); ++l) {
    const int in = mlp.layer_in(l);
    const int out = mlp.layer_out(l);
    Eigen::Map<const Mat> w(params + mlp.weight_offset(l), out, in);
    Eigen::Map<const Vec> b(params + mlp.bias_offset(l), out);
    Eigen::Map<Mat> z(ws.activations_[l].data(), out, batch);
    if (l == 0) {
      z.noalias() = w * Eigen::Map<const Mat>(input, in, batch);
    } else {
      z.noalias() = w * Eigen::Map<const Mat>(ws.activations_[l - 1].data(), in, batch);
    }
    z.colwise() += b;
    if (l + 1 < mlp.num_layers()) {
      if (mlp.activation() == Activation::kTanh) {
        z = z.array().tanh();
      } else {
        z = z.array().max(Scalar(0));
      }
    }
  }
}

template <typename Scalar>
void mlp_backward(const Mlp& mlp, const Scalar* params, const Scalar* input, int batch,
                  const Scalar* d_output, MlpWorkspace<Scalar>& ws, Scalar* grad) {
  using Mat = Matrix<Scalar>;
  using Vec = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  const int last = mlp.num_layers() - 1;
  Eigen::Map<Mat>(ws.deltas_[last].data(), mlp.output_size(), batch) =
      Eigen::Map<const Mat>(d_output, mlp.output_size(), batch);
  for (int l = last; l >= 0; --l) {
    const int in = mlp.layer_in(l);
    const int out = mlp.layer_out(l);
    Eigen::Map<const Mat> delta(ws.deltas_[l].data(), out, batch);
    Eigen::Map<const Mat> a_prev(l == 0 ? input : ws.activations_[l - 1].data(), in, batch);
    Eigen::Map<Mat> dw(grad + mlp.weight_offset(l), out, in);
    Eigen::Map<Vec> db(grad + mlp.bias_offset(l), out);
    dw.noalias() += delta * a_prev.transpose();
    db.noalias() += delta.rowwise().sum();
    if (l == 0) break;
    // dLoss/dA_{l-1} = W^T delta, then through the activation of layer l-1.
    Eigen::Map<const Mat> w(params + mlp.weight_offset(l), out, in);
    Eigen::Map<Mat> d_prev(ws.deltas_[l - 1].data(), in, batch);
    d_prev.noalias() = w.transpose() * delta;
    if (mlp.activation() == Activation::kTanh) {
      d_prev.array() *= Scalar(1) - a_prev.array().square();
    } else {
      d_prev.array() *= (a_prev.array() > Scalar(0)).template cast<Scalar>();
    }
  }
}

template class MlpWorkspace<float>;
template class MlpWorkspace<double>;
template void mlp_forward<float>(const Mlp&, const float*, const float*, int, MlpWorkspace<float>&);
template void mlp_forward<double>(const Mlp&, const double*, const double*, int,
                                  MlpWorkspace<double>&);
template void mlp_backward<float>(const Mlp&, const float*, const float*, int, const float*,
                                  MlpWorkspace<float>&, float*);
template void mlp_backward<double>(const Mlp&, const double*, const double*, int, const double*,
                                   MlpWorkspace<double>&, double*);

}  // namespace swarmrl::learner
