#include "app/transport_flags.h"

#include "runtime/process/shutdown_watchdog.h"
#include "runtime/process/stop_signals.h"
#include "runtime/security/identity_check.h"

namespace swarmrl::cli {

process::TransportFlags TransportFlagValues::flags() const {
  process::TransportFlags f;
  f.vendor = vendor;
  if (domain >= 0) f.domain = domain;
  f.discovery_server = discovery_server;
  f.security_dir = security_dir;
  return f;
}

void add_transport_flags(CLI::App& app, TransportFlagValues& values) {
  app.add_option("--transport", values.vendor,
                 "DDS vendor: fastdds | cyclonedds (SWARMRL_TRANSPORT, transport.vendor)")
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}));
  app.add_option("--domain", values.domain, "DDS domain id (SWARMRL_DOMAIN_ID, transport.domain)")
      ->check(CLI::Range(0, 232));
  app.add_option("--discovery-server", values.discovery_server,
                 "Fast DDS Discovery Server HOST:PORT to join as a client (ROS_DISCOVERY_SERVER)");
  app.add_option("--security", values.security_dir,
                 "DDS-Security on with this swarm directory of `swarmrl security init` "
                 "(SWARMRL_SECURITY_DIR, transport.security_dir)");
}

std::vector<std::string> transport_flag_args(const TransportFlagValues& values) {
  std::vector<std::string> args;
  if (!values.vendor.empty()) args.insert(args.end(), {"--transport", values.vendor});
  if (values.domain >= 0) args.insert(args.end(), {"--domain", std::to_string(values.domain)});
  if (!values.discovery_server.empty())
    args.insert(args.end(), {"--discovery-server", values.discovery_server});
  if (!values.security_dir.empty()) args.insert(args.end(), {"--security", values.security_dir});
  return args;
}

void add_run_options(CLI::App& app, RunOptions& options, const std::string& run_help,
                     bool config_required) {
  add_config_options(app, options.config, config_required);
  app.add_option("--run", options.run, run_help)->required();
  add_transport_flags(app, options.transport);
}

transport::TransportOptions run_transport(const pb::Config& config, const RunOptions& options,
                                          const std::string& participant_name,
                                          const std::string& identity) {
  auto t = process::transport_options(config, options.run, options.transport.flags());
  t.participant_name = participant_name + " " + options.run;
  t.security_identity = identity;
  // Checked here too, before the command makes anything (a learner's run
  // directory); the backend checks again right before its participant.
  if (!t.security_dir.empty()) security::check_identity(t.security_dir, identity, t.vendor);
  return t;
}

int run_process(const RunOptions& options, const std::string& participant_name,
                const std::string& identity, const ProcessBody& body) {
  process::follow_supervisor();
  process::StopSignals signals;
  const pb::Config config = resolve_config(options.config);
  return body(config, run_transport(config, options, participant_name, identity), signals.flag());
}

}  // namespace swarmrl::cli
