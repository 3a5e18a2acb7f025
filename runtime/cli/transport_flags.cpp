#include "transport_flags.h"

namespace swarmrl::cli {

process::TransportFlags TransportFlagValues::flags() const {
  process::TransportFlags f;
  f.vendor = vendor;
  if (domain >= 0) f.domain = domain;
  f.discovery_server = discovery_server;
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
}

std::vector<std::string> transport_flag_args(const TransportFlagValues& values) {
  std::vector<std::string> args;
  if (!values.vendor.empty()) args.insert(args.end(), {"--transport", values.vendor});
  if (values.domain >= 0) args.insert(args.end(), {"--domain", std::to_string(values.domain)});
  if (!values.discovery_server.empty()) args.insert(args.end(), {"--discovery-server", values.discovery_server});
  return args;
}

}  // namespace swarmrl::cli
