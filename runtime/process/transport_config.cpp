#include "runtime/process/transport_config.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "runtime/security/discovery_server.h"
#include "runtime/security/documents.h"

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

// Sets `value` from the flag, else the environment variable, else the config
// field; returns which one and its value ("--security 'keys'"), "" if none.
std::string setting(std::string& value, const char* flag, const std::string& flag_value,
                    const char* env, const char* field, const std::string& field_value) {
  const std::string env_value = env_or_empty(env);
  const auto pick = [&value](const std::string& source, const std::string& v) {
    value = v;
    return source + " '" + v + "'";
  };
  if (!flag_value.empty()) return pick(flag, flag_value);
  if (!env_value.empty()) return pick(env, env_value);
  value = field_value;
  return field_value.empty() ? std::string() : std::string(field) + " '" + field_value + "'";
}

}  // namespace

std::string vendor_name(pb::Vendor vendor) {
  return vendor == pb::CYCLONEDDS ? "cyclonedds" : "fastdds";
}

transport::TransportOptions transport_options(const pb::Config& config, const std::string& run,
                                              const TransportFlags& flags) {
  const auto& t = config.transport();
  // The name is the DDS partition, and DDS reads these characters in a
  // partition as a pattern: "a*" would match every run and mission "a...".
  if (const auto at = run.find_first_of("*?[]\\"); at != std::string::npos) {
    throw std::invalid_argument("run or mission name '" + run + "' has '" + run[at] +
                                "': the name is the DDS partition, where * ? [ ] \\ make a "
                                "pattern that matches other runs; expected a name without them");
  }
  transport::TransportOptions options;
  options.partition = run;
  options.vendor = vendor_name(t.vendor());
  if (const auto env = env_or_empty("SWARMRL_TRANSPORT"); !env.empty()) options.vendor = env;
  if (!flags.vendor.empty()) options.vendor = flags.vendor;
  if (options.vendor != "fastdds" && options.vendor != "cyclonedds") {
    throw std::invalid_argument("transport '" + options.vendor +
                                "': expected fastdds or cyclonedds");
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
  const std::string discovery_source =
      setting(options.discovery_server, "--discovery-server", flags.discovery_server,
              "ROS_DISCOVERY_SERVER", "transport.discovery_server", t.discovery_server());
  const std::string security_source =
      setting(options.security_dir, "--security", flags.security_dir, "SWARMRL_SECURITY_DIR",
              "transport.security_dir", t.security_dir());
  if (!options.discovery_server.empty() && !options.security_dir.empty()) {
    throw std::invalid_argument(
        security::discovery_server_refusal(discovery_source, security_source));
  }
  if (!options.security_dir.empty() && options.domain > security::kMaxSecureDomain) {
    throw std::invalid_argument("domain " + std::to_string(options.domain) +
                                " with DDS-Security: expected a domain id 0.." +
                                std::to_string(security::kMaxSecureDomain) +
                                " (what the security documents cover: Cyclone DDS's largest)");
  }
  options.loopback_only = t.loopback_only();            // SWARMRL_LOOPBACK_ONLY: see make_transport
  options.liveliness_lease_s = t.liveliness_lease_s();  // validated with the config (app/)
  options.command_deadline = std::chrono::milliseconds(
      static_cast<std::int64_t>(std::ceil(config.mission().command_deadline_s() * 1000.0)));
  return options;
}

}  // namespace swarmrl::process
