// The transport flags of every DDS command (learner, actor, train, monitor,
// bench transport): --transport, --domain, --discovery-server; and the option
// block of the commands that join one run.
#pragma once

#include <CLI/CLI.hpp>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "app/config_options.h"
#include "runtime/process/transport_config.h"

namespace swarmrl::cli {

struct TransportFlagValues {
  std::string vendor;
  int domain = -1;
  std::string discovery_server;
  std::string security_dir;
  process::TransportFlags flags() const;
};

void add_transport_flags(CLI::App& app, TransportFlagValues& values);

// The flags again, as arguments for a child process.
std::vector<std::string> transport_flag_args(const TransportFlagValues& values);

// What every command that joins one run over DDS takes (learner, actor,
// monitor): the config, --run NAME (the DDS partition) and the transport flags.
struct RunOptions {
  ConfigOptions config;
  std::string run;
  TransportFlagValues transport;
};
void add_run_options(CLI::App& app, RunOptions& options, const std::string& run_help,
                     bool config_required = true);
// The transport options of this run's participant `participant_name`, whose
// DDS-Security identity (when security is on) is `identity`.
transport::TransportOptions run_transport(const pb::Config& config, const RunOptions& options,
                                          const std::string& participant_name,
                                          const std::string& identity);

// How a process of a run starts (learner, actor): follow the supervisor that
// may have started it, install the stop signals, resolve the config, set up
// its participant; then `body` runs with the stop flag.
using ProcessBody = std::function<int(const pb::Config&, transport::TransportOptions,
                                      const std::atomic<bool>& stop)>;
int run_process(const RunOptions& options, const std::string& participant_name,
                const std::string& identity, const ProcessBody& body);

}  // namespace swarmrl::cli
