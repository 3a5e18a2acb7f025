#include "runtime/security/host_bundles.h"

#include <set>
#include <stdexcept>

#include "runtime/security/identity_files.h"
#include "runtime/security/internal/key_files.h"
#include "runtime/security/internal/pki.h"
#include "runtime/security/security_error.h"

namespace swarmrl::security {

namespace fs = std::filesystem;

namespace {

// RFC 1123: dot-separated labels of 1..63 letters, digits and '-', not
// beginning or ending with '-', 253 characters at most. Also keeps the name
// a plain directory name (no '/', never "." or "..").
bool is_host_name(const std::string& name) {
  if (name.empty() || name.size() > 253) return false;
  std::size_t label = 0;
  char previous = '.';
  for (const char c : name) {
    if (c == '.') {
      if (label == 0 || previous == '-') return false;
      label = 0;
    } else {
      const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
      if (!alnum && !(c == '-' && label > 0)) return false;
      if (++label > 63) return false;
    }
    previous = c;
  }
  return label > 0 && previous != '-';
}

void copy_public(const fs::path& from, const fs::path& to) {
  files::replace_file(to, pki::read_text(from.string()));
}

}  // namespace

std::vector<std::string> parse_hosts(const std::string& list) {
  std::vector<std::string> hosts;
  std::set<std::string> seen;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    const std::string name = list.substr(start, comma == std::string::npos ? comma : comma - start);
    if (!is_host_name(name)) {
      throw std::invalid_argument(
          "--hosts '" + list + "': '" + name +
          "' is not a host name; expected a comma-separated list of names of letters, digits and "
          "'-' in dot-separated labels of 1..63 characters (RFC 1123), e.g. uav-1,uav-2,10.0.0.3");
    }
    if (!seen.insert(name).second) {
      throw std::invalid_argument("--hosts '" + list + "': '" + name +
                                  "' given twice; expected each host once");
    }
    hosts.push_back(name);
    if (comma == std::string::npos) return hosts;
    start = comma + 1;
  }
}

std::vector<Placement> place_identities(const std::vector<std::string>& hosts, int actors,
                                        int uavs) {
  if (hosts.empty()) throw std::invalid_argument("--hosts: expected at least one host");
  std::vector<Placement> placement{{"learner", hosts[0]}, {"monitor", hosts[0]}};
  if (uavs > 0) placement.push_back({"mission", hosts[0]});
  const std::size_t n = hosts.size();
  const auto host_of = [&](int k) { return hosts[(static_cast<std::size_t>(k) + 1) % n]; };
  for (int k = 0; k < actors; ++k) placement.push_back({actor_identity(k), host_of(k)});
  for (int k = 0; k < uavs; ++k) placement.push_back({uav_identity(k), host_of(k)});
  return placement;
}

void write_host_bundles(const fs::path& dir, const std::vector<Placement>& placement) {
  const fs::perms public_dir = fs::perms::owner_all | fs::perms::group_read |
                               fs::perms::group_exec | fs::perms::others_read |
                               fs::perms::others_exec;
  files::make_dir(dir / "hosts", public_dir);
  std::set<std::string> done_hosts;
  for (const Placement& p : placement) {
    const fs::path bundle = dir / "hosts" / p.host;
    if (done_hosts.insert(p.host).second) {
      files::make_dir(bundle, public_dir);
      for (const char* f :
           {"identity_ca.pem", "permissions_ca.pem", "governance.xml", "governance.p7s"}) {
        copy_public(dir / f, bundle / f);
      }
    }
    files::make_dir(bundle / p.identity, fs::perms::owner_all);
    for (const char* vendor : kCertificateVendors) {
      const IdentityFiles from = identity_files(dir.string(), p.identity, vendor);
      const IdentityFiles to = identity_files(bundle.string(), p.identity, vendor);
      copy_public(from.identity_certificate, to.identity_certificate);
      copy_public(from.permissions, to.permissions);
      fs::path xml_from = from.permissions;
      fs::path xml_to = to.permissions;
      copy_public(xml_from.replace_extension(".xml"), xml_to.replace_extension(".xml"));
    }
    const IdentityFiles from = identity_files(dir.string(), p.identity, kCertificateVendors[0]);
    const IdentityFiles to = identity_files(bundle.string(), p.identity, kCertificateVendors[0]);
    const std::string key = pki::read_text(from.private_key);
    if (!fs::exists(to.private_key)) {
      files::write_new_file(to.private_key, key, 0600);
    } else if (pki::read_text(to.private_key) != key) {
      throw SecurityError("security: " + to.private_key + ": differs from " + from.private_key +
                          " (a key is never overwritten); remove " + bundle.string() +
                          " to write the bundle again");
    }
  }
}

}  // namespace swarmrl::security
