// The OpenSSL operations of a swarm's PKI: EC P-256 keys, X.509 v3
// certificates (CAs and identities), PEM files, S/MIME signing and
// verification of the governance and permissions documents.
#pragma once

#include <string>

#include "runtime/security/internal/openssl_ptr.h"

namespace swarmrl::security::pki {

ossl::Key generate_key();  // EC P-256 (ECDSA-SHA256, what PKI-DH accepts)

struct CertSpec {
  std::string common_name;
  std::string organization;
  long valid_days = 365;
  bool ca = false;
  std::string unit;  // OU; empty: none
};

// The first byte of SHA-256 over the DER subject `spec` gives: the builtin
// PKI-DH GUID prefix begins with 0x80 | (byte >> 1) (DDS-Security 9.3.3), in
// Fast DDS 2.9 and Cyclone DDS 0.10 alike.
unsigned char subject_digest_first_byte(const CertSpec& spec);

// Self-signed when `issuer` is null (then `issuer_key` is `key`).
ossl::Cert issue_certificate(const CertSpec& spec, EVP_PKEY* key, X509* issuer,
                             EVP_PKEY* issuer_key);

// The subject as RFC 2253 text ("CN=learner,O=..."), what permissions name.
std::string subject_rfc2253(X509* cert);
// Expiry of `cert` as ISO 8601 UTC text, and whether it lies in the past.
std::string not_after_iso(X509* cert);
std::string not_before_iso(X509* cert);

std::string to_pem(X509* cert);
std::string private_key_pem(EVP_PKEY* key);

// The bytes of `path`; SecurityError naming it if it cannot be read.
std::string read_text(const std::string& path);

// Loads a PEM file; SecurityError naming `path` if it cannot be read or parsed.
ossl::Cert read_certificate(const std::string& path);
ossl::Key read_private_key(const std::string& path);

// S/MIME (PKCS#7 detached, text mode): `openssl smime -sign -text`.
std::string smime_sign(const std::string& text, X509* signer, EVP_PKEY* key);
// The signed content of an S/MIME document verified against `ca`; throws
// SecurityError naming `path` for an unsigned, malformed or foreign document.
std::string smime_verify(const std::string& smime, X509* ca, const std::string& path);

}  // namespace swarmrl::security::pki
