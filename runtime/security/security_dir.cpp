#include "runtime/security/security_dir.h"

#include <sys/stat.h>

#include <openssl/rand.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "runtime/security/identity_files.h"
#include "runtime/security/internal/key_files.h"
#include "runtime/security/internal/pki.h"
#include "runtime/security/security_error.h"

namespace swarmrl::security {

namespace fs = std::filesystem;
using files::make_dir;
using files::replace_file;
using files::write_new_file;

namespace {

constexpr const char* kSettingsFile = "swarm.conf";

std::string random_hex(int bytes) {
  unsigned char buf[16];
  if (RAND_bytes(buf, bytes) != 1) throw SecurityError("security: no random bytes");
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (int i = 0; i < bytes; ++i) {
    out += digits[buf[i] >> 4];
    out += digits[buf[i] & 15];
  }
  return out;
}

// As many as the largest mission flies (env::kMaxUavs), few enough to be a typo guard.
constexpr int kMaxUavIdentities = 64;

// The settings a later `add-actor` must reuse, in DIR/swarm.conf.
struct Settings {
  std::string organization;  // "swarmrl <random id>": the subjects of this swarm
  std::string partition;
  long valid_days = 365;
};

Settings load_or_create_settings(const fs::path& dir, const InitOptions& options) {
  const fs::path path = dir / kSettingsFile;
  Settings s;
  if (fs::exists(path)) {
    std::ifstream in(path);
    std::map<std::string, std::string> kv;
    for (std::string line; std::getline(in, line);) {
      const auto eq = line.find('=');
      if (eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 1);
    }
    s.organization = kv["organization"];
    s.partition = kv["partition"];
    try {
      s.valid_days = std::stol(kv["valid_days"]);
    } catch (const std::exception&) {
      s.valid_days = 0;
    }
    if (s.organization.empty() || s.partition.empty() || s.valid_days <= 0) {
      throw SecurityError("security: " + path.string() +
                          ": expected organization=, partition= and valid_days= lines");
    }
    return s;
  }
  s.organization = "swarmrl " + random_hex(6);
  s.partition = options.partition;
  s.valid_days = options.valid_days;
  std::ostringstream text;
  text << "# written by swarmrl security init; read by security add-actor\n"
       << "organization=" << s.organization << "\npartition=" << s.partition
       << "\nvalid_days=" << s.valid_days << "\n";
  write_new_file(path, text.str(), 0644);
  return s;
}

struct Ca {
  ossl::Key key;
  ossl::Cert cert;
};

// The CA `name` (identity_ca / permissions_ca): loaded if its key exists, else made.
Ca load_or_create_ca(const fs::path& dir, const std::string& name, const Settings& s,
                     InitReport& report) {
  const fs::path key_path = dir / "ca" / (name + "_key.pem");
  const fs::path cert_path = dir / (name + ".pem");
  if (fs::exists(key_path)) {
    if (!fs::exists(cert_path)) {
      throw SecurityError("security: " + cert_path.string() + ": missing while its key " +
                          key_path.string() + " exists; restore it (the key is never replaced)");
    }
    report.kept.push_back(name);
    return {pki::read_private_key(key_path), pki::read_certificate(cert_path)};
  }
  Ca ca{pki::generate_key(), nullptr};
  pki::CertSpec spec{name == "identity_ca" ? "swarmrl identity CA" : "swarmrl permissions CA",
                     s.organization,
                     10 * 365,
                     true,
                     {}};
  ca.cert = pki::issue_certificate(spec, ca.key.get(), nullptr, ca.key.get());
  write_new_file(key_path, pki::private_key_pem(ca.key.get()), 0600);
  replace_file(cert_path, pki::to_pem(ca.cert.get()));
  report.created.push_back(name);
  return ca;
}

void write_signed(const fs::path& xml_path, const std::string& xml, const Ca& signer) {
  replace_file(xml_path, xml);
  fs::path p7s = xml_path;
  p7s.replace_extension(".p7s");
  replace_file(p7s, pki::smime_sign(xml, signer.cert.get(), signer.key.get()));
}

// The governance of a new directory, or of an existing one whose document
// predates a topic this version protects (the protection it was made with is
// kept): the signed document is replaced, its rules otherwise unchanged.
void write_governance(const fs::path& dir, Protection asked, const Ca& signer, InitReport& report) {
  const fs::path xml = dir / "governance.xml";
  if (fs::exists(dir / "governance.p7s") && fs::exists(xml)) {
    const std::string old = pki::read_text(xml.string());
    const Protection kept = old.find("<rtps_protection_kind>ENCRYPT") != std::string::npos
                                ? Protection::full
                                : Protection::data;
    if (old == governance_xml(kept)) {
      report.kept.push_back("governance");
      return;
    }
    write_signed(xml, governance_xml(kept), signer);
    report.created.push_back("governance (updated)");
    return;
  }
  write_signed(xml, governance_xml(asked), signer);
  report.created.push_back("governance");
}

// The subject of `identity`'s certificate for `vendor`: OU "<vendor> <n>",
// n the first nonce whose SHA-256 puts the GUID in the vendor's band
// (identity_files.h): Cyclone 0x80..0xBF, Fast DDS 0xC0..0xFF. Two tries on
// average.
pki::CertSpec vendor_subject(const std::string& identity, const std::string& vendor,
                             const Settings& s) {
  pki::CertSpec spec{identity, s.organization, s.valid_days, false, {}};
  const bool high = vendor != "cyclonedds";
  for (int n = 0; n < 1000; ++n) {
    spec.unit = vendor + " " + std::to_string(n);
    if ((pki::subject_digest_first_byte(spec) >= 0x80) == high) return spec;
  }
  throw SecurityError("security: no subject for " + identity + " in the " + vendor + " GUID band");
}

// One identity: kept when its key, both certificates and permissions exist;
// what is missing is made (an existing key is never replaced, only certified).
void ensure_identity(const fs::path& dir, const std::string& identity, const Settings& s,
                     const Ca& identity_ca, const Ca& permissions_ca, InitReport& report) {
  role_of(identity);  // refuses unknown names before anything is written
  bool complete = true;
  for (const char* vendor : kCertificateVendors) {
    const IdentityFiles files = identity_files(dir.string(), identity, vendor);
    complete = complete && fs::exists(files.private_key) &&
               fs::exists(files.identity_certificate) && fs::exists(files.permissions);
  }
  if (complete) {
    report.kept.push_back(identity);
    return;
  }
  make_dir(dir / identity, fs::perms::owner_all);
  const IdentityFiles first = identity_files(dir.string(), identity, kCertificateVendors[0]);
  ossl::Key key;
  if (fs::exists(first.private_key)) {
    key = pki::read_private_key(first.private_key);
  } else {
    key = pki::generate_key();
    write_new_file(first.private_key, pki::private_key_pem(key.get()), 0600);
  }
  for (const char* vendor : kCertificateVendors) {
    const IdentityFiles files = identity_files(dir.string(), identity, vendor);
    ossl::Cert cert = pki::issue_certificate(vendor_subject(identity, vendor, s), key.get(),
                                             identity_ca.cert.get(), identity_ca.key.get());
    replace_file(files.identity_certificate, pki::to_pem(cert.get()));
    const Grant grant{identity + " " + vendor, pki::subject_rfc2253(cert.get()),
                      pki::not_before_iso(cert.get()), pki::not_after_iso(cert.get()), s.partition};
    fs::path xml = files.permissions;
    write_signed(xml.replace_extension(".xml"), permissions_xml(identity, {grant}), permissions_ca);
  }
  report.created.push_back(identity);
}

}  // namespace

InitReport init_security_dir(const InitOptions& options) {
  if (options.dir.empty()) throw std::invalid_argument("--dir: expected a directory");
  if (options.actors < 0 || options.actors > 100000) {
    throw std::invalid_argument("--actors " + std::to_string(options.actors) +
                                ": expected 0..100000");
  }
  if (options.uavs < 0 || options.uavs > kMaxUavIdentities) {
    throw std::invalid_argument("--uavs " + std::to_string(options.uavs) + ": expected 0.." +
                                std::to_string(kMaxUavIdentities));
  }
  if (options.valid_days < 1 || options.valid_days > 36500) {
    throw std::invalid_argument("--days " + std::to_string(options.valid_days) +
                                ": expected 1..36500");
  }
  // Bad host names are refused before anything is written.
  const std::vector<Placement> placement =
      options.hosts.empty()
          ? std::vector<Placement>{}
          : place_identities(parse_hosts(options.hosts), options.actors, options.uavs);
  const fs::path dir = fs::absolute(options.dir);
  make_dir(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                    fs::perms::others_read | fs::perms::others_exec);
  make_dir(dir / "ca", fs::perms::owner_all);
  InitReport report;
  const Settings s = load_or_create_settings(dir, options);
  const Ca identity_ca = load_or_create_ca(dir, "identity_ca", s, report);
  const Ca permissions_ca = load_or_create_ca(dir, "permissions_ca", s, report);
  write_governance(dir, options.protection, permissions_ca, report);
  std::vector<std::string> identities{"learner", "monitor"};
  for (int k = 0; k < options.actors; ++k) identities.push_back(actor_identity(k));
  if (options.uavs > 0) identities.push_back("mission");
  for (int k = 0; k < options.uavs; ++k) identities.push_back(uav_identity(k));
  identities.insert(identities.end(), options.extra_identities.begin(),
                    options.extra_identities.end());
  for (const auto& id : identities)
    ensure_identity(dir, id, s, identity_ca, permissions_ca, report);
  write_host_bundles(dir, placement);
  report.placement = placement;
  return report;
}

std::string add_actor(const std::string& dir_text) {
  const fs::path dir = fs::absolute(dir_text);
  if (!fs::exists(dir / kSettingsFile) || !fs::exists(dir / "ca" / "identity_ca_key.pem")) {
    throw SecurityError("security: " + dir.string() +
                        ": not a swarm security directory with its CA keys; expected one made by "
                        "swarmrl security init --dir " +
                        dir.string());
  }
  int next = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || !name.starts_with("actor-")) continue;
    try {
      next = std::max(next, std::stoi(name.substr(6)) + 1);
    } catch (const std::exception&) {
    }
  }
  InitReport report;
  const Settings s = load_or_create_settings(dir, {});
  const Ca identity_ca = load_or_create_ca(dir, "identity_ca", s, report);
  const Ca permissions_ca = load_or_create_ca(dir, "permissions_ca", s, report);
  const std::string identity = actor_identity(next);
  ensure_identity(dir, identity, s, identity_ca, permissions_ca, report);
  return identity;
}

}  // namespace swarmrl::security
