#include "runtime/security/discovery_server.h"

namespace swarmrl::security {

std::string discovery_server_refusal(const std::string& setting, const std::string& security) {
  return setting + " with DDS-Security (" + security +
         "): Fast DDS 2.9.1 has no secure Discovery Server (its Discovery Server clients and "
         "servers skip the DDS-Security handshake, so secured participants never match through "
         "one, and a secured server's GUID prefix is not the well-known one its clients expect; "
         "added in Fast DDS 2.10); expected no discovery server with security: multicast "
         "discovery (the default) or Cyclone DDS static peers (CYCLONEDDS_URI, "
         "docs/deployment.md)";
}

}  // namespace swarmrl::security
