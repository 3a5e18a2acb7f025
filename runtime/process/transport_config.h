// TransportOptions of a process from its config, command line and
// environment. Precedence: flag > environment variable > config file:
//   vendor            --transport       SWARMRL_TRANSPORT      transport.vendor
//   domain            --domain          SWARMRL_DOMAIN_ID      transport.domain
//   discovery server  --discovery-server ROS_DISCOVERY_SERVER  transport.discovery_server
// The partition is always the run name.
#pragma once

#include <optional>
#include <string>

#include "swarmrl.pb.h"
#include "transport.h"

namespace swarmrl::process {

struct TransportFlags {
  std::string vendor;            // empty: not given
  std::optional<int> domain;
  std::string discovery_server;  // empty: not given
};

// Throws std::invalid_argument naming the variable or flag for a bad value
// (domain not an integer in 0..232, unknown vendor name).
transport::TransportOptions transport_options(const pb::Config& config, const std::string& run,
                                              const TransportFlags& flags);

// "fastdds" / "cyclonedds" of the config enum.
std::string vendor_name(pb::Vendor vendor);

}  // namespace swarmrl::process
