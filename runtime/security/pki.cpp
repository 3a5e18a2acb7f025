#include "runtime/security/internal/pki.h"

#include <openssl/asn1.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/x509v3.h>

#include <ctime>
#include <fstream>
#include <sstream>

#include "runtime/security/security_error.h"

namespace swarmrl::security::pki {

namespace {

[[noreturn]] void fail(const std::string& what) {
  const std::string detail = ossl::last_error();
  throw SecurityError("security: " + what + (detail.empty() ? "" : " (" + detail + ")"));
}

std::string bio_text(BIO* bio) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio, &data);
  return n > 0 ? std::string(data, static_cast<std::size_t>(n)) : std::string();
}

ossl::Bio memory_bio(const std::string& text) {
  ossl::Bio bio(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  if (!bio) fail("out of memory");
  return bio;
}

ossl::Bio empty_bio() {
  ossl::Bio bio(BIO_new(BIO_s_mem()));
  if (!bio) fail("out of memory");
  return bio;
}

void add_extension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  ossl::Extension ext(X509V3_EXT_conf_nid(nullptr, &ctx, nid, value));
  if (!ext || X509_add_ext(cert, ext.get(), -1) != 1)
    fail(std::string("cannot add extension ") + value);
}

std::string iso_time(const ASN1_TIME* t) {
  std::tm tm{};
  if (ASN1_TIME_to_tm(t, &tm) != 1) return "?";
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

void add_name_entry(X509_NAME* name, const char* field, const std::string& value) {
  if (X509_NAME_add_entry_by_txt(name, field, MBSTRING_UTF8,
                                 reinterpret_cast<const unsigned char*>(value.c_str()), -1, -1,
                                 0) != 1) {
    fail(std::string("cannot set ") + field + "=" + value);
  }
}

void fill_name(X509_NAME* name, const CertSpec& spec) {
  add_name_entry(name, "O", spec.organization);
  if (!spec.unit.empty()) add_name_entry(name, "OU", spec.unit);
  add_name_entry(name, "CN", spec.common_name);
}

}  // namespace

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SecurityError("security: " + path + ": cannot read (missing?)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

unsigned char subject_digest_first_byte(const CertSpec& spec) {
  ossl::Name name(X509_NAME_new());
  if (!name) fail("out of memory");
  fill_name(name.get(), spec);
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (X509_NAME_digest(name.get(), EVP_sha256(), md, &length) != 1 || length == 0)
    fail("cannot hash a subject");
  return md[0];
}

ossl::Key generate_key() {
  ossl::Key key(EVP_EC_gen("P-256"));
  if (!key) fail("cannot generate an EC P-256 key");
  return key;
}

ossl::Cert issue_certificate(const CertSpec& spec, EVP_PKEY* key, X509* issuer,
                             EVP_PKEY* issuer_key) {
  ossl::Cert cert(X509_new());
  if (!cert) fail("out of memory");
  X509_set_version(cert.get(), 2);  // v3
  // A random 63-bit serial: unique within the CA without a serial file.
  ossl::Bignum serial(BN_new());
  if (!serial || BN_rand(serial.get(), 63, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) != 1 ||
      BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(cert.get())) == nullptr) {
    fail("cannot draw a certificate serial");
  }
  // Valid from a minute ago: hosts whose clocks differ slightly still agree.
  X509_gmtime_adj(X509_getm_notBefore(cert.get()), -60);
  X509_gmtime_adj(X509_getm_notAfter(cert.get()), spec.valid_days * 24L * 3600L);
  X509_NAME* name = X509_get_subject_name(cert.get());
  fill_name(name, spec);
  X509_set_issuer_name(cert.get(), issuer ? X509_get_subject_name(issuer) : name);
  if (X509_set_pubkey(cert.get(), key) != 1) fail("cannot set the public key");
  X509* signer = issuer ? issuer : cert.get();
  add_extension(cert.get(), signer, NID_subject_key_identifier, "hash");
  if (spec.ca) {
    add_extension(cert.get(), signer, NID_basic_constraints, "critical,CA:TRUE");
    add_extension(cert.get(), signer, NID_key_usage,
                  "critical,keyCertSign,cRLSign,digitalSignature");
  } else {
    add_extension(cert.get(), signer, NID_basic_constraints, "critical,CA:FALSE");
    add_extension(cert.get(), signer, NID_key_usage, "critical,digitalSignature,keyAgreement");
    add_extension(cert.get(), signer, NID_authority_key_identifier, "keyid:always");
  }
  if (X509_sign(cert.get(), issuer_key, EVP_sha256()) <= 0) fail("cannot sign the certificate");
  return cert;
}

