// RLlib's MeanStdFilter (`observation_filter: "MeanStdFilter"`): every
// observation feature is standardised by the running mean and standard
// deviation of all observations trained on so far, then clipped to
// [-10, 10]: y = clip((x - mean) / (std + 1e-8), -10, 10), std unbiased.
//
// Where its figures live: the shift (mean) and scale (1 / (std + 1e-8)) of
// each feature are the last 2 * obs_size entries of the model's flat weights
// (actor_critic.h), so the actors, a checkpoint and an evaluation apply the
// very statistics of the policy version they hold. The learner keeps the
// running sums (ObservationStats) and writes them into the weights after
// each update.
#pragma once

#include <cstdint>
#include <vector>

namespace swarmrl::learner {

inline constexpr float kObservationClip = 10.0f;  // RLlib's MeanStdFilter clip
inline constexpr double kObservationStdEpsilon = 1e-8;

// Welford's running mean and sum of squared deviations per feature, in
// double, merged batch by batch (Chan et al.'s parallel formula).
class ObservationStats {
 public:
  ObservationStats() = default;
  explicit ObservationStats(int width);
  // A saved state (a checkpoint's); throws std::invalid_argument if the
  // arrays do not have `width` entries or the count is negative.
  ObservationStats(int width, std::int64_t count, std::vector<double> mean, std::vector<double> m2);

  int width() const { return static_cast<int>(mean_.size()); }
  std::int64_t count() const { return count_; }
  const std::vector<double>& mean() const { return mean_; }
  const std::vector<double>& m2() const { return m2_; }
  // Unbiased variance of feature j (0 while fewer than 2 observations).
  double variance(int j) const;

  // Adds `n` observations, row per observation (`width` floats each).
  void push(const float* rows, std::int64_t n);

  // shift[j] = mean, scale[j] = 1 / (std + 1e-8): what the filter applies.
  void write_filter(float* shift, float* scale) const;

 private:
  std::int64_t count_ = 0;
  std::vector<double> mean_, m2_;
  std::vector<double> batch_mean_, batch_m2_;  // push()'s scratch, sized once
};

// out = clip((in - shift) * scale, -10, 10) for `n` rows of `width` features
// (in place allowed).
void apply_observation_filter(const float* shift, const float* scale, int width, int n,
                              const float* in, float* out);

}  // namespace swarmrl::learner
