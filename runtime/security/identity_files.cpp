#include "runtime/security/identity_files.h"

#include <filesystem>

namespace swarmrl::security {

namespace fs = std::filesystem;

IdentityFiles identity_files(const std::string& dir, const std::string& identity,
                             const std::string& vendor) {
  const fs::path root = fs::absolute(dir);
  return {(root / "identity_ca.pem").string(),
          (root / identity / ("cert-" + vendor + ".pem")).string(),
          (root / identity / "key.pem").string(),
          (root / "permissions_ca.pem").string(),
          (root / "governance.p7s").string(),
          (root / identity / ("permissions-" + vendor + ".p7s")).string()};
}

std::string actor_identity(int actor_id) { return "actor-" + std::to_string(actor_id); }

std::string uav_identity(int uav_id) { return "uav-" + std::to_string(uav_id); }

}  // namespace swarmrl::security
