// A fully connected network whose parameters live in one flat vector (so the
// weights travel as one message), with batched forward and backward passes
// that are GEMMs into preallocated buffers.
//
// Layout: a batch is a column-major (features x batch) matrix, i.e. one
// sample's features are contiguous, exactly like the env's observation rows.
// Layer l computes Z = W_l * A + b_l (W_l: out x in, column-major), then the
// activation on every hidden layer; the output layer is linear. In the flat
// vector each layer stores W_l (column-major) followed by b_l.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace swarmrl::env {
class Rng;
}

namespace swarmrl::learner {

enum class Activation { kTanh, kRelu };

template <typename Scalar>
using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

class Mlp {
 public:
  Mlp() = default;
  Mlp(int input_size, std::vector<int> hidden_sizes, int output_size, Activation activation);

  int input_size() const { return sizes_.front(); }
  int output_size() const { return sizes_.back(); }
  int num_layers() const { return static_cast<int>(sizes_.size()) - 1; }
  int layer_in(int l) const { return sizes_[l]; }
  int layer_out(int l) const { return sizes_[l + 1]; }
  std::int64_t weight_offset(int l) const { return offsets_[l]; }
  std::int64_t bias_offset(int l) const {
    return offsets_[l] + std::int64_t{sizes_[l]} * sizes_[l + 1];
  }
  std::int64_t num_params() const { return offsets_.back(); }
  Activation activation() const { return activation_; }
  // Multiply-adds of one forward pass of one sample.
  std::int64_t macs_per_sample() const;

  // RLlib's "normc" initialisation: each output unit's weight row is normal
  // with norm `hidden_std` (hidden layers) or `output_std` (output layer);
  // biases 0.
  void init(float* params, env::Rng& rng, float hidden_std, float output_std) const;

 private:
  std::vector<int> sizes_{1, 1};
  std::vector<std::int64_t> offsets_{0, 2};
  Activation activation_ = Activation::kTanh;
};

// Per-batch buffers of one Mlp: activations of every layer and the deltas of
// the backward pass, sized once for `max_batch` samples.
template <typename Scalar>
class MlpWorkspace {
 public:
  MlpWorkspace() = default;
  MlpWorkspace(const Mlp& mlp, int max_batch);

  int max_batch() const { return max_batch_; }
  // Output of the last forward pass: (output_size x batch), column-major.
  const Scalar* output() const { return activations_.back().data(); }
  Scalar* output() { return activations_.back().data(); }

 private:
  template <typename S>
  friend void mlp_forward(const Mlp&, const S*, const S*, int, MlpWorkspace<S>&);
  template <typename S>
  friend void mlp_backward(const Mlp&, const S*, const S*, int, const S*, MlpWorkspace<S>&, S*);

  int max_batch_ = 0;
  std::vector<Matrix<Scalar>> activations_;  // post-activation of layer l (last: output)
  std::vector<Matrix<Scalar>> deltas_;       // dLoss/dZ of layer l
};

// Forward pass of `batch` samples (input: input_size x batch, column-major).
template <typename Scalar>
void mlp_forward(const Mlp& mlp, const Scalar* params, const Scalar* input, int batch,
                 MlpWorkspace<Scalar>& ws);

// Backward pass after mlp_forward on the same input: given dLoss/dOutput
// (output_size x batch), ADDS dLoss/dParams into `grad` (num_params values).
template <typename Scalar>
void mlp_backward(const Mlp& mlp, const Scalar* params, const Scalar* input, int batch,
                  const Scalar* d_output, MlpWorkspace<Scalar>& ws, Scalar* grad);

}  // namespace swarmrl::learner
