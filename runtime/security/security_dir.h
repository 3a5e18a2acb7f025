// `swarmrl security init` and `security add-actor`: a complete security
// directory for one swarm (layout: identity_files.h). Re-running never
// overwrites a key: existing CAs and identities are kept, missing ones added.
#pragma once

#include <string>
#include <vector>

#include "runtime/security/documents.h"
#include "runtime/security/host_bundles.h"

namespace swarmrl::security {

struct InitOptions {
  std::string dir;
  int actors = 2;               // identities actor-0 .. actor-(N-1)
  int uavs = 0;                 // fielded missions: mission and uav-0 .. uav-(N-1); 0: none
  std::string partition = "*";  // runs the permissions allow (DDS partition pattern)
  Protection protection = Protection::data;
  long valid_days = 365;                      // certificates and permissions
  std::vector<std::string> extra_identities;  // e.g. bench-a, bench-b
  // "H1,H2,...": also one bundle per host in DIR/hosts/<H>/ (host_bundles.h);
  // empty: none.
  std::string hosts;
};

struct InitReport {
  std::vector<std::string> created;  // identities (and "ca", "governance") made now
  std::vector<std::string> kept;     // already there, untouched
  std::vector<Placement> placement;  // with --hosts: which identity's bundle is on which host
};

// Throws SecurityError (naming the path) when a file cannot be written or an
// existing one is inconsistent; std::invalid_argument for bad options.
InitReport init_security_dir(const InitOptions& options);

// Adds actor-N (N = one past the highest actor-K there) with the swarm's
// settings; returns its identity name.
std::string add_actor(const std::string& dir);

}  // namespace swarmrl::security
