#include "transport_config.h"

#include <cstdlib>
#include <stdexcept>

namespace swarmrl::process {

namespace {

std::string env_or_empty(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::string(value) : std::string();
}

int parse_domain(const std::string& text, const std::string& source) {
  std::size_t used = 0;
  int domain = -1;
  try {
    domain = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || domain < 0 || domain > 232) {
    throw std::invalid_argument(source + "='" + text + "': expected a DDS domain id 0..232");
  }
  return domain;
}

}  // namespace

std::string vendor_name(pb::Vendor vendor) {
  return vendor == pb::CYCLONEDDS ? "cyclonedds" : "fastdds";
}

transport::TransportOptions transport_options(const pb::Config& config, const std::string& run,
                                              const TransportFlags& flags) {
  const auto& t = config.transport();
  transport::TransportOptions options;
  options.partition = run;
  options.vendor = vendor_name(t.vendor());
  if (const auto env = env_or_empty("SWARMRL_TRANSPORT"); !env.empty()) options.vendor = env;
  if (!flags.vendor.empty()) options.vendor = flags.vendor;
  if (options.vendor != "fastdds" && options.vendor != "cyclonedds") {
    throw std::invalid_argument("transport '" + options.vendor + "': expected fastdds or cyclonedds");
  }
  options.domain = t.domain();
  if (const auto env = env_or_empty("SWARMRL_DOMAIN_ID"); !env.empty()) {
    options.domain = parse_domain(env, "SWARMRL_DOMAIN_ID");
  }
  if (flags.domain) options.domain = parse_domain(std::to_string(*flags.domain), "--domain");
  options.profile_file = t.profile();
  options.shared_memory = t.shared_memory();
  options.udp = t.udp();
  options.shm_segment_bytes = t.shm_segment_bytes();
  options.discovery_server = t.discovery_server();
  if (const auto env = env_or_empty("ROS_DISCOVERY_SERVER"); !env.empty()) options.discovery_server = env;
  if (!flags.discovery_server.empty()) options.discovery_server = flags.discovery_server;
  options.loopback_only = t.loopback_only();  // SWARMRL_LOOPBACK_ONLY: see make_transport
  options.liveliness_lease_s = t.liveliness_lease_s();
  if (!(options.liveliness_lease_s > 0)) {
    throw std::invalid_argument("transport.liveliness_lease_s=" + std::to_string(options.liveliness_lease_s) +
                                ": expected > 0 seconds");
  }
  return options;
}

}  // namespace swarmrl::process
