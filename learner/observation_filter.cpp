#include "learner/observation_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarmrl::learner {

ObservationStats::ObservationStats(int width)
    : mean_(static_cast<std::size_t>(width), 0.0),
      m2_(mean_.size(), 0.0),
      batch_mean_(mean_.size()),
      batch_m2_(mean_.size()) {}

ObservationStats::ObservationStats(int width, std::int64_t count, std::vector<double> mean,
                                   std::vector<double> m2)
    : ObservationStats(width) {
  if (count < 0 || static_cast<int>(mean.size()) != width || static_cast<int>(m2.size()) != width) {
    throw std::invalid_argument(
        "observation filter statistics: " + std::to_string(count) + " observations with " +
        std::to_string(mean.size()) + " means and " + std::to_string(m2.size()) +
        " squared deviations; expected " + std::to_string(width) + " of each and a count >= 0");
  }
  count_ = count;
  mean_ = std::move(mean);
  m2_ = std::move(m2);
}

double ObservationStats::variance(int j) const {
  return count_ < 2 ? 0.0 : m2_[static_cast<std::size_t>(j)] / static_cast<double>(count_ - 1);
}

void ObservationStats::push(const float* rows, std::int64_t n) {
  if (n <= 0) return;
  const std::size_t w = mean_.size();
  std::fill(batch_mean_.begin(), batch_mean_.end(), 0.0);
  std::fill(batch_m2_.begin(), batch_m2_.end(), 0.0);
  // The batch's own mean and squared deviations (Welford within the batch)...
  for (std::int64_t i = 0; i < n; ++i) {
    const float* x = rows + static_cast<std::size_t>(i) * w;
    const double k = static_cast<double>(i + 1);
    for (std::size_t j = 0; j < w; ++j) {
      const double delta = x[j] - batch_mean_[j];
      batch_mean_[j] += delta / k;
      batch_m2_[j] += delta * (x[j] - batch_mean_[j]);
    }
  }
  // ... merged into the running ones.
  const double na = static_cast<double>(count_), nb = static_cast<double>(n), total = na + nb;
  for (std::size_t j = 0; j < w; ++j) {
    const double delta = batch_mean_[j] - mean_[j];
    mean_[j] += delta * nb / total;
    m2_[j] += batch_m2_[j] + delta * delta * na * nb / total;
  }
  count_ += n;
}

void ObservationStats::write_filter(float* shift, float* scale) const {
  for (int j = 0; j < width(); ++j) {
    shift[j] = static_cast<float>(mean_[static_cast<std::size_t>(j)]);
    scale[j] = static_cast<float>(1.0 / (std::sqrt(variance(j)) + kObservationStdEpsilon));
  }
}

void apply_observation_filter(const float* shift, const float* scale, int width, int n,
                              const float* in, float* out) {
  const std::size_t w = static_cast<std::size_t>(width);
  for (std::size_t i = 0; i < static_cast<std::size_t>(n) * w; i += w) {
    for (std::size_t j = 0; j < w; ++j) {
      out[i + j] =
          std::clamp((in[i + j] - shift[j]) * scale[j], -kObservationClip, kObservationClip);
    }
  }
}

}  // namespace swarmrl::learner
