// The check of one identity's security files, before any participant is
// created: a DDS vendor handed a bad file fails later, deep in discovery, with
// a log line of its own; this names the file and what is wrong with it.
#pragma once

#include <string>

#include "runtime/security/identity_files.h"

namespace swarmrl::security {

// Every file of `identity` in `dir` exists and parses; the certificate is
// within its validity and issued by identity_ca.pem; the private key is the
// certificate's; governance.p7s and the identity's permissions.p7s are S/MIME
// documents signed by permissions_ca.pem, and the permissions grant names the
// certificate's subject. Returns the files; throws SecurityError naming the
// first file that fails and why.
// `vendor`: which of the identity's certificates (identity_files.h).
IdentityFiles check_identity(const std::string& dir, const std::string& identity,
                             const std::string& vendor);

// `dir` is a directory holding the swarm's public files (both CA
// certificates, the signed governance); throws SecurityError naming the
// first that is missing.
void check_swarm_dir(const std::string& dir);

}  // namespace swarmrl::security
