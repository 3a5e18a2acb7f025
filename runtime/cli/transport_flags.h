// The transport flags of every DDS command (learner, actor, train, monitor,
// bench transport): --transport, --domain, --discovery-server.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "transport_config.h"

namespace swarmrl::cli {

struct TransportFlagValues {
  std::string vendor;
  int domain = -1;
  std::string discovery_server;
  process::TransportFlags flags() const;
};

void add_transport_flags(CLI::App& app, TransportFlagValues& values);

// The flags again, as arguments for a child process.
std::vector<std::string> transport_flag_args(const TransportFlagValues& values);

}  // namespace swarmrl::cli
