// Where the files of one identity are in a swarm's security directory
// (written by `swarmrl security init`, docs/security.md):
//   DIR/identity_ca.pem  DIR/permissions_ca.pem  DIR/governance.p7s   (public, every process)
//   DIR/<identity>/key.pem (0600)  cert-<vendor>.pem  permissions-<vendor>.p7s
//                  (vendor: fastdds, cyclonedds)                     (one process only)
//   DIR/ca/*_key.pem (0600)   the CAs' keys: stay with the operator, never deployed
// <identity>: learner, monitor, actor-K.
//
// Why a certificate per vendor (one key): the builtin PKI-DH GUID prefix of
// a participant derives from SHA-256 of its certificate's subject, the
// participant with the lower GUID initiates the handshake, and a Fast DDS 2.9
// <-> Cyclone DDS 0.10 handshake completes only when Cyclone initiates
// (Cyclone cannot read Fast DDS's DH public key in the request: "Failed to
// convert octet sequence to ASN1 integer"). `security init` picks each
// subject so that every Cyclone certificate's GUID begins 0x80..0xBF and every
// Fast DDS one 0xC0..0xFF: Cyclone always initiates, whoever plays which role.
// Each certificate has its own permissions document with one grant: a Fast
// DDS 2.9 participant did not accept a remote permissions document whose
// matching grant was not the first (mixed runs never matched).
#pragma once

#include <string>

namespace swarmrl::security {

struct IdentityFiles {
  std::string identity_ca;
  std::string identity_certificate;
  std::string private_key;
  std::string permissions_ca;
  std::string governance;
  std::string permissions;
};

// Absolute paths of `identity`'s files under `dir` for a participant of
// `vendor` ("fastdds" | "cyclonedds"; nothing is read).
IdentityFiles identity_files(const std::string& dir, const std::string& identity,
                             const std::string& vendor);

// The vendors that have a certificate of their own.
inline constexpr const char* kCertificateVendors[] = {"fastdds", "cyclonedds"};

// The identity of actor `actor_id`: "actor-K".
std::string actor_identity(int actor_id);
// The identity of UAV `uav_id` of a fielded mission: "uav-K".
std::string uav_identity(int uav_id);

}  // namespace swarmrl::security
