// The p-quantile of measured times (nearest rank), as the benchmarks print
// them (p50, p99).
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace swarmrl::cli {

// NaN for no values.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

}  // namespace swarmrl::cli
