// InitOptions of a test swarm: `actors` actor identities in `dir`.
#pragma once

#include <string>

#include "runtime/security/security_dir.h"

namespace swarmrl::security {

inline InitOptions test_swarm(const std::string& dir, int actors, int uavs = 0) {
  InitOptions o;
  o.dir = dir;
  o.actors = actors;
  o.uavs = uavs;
  return o;
}

}  // namespace swarmrl::security
