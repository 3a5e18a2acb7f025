#include "runtime/cyclonedds/internal/domain_config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace swarmrl::cyclonedds {

using transport::TransportError;

std::string builtin_config_xml(const transport::TransportOptions& options) {
  // Never a comma inside: Cyclone splits its configuration list on commas.
  const double lease_s = std::max(1.0, 2.0 * options.liveliness_lease_s);
  const long long lease_ms = std::llround(lease_s * 1000.0);
  // Enough unacknowledged bytes for two of the largest samples (8 MB weights).
  const long long whc_high = std::max<long long>(options.shm_segment_bytes, 16LL * 1024 * 1024);
  std::ostringstream xml;
  xml << "<CycloneDDS><Domain id=\"any\">"
      << "<General>";
  if (!options.udp || options.loopback_only)
    xml << "<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>";
  xml << "<MaxMessageSize>" << kMaxMessageBytes << "B</MaxMessageSize>"
      << "<FragmentSize>" << kFragmentBytes << "B</FragmentSize></General>"
      << "<Discovery>";
  if (!options.udp || options.loopback_only) {
    xml << "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>"
        << kMaxLoopbackParticipants << "</MaxAutoParticipantIndex>";
  }
  xml << "<LeaseDuration>" << lease_ms << "ms</LeaseDuration></Discovery>"
      << "<Internal>"
      << "<SocketReceiveBufferSize min=\"default\" max=\"" << kSocketBufferBytes << "B\"/>"
      << "<SocketSendBufferSize min=\"default\" max=\"" << kSocketBufferBytes << "B\"/>"
      << "<Watermarks><WhcHigh>" << whc_high << "B</WhcHigh></Watermarks>"
      << "</Internal>"
      << "</Domain></CycloneDDS>";
  return xml.str();
}

std::string domain_config(const transport::TransportOptions& options, const char* env_uri) {
  if (!options.shared_memory && !options.udp) {
    throw TransportError(
        "cyclonedds: shared_memory and udp both off; expected at least one transport");
  }
  std::string config = builtin_config_xml(options);
  if (!options.profile_file.empty()) {
    std::ifstream probe(options.profile_file);
    if (!probe) {
      throw TransportError(
          "cyclonedds: cannot read profile file '" + options.profile_file +
          "'; expected a Cyclone DDS XML configuration (see deploy/cyclonedds.xml)");
    }
    config += ",file://" + std::filesystem::absolute(options.profile_file).string();
  } else if (env_uri != nullptr && env_uri[0] != '\0') {
    // CYCLONEDDS_URI is itself a list of files and XML fragments.
    config += ",";
    config += env_uri;
  }
  return config;
}

}  // namespace swarmrl::cyclonedds
