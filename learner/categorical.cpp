#include "learner/categorical.h"

#include <algorithm>
#include <cmath>

#include "env/rng.h"

namespace swarmrl::learner {

template <typename Scalar>
void log_softmax(const Scalar* logits, int n, Scalar* log_probs) {
  const Scalar max = *std::max_element(logits, logits + n);
  Scalar sum = 0;
  for (int i = 0; i < n; ++i) sum += std::exp(logits[i] - max);
  const Scalar log_z = max + std::log(sum);
  for (int i = 0; i < n; ++i) log_probs[i] = logits[i] - log_z;
}

int sample_action(const float* log_probs, int n, env::Rng& rng) {
  const float u = rng.uniform01_float();
  float cdf = 0.0f;
  for (int i = 0; i < n; ++i) {
    cdf += std::exp(log_probs[i]);
    if (u < cdf) return i;
  }
  // Rounding left the CDF just below 1: the last action with probability > 0.
  for (int i = n - 1; i > 0; --i) {
    if (std::exp(log_probs[i]) > 0.0f) return i;
  }
  return 0;
}

int greedy_action(const float* logits, int n) {
  return static_cast<int>(std::max_element(logits, logits + n) - logits);
}

template void log_softmax<float>(const float*, int, float*);
template void log_softmax<double>(const double*, int, double*);

}  // namespace swarmrl::learner
