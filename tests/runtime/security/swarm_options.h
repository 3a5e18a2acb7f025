// InitOptions of a test swarm: `actors` actor identities in `dir`.
#pragma once

#include <string>

#include "runtime/security/security_dir.h"

namespace swarmrl::security {

inline InitOptions test_swarm(const std::string& dir, int actors) {
  InitOptions o;
  o.dir = dir;
  o.actors = actors;
  return o;
}

}  // namespace swarmrl::security