std::string subject_rfc2253(X509* cert) {
  ossl::Bio out = empty_bio();
  X509_NAME_print_ex(out.get(), X509_get_subject_name(cert), 0,
                     XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB);
  return bio_text(out.get());
}

std::string not_after_iso(X509* cert) { return iso_time(X509_get0_notAfter(cert)); }
std::string not_before_iso(X509* cert) { return iso_time(X509_get0_notBefore(cert)); }

std::string to_pem(X509* cert) {
  ossl::Bio out = empty_bio();
  if (PEM_write_bio_X509(out.get(), cert) != 1) fail("cannot write a certificate");
  return bio_text(out.get());
}

std::string private_key_pem(EVP_PKEY* key) {
  ossl::Bio out = empty_bio();
  if (PEM_write_bio_PrivateKey(out.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1) {
    fail("cannot write a private key");
  }
  return bio_text(out.get());
}

namespace {

// One PEM object of `path` read by `read` (PEM_read_bio_X509, ...).
template <class Owner, class Read>
Owner read_pem(const std::string& path, Read read, const char* expected) {
  const std::string text = read_text(path);
  ossl::Bio in = memory_bio(text);
  Owner object(read(in.get(), nullptr, nullptr, nullptr));
  ERR_clear_error();
  if (!object) throw SecurityError("security: " + path + ": not " + expected);
  return object;
}

}  // namespace

ossl::Cert read_certificate(const std::string& path) {
  return read_pem<ossl::Cert>(path, PEM_read_bio_X509, "a PEM X.509 certificate");
}

ossl::Key read_private_key(const std::string& path) {
  return read_pem<ossl::Key>(path, PEM_read_bio_PrivateKey, "a PEM private key (unencrypted)");
}

std::string smime_sign(const std::string& text, X509* signer, EVP_PKEY* key) {
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  ossl::Bio in = memory_bio(text);
  ossl::Pkcs7 p7(PKCS7_sign(signer, key, nullptr, in.get(), flags));
  if (!p7) fail("cannot sign a document");
  ossl::Bio out = empty_bio();
  ossl::Bio again = memory_bio(text);  // streaming reads the content once more
  if (SMIME_write_PKCS7(out.get(), p7.get(), again.get(), flags) != 1) fail("cannot write S/MIME");
  return bio_text(out.get());
}

std::string smime_verify(const std::string& smime, X509* ca, const std::string& path) {
  ossl::Bio in = memory_bio(smime);
  BIO* content_raw = nullptr;
  ossl::Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content_raw));
  ossl::Bio content(content_raw);
  ERR_clear_error();
  if (!p7) {
    throw SecurityError("security: " + path +
                        ": not an S/MIME signed document; expected the file signed by the "
                        "permissions CA (swarmrl security init writes it)");
  }
  ossl::Store store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca) != 1)
    fail("cannot set up a certificate store");
  ossl::Bio out = empty_bio();
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) != 1) {
    const std::string detail = ossl::last_error();
    throw SecurityError("security: " + path +
                        ": signature does not verify against the permissions CA (tampered, or "
                        "signed by another CA)" +
                        (detail.empty() ? "" : ": " + detail));
  }
  return bio_text(out.get());
}

}  // namespace swarmrl::security::pki
