// Helpers of the DDS integration tests: each test gets its own domain id
// (base + vendor index, bases 4 apart from 100 up) and a partition unique to
// the process, so tests run in parallel never see each other.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "transport.h"

namespace swarmrl::testing {

inline std::vector<std::string> vendors() { return transport::available_vendors(); }

inline int vendor_index(const std::string& vendor) {
  const auto all = vendors();
  const auto it = std::find(all.begin(), all.end(), vendor);
  if (it == all.end()) throw std::invalid_argument("unknown vendor " + vendor);
  return static_cast<int>(it - all.begin());
}

// base: a multiple of 4 in [100, 228], one per test.
inline int test_domain(int base, const std::string& vendor) { return base + vendor_index(vendor); }

inline std::string test_partition(const std::string& name) {
  return "test_" + name + "_" + std::to_string(::getpid());
}

inline transport::TransportOptions test_options(const std::string& vendor, int base,
                                                const std::string& name) {
  transport::TransportOptions options;
  options.vendor = vendor;
  options.domain = test_domain(base, vendor);
  options.partition = test_partition(name);
  options.liveliness_lease_s = 1.0;
  return options;
}

}  // namespace swarmrl::testing
