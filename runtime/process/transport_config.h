// TransportOptions of a process from its config, command line and
// environment. Precedence: flag > environment variable > config file:
//   vendor            --transport       SWARMRL_TRANSPORT      transport.vendor
//   domain            --domain          SWARMRL_DOMAIN_ID      transport.domain
//   discovery server  --discovery-server ROS_DISCOVERY_SERVER  transport.discovery_server
//   security dir      --security        SWARMRL_SECURITY_DIR   transport.security_dir
// The partition is always the run name.
#pragma once

#include <optional>
#include <string>

#include "idl/swarmrl.pb.h"
#include "runtime/transport/transport.h"

namespace swarmrl::process {

struct TransportFlags {
  std::string vendor;  // empty: not given
  std::optional<int> domain;
  std::string discovery_server;  // empty: not given
  std::string security_dir;      // empty: not given
};

// Throws std::invalid_argument naming the variable or flag for a bad value
// (domain not an integer in 0..232, unknown vendor name), for a run name with
// a DDS partition wildcard (* ? [ ] \), and for a
// discovery server together with a security directory, whichever sources
// they come from (runtime/security/discovery_server.h).
transport::TransportOptions transport_options(const pb::Config& config, const std::string& run,
                                              const TransportFlags& flags);

// "fastdds" / "cyclonedds" of the config enum.
std::string vendor_name(pb::Vendor vendor);

}  // namespace swarmrl::process
