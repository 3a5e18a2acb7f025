#include "runtime/security/identity_check.h"

#include <openssl/x509_vfy.h>

#include <filesystem>

#include "runtime/security/internal/pki.h"
#include "runtime/security/security_error.h"

namespace swarmrl::security {

namespace fs = std::filesystem;

namespace {

void require_file(const std::string& path, const std::string& what) {
  if (!fs::is_regular_file(path)) {
    throw SecurityError("security: " + path + ": missing; expected " + what +
                        " (swarmrl security init writes it)");
  }
}

// `cert` within its validity and issued by `ca`.
void verify_issued_by(X509* cert, X509* ca, const std::string& cert_path,
                      const std::string& ca_path) {
  if (X509_cmp_current_time(X509_get0_notAfter(cert)) <= 0) {
    throw SecurityError("security: " + cert_path + ": certificate expired on " +
                        pki::not_after_iso(cert) +
                        " UTC; issue a new one (swarmrl security init on a fresh directory)");
  }
  if (X509_cmp_current_time(X509_get0_notBefore(cert)) >= 0) {
    throw SecurityError("security: " + cert_path + ": certificate not valid before " +
                        pki::not_before_iso(cert) + " UTC; check this host's clock");
  }
  ossl::Store store(X509_STORE_new());
  ossl::StoreCtx ctx(X509_STORE_CTX_new());
  if (!store || !ctx || X509_STORE_add_cert(store.get(), ca) != 1 ||
      X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr) != 1) {
    throw SecurityError("security: cannot set up certificate verification");
  }
  if (X509_verify_cert(ctx.get()) != 1) {
    const int err = X509_STORE_CTX_get_error(ctx.get());
    throw SecurityError("security: " + cert_path + ": not issued by " + ca_path + " (" +
                        X509_verify_cert_error_string(err) +
                        "); expected a certificate of this swarm");
  }
}

}  // namespace

void check_swarm_dir(const std::string& dir) {
  if (!fs::is_directory(dir)) {
    throw SecurityError("security: " + dir +
                        ": not a directory; expected the swarm's security directory " +
                        "(swarmrl security init --dir " + dir + ")");
  }
  const IdentityFiles files = identity_files(dir, "learner", kCertificateVendors[0]);
  require_file(files.identity_ca, "the identity CA certificate");
  require_file(files.permissions_ca, "the permissions CA certificate");
  require_file(files.governance, "the signed governance document");
}

IdentityFiles check_identity(const std::string& dir, const std::string& identity,
                             const std::string& vendor) {
  check_swarm_dir(dir);
  const IdentityFiles files = identity_files(dir, identity, vendor);
  if (!fs::is_directory(fs::path(files.identity_certificate).parent_path())) {
    throw SecurityError("security: " + fs::path(files.identity_certificate).parent_path().string() +
                        ": no identity '" + identity +
                        "' in this swarm; expected one made by swarmrl " +
                        "security init (actors: security add-actor; mission and uav-K: security "
                        "init --uavs N)");
  }
  require_file(files.identity_certificate, "the " + vendor + " certificate of " + identity);
  require_file(files.private_key, "the private key of " + identity);
  require_file(files.permissions, "the signed permissions of " + identity);

  const ossl::Cert identity_ca = pki::read_certificate(files.identity_ca);
  const ossl::Cert permissions_ca = pki::read_certificate(files.permissions_ca);
  const ossl::Cert cert = pki::read_certificate(files.identity_certificate);
  verify_issued_by(cert.get(), identity_ca.get(), files.identity_certificate, files.identity_ca);
  const ossl::Key key = pki::read_private_key(files.private_key);
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    ERR_clear_error();
    throw SecurityError("security: " + files.private_key + ": not the private key of " +
                        files.identity_certificate + " (mismatched key and certificate)");
  }
  pki::smime_verify(pki::read_text(files.governance), permissions_ca.get(), files.governance);
  const std::string permissions =
      pki::smime_verify(pki::read_text(files.permissions), permissions_ca.get(), files.permissions);
  const std::string subject = pki::subject_rfc2253(cert.get());
  if (permissions.find("<subject_name>" + subject + "</subject_name>") == std::string::npos) {
    throw SecurityError("security: " + files.permissions + ": grants no permission to " + subject +
                        " (the subject of " + files.identity_certificate + ")");
  }
  return files;
}

}  // namespace swarmrl::security
