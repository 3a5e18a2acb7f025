// Helpers of the DDS integration tests: each test gets its own domain id
// (base + vendor index, bases 4 apart from 100 up) and a partition unique to
// the process, so tests run in parallel never see each other.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/transport/transport.h"

namespace swarmrl::testing {

inline std::vector<std::string> vendors() { return transport::available_vendors(); }

// What the process tests run on: each vendor alone, then (with both built
// in) the mixed-vendor swarms "LEARNER+ACTORS": a Fast DDS learner with
// Cyclone actors and the reverse. At most 4, so bases 4 apart suffice.
inline std::vector<std::string> pairings() {
  auto all = vendors();
  const auto has = [&](const char* v) { return std::find(all.begin(), all.end(), v) != all.end(); };
  if (has("fastdds") && has("cyclonedds")) {
    all.emplace_back("fastdds+cyclonedds");
    all.emplace_back("cyclonedds+fastdds");
  }
  return all;
}
inline bool mixed(const std::string& pairing) { return pairing.find('+') != std::string::npos; }
inline std::string learner_vendor(const std::string& pairing) {
  return pairing.substr(0, pairing.find('+'));
}
inline std::string actor_vendor(const std::string& pairing) {
  const auto plus = pairing.find('+');
  return plus == std::string::npos ? pairing : pairing.substr(plus + 1);
}
// gtest names allow no '+'.
inline std::string pairing_name(const std::string& pairing) {
  return mixed(pairing) ? learner_vendor(pairing) + "_learner_" + actor_vendor(pairing) + "_actors"
                        : pairing;
}

// A vendor or a pairing: its position in pairings().
inline int vendor_index(const std::string& vendor) {
  const auto all = pairings();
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
  options.loopback_only = true;  // tests send nothing off this host
  return options;
}

// A learner's and an actor's participant of `options` with a weights writer
// and reader (the reader made first); wait on writer->wait_for_matched().
struct WeightsLink {
  explicit WeightsLink(const transport::TransportOptions& options)
      : learner(transport::make_transport(options)),
        actor(transport::make_transport(options)),
        reader(actor->make_weights_reader()),
        writer(learner->make_weights_writer()) {}
  std::unique_ptr<transport::Transport> learner;
  std::unique_ptr<transport::Transport> actor;
  std::unique_ptr<transport::Reader<transport::PolicyWeights>> reader;
  std::unique_ptr<transport::Writer<transport::PolicyWeights>> writer;
};

}  // namespace swarmrl::testing
