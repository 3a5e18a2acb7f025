// `security init --hosts H1,H2,...`: where each identity runs, and one folder
// per host, DIR/hosts/<H>/, with what that host's processes need: the public
// files (CA certificates, governance, its identities' certificates and
// permissions) and the private keys of only the identities placed there.
// An operator copies one folder to each host and passes it as --security.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace swarmrl::security {

struct Placement {
  std::string identity;  // learner, monitor, actor-K, mission, uav-K
  std::string host;
};

// "H1,H2,..." -> the host names; std::invalid_argument naming the first bad
// one (RFC 1123 names or IPv4 addresses, no duplicates, at least one).
std::vector<std::string> parse_hosts(const std::string& list);

// The learner, the monitor and the mission on the first host; actor-K and
// uav-K on the hosts after it round-robin, hosts[(K + 1) % H], so with N
// actors and N + 1 hosts every actor has a host of its own and the learner's
// host takes actors only when they outnumber the others (UAVs alike: a host
// is a vehicle that trains as actor-K and flies as uav-K).
std::vector<Placement> place_identities(const std::vector<std::string>& hosts, int actors,
                                        int uavs);

// Writes DIR/hosts/<host>/ for every host of `placement` from the identities
// already in `dir`. Public files are replaced; a key already in a bundle is
// never overwritten (SecurityError when it differs from the identity's key).
void write_host_bundles(const std::filesystem::path& dir, const std::vector<Placement>& placement);

}  // namespace swarmrl::security
