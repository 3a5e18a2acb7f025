// security init / add-actor: every file of a swarm, private keys 0600, keys
// never overwritten, each vendor's certificate in its GUID band.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "runtime/security/identity_check.h"
#include "runtime/security/identity_files.h"
#include "runtime/security/internal/pki.h"
#include "runtime/security/security_dir.h"
#include "runtime/security/security_error.h"
#include "tests/common/files.h"
#include "tests/runtime/security/swarm_options.h"

namespace swarmrl::security {
namespace {

namespace fs = std::filesystem;

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
  return st.st_mode & 0777;
}

TEST(SecurityDir, InitWritesEveryFileOfTheSwarmWithPrivateKeysOwnerOnly) {
  testing::ScratchDir scratch("secdir");
  const fs::path dir = scratch.path() / "swarm";
  const auto report = init_security_dir(test_swarm(dir.string(), 2));
  EXPECT_EQ(report.kept.size(), 0u);
  for (const char* f :
       {"identity_ca.pem", "permissions_ca.pem", "governance.xml", "governance.p7s"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  }
  EXPECT_EQ(mode_of(dir / "ca" / "identity_ca_key.pem"), 0600u);
  EXPECT_EQ(mode_of(dir / "ca" / "permissions_ca_key.pem"), 0600u);
  for (const std::string id : {"learner", "monitor", "actor-0", "actor-1"}) {
    for (const char* vendor : kCertificateVendors) {
      const auto files = identity_files(dir.string(), id, vendor);
      EXPECT_TRUE(fs::is_regular_file(files.identity_certificate)) << id << " " << vendor;
      EXPECT_TRUE(fs::is_regular_file(files.permissions)) << id << " " << vendor;
      EXPECT_EQ(mode_of(files.private_key), 0600u) << id;
    }
  }
  EXPECT_FALSE(fs::exists(dir / "actor-2"));
}

TEST(SecurityDir, RerunKeepsEveryKeyAndAddsWhatIsMissing) {
  testing::ScratchDir scratch("secdir");
  const fs::path dir = scratch.path() / "swarm";
  init_security_dir(test_swarm(dir.string(), 1));
  const std::string ca_key = testing::slurp(dir / "ca" / "identity_ca_key.pem");
  const std::string learner_key = testing::slurp(dir / "learner" / "key.pem");
  const std::string learner_cert = testing::slurp(dir / "learner" / "cert-fastdds.pem");
  const auto report = init_security_dir(test_swarm(dir.string(), 3));
  EXPECT_EQ(testing::slurp(dir / "ca" / "identity_ca_key.pem"), ca_key);
  EXPECT_EQ(testing::slurp(dir / "learner" / "key.pem"), learner_key);
  EXPECT_EQ(testing::slurp(dir / "learner" / "cert-fastdds.pem"), learner_cert);
  EXPECT_EQ(report.created, (std::vector<std::string>{"actor-1", "actor-2"}));

  // A key whose certificate was lost is certified again, never replaced.
  fs::remove(dir / "actor-2" / "cert-cyclonedds.pem");
  const std::string actor_key = testing::slurp(dir / "actor-2" / "key.pem");
  init_security_dir(test_swarm(dir.string(), 3));
  EXPECT_EQ(testing::slurp(dir / "actor-2" / "key.pem"), actor_key);
  EXPECT_TRUE(fs::exists(dir / "actor-2" / "cert-cyclonedds.pem"));
}

TEST(SecurityDir, AddActorAddsTheNextIdAndNeedsAnExistingSwarm) {
  testing::ScratchDir scratch("secdir");
  const fs::path dir = scratch.path() / "swarm";
  EXPECT_THROW(add_actor(dir.string()), SecurityError);
  EXPECT_FALSE(fs::exists(dir));
  init_security_dir(test_swarm(dir.string(), 2));
  EXPECT_EQ(add_actor(dir.string()), "actor-2");
  EXPECT_EQ(add_actor(dir.string()), "actor-3");
  EXPECT_TRUE(fs::exists(dir / "actor-3" / "permissions-fastdds.p7s"));
}

TEST(SecurityDir, CycloneCertificatesSortBelowFastDdsOnesSoCycloneInitiates) {
  testing::ScratchDir scratch("secdir");
  const fs::path dir = scratch.path() / "swarm";
  init_security_dir(test_swarm(dir.string(), 6));
  for (const std::string id :
       {"learner", "monitor", "actor-0", "actor-1", "actor-2", "actor-3", "actor-4", "actor-5"}) {
    for (const char* vendor : kCertificateVendors) {
      const auto cert =
          pki::read_certificate(identity_files(dir.string(), id, vendor).identity_certificate);
      unsigned char md[EVP_MAX_MD_SIZE];
      unsigned int n = 0;
      ASSERT_EQ(X509_NAME_digest(X509_get_subject_name(cert.get()), EVP_sha256(), md, &n), 1);
      const unsigned guid0 = 0x80u | (md[0] >> 1);
      if (std::string(vendor) == "cyclonedds") {
        EXPECT_LT(guid0, 0xC0u) << id;
      } else {
        EXPECT_GE(guid0, 0xC0u) << id;
      }
    }
  }
}

TEST(SecurityDir, RefusesBadOptionsBeforeWritingAnything) {
  testing::ScratchDir scratch("secdir");
  const fs::path dir = scratch.path() / "swarm";
  EXPECT_THROW(init_security_dir(test_swarm("", 1)), std::invalid_argument);
  EXPECT_THROW(init_security_dir(test_swarm(dir.string(), -1)), std::invalid_argument);
  InitOptions o = test_swarm(dir.string(), 1);
  o.valid_days = 0;
  EXPECT_THROW(init_security_dir(o), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir));
}

// --hosts: learner and monitor on the first host, actors on the others
// round-robin; each bundle passes check_identity for its own identities and
// holds no other identity's key.
TEST(SecurityDir, HostBundlesHoldOnlyTheKeysOfTheIdentitiesPlacedThere) {
  testing::ScratchDir scratch("secdir");
  const fs::path dir = scratch.path() / "swarm";
  InitOptions o = test_swarm(dir.string(), 3);
  o.hosts = "base,uav-1,uav-2.field";
  const auto report = init_security_dir(o);
  const std::vector<std::pair<std::string, std::vector<std::string>>> expected{
      {"base", {"learner", "monitor", "actor-2"}},
      {"uav-1", {"actor-0"}},
      {"uav-2.field", {"actor-1"}}};
  ASSERT_EQ(report.placement.size(), 5u);
  EXPECT_EQ(report.placement[4].identity, "actor-2");
  EXPECT_EQ(report.placement[4].host, "base");
  for (const auto& [host, ids] : expected) {
    const fs::path bundle = dir / "hosts" / host;
    for (const char* f :
         {"identity_ca.pem", "permissions_ca.pem", "governance.xml", "governance.p7s"}) {
      EXPECT_EQ(testing::slurp(bundle / f), testing::slurp(dir / f)) << host << " " << f;
    }
    EXPECT_FALSE(fs::exists(bundle / "ca")) << host;
    EXPECT_FALSE(fs::exists(bundle / "swarm.conf")) << host;
    std::size_t identities = 0;
    for (const auto& entry : fs::directory_iterator(bundle)) identities += entry.is_directory();
    EXPECT_EQ(identities, ids.size()) << host;
    for (const auto& id : ids) {
      EXPECT_EQ(mode_of(bundle / id / "key.pem"), 0600u) << host << " " << id;
      EXPECT_EQ(testing::slurp(bundle / id / "key.pem"), testing::slurp(dir / id / "key.pem"));
      for (const char* vendor : kCertificateVendors) {
        EXPECT_NO_THROW(check_identity(bundle.string(), id, vendor)) << host << " " << id;
      }
    }
  }
  EXPECT_FALSE(fs::exists(dir / "hosts" / "uav-1" / "learner"));
  EXPECT_FALSE(fs::exists(dir / "hosts" / "base" / "actor-0"));

  // Re-running keeps a bundle's key; a bundle key that differs is refused, not replaced.
  const fs::path bundle_key = dir / "hosts" / "uav-1" / "actor-0" / "key.pem";
  init_security_dir(o);
  EXPECT_EQ(testing::slurp(bundle_key), testing::slurp(dir / "actor-0" / "key.pem"));
  fs::permissions(bundle_key, fs::perms::owner_write, fs::perm_options::add);
  { std::ofstream(bundle_key, std::ios::app) << "\n"; }
  const std::string changed = testing::slurp(bundle_key);
  try {
    init_security_dir(o);
    ADD_FAILURE() << "a differing bundle key was accepted";
  } catch (const SecurityError& e) {
    EXPECT_NE(std::string(e.what()).find(bundle_key.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(testing::slurp(bundle_key), changed);
}

TEST(SecurityDir, OneHostTakesEveryIdentity) {
  const auto placement = place_identities({"solo"}, 2, 2);
  ASSERT_EQ(placement.size(), 7u);  // learner, monitor, mission, 2 actors, 2 UAVs
  for (const auto& p : placement) EXPECT_EQ(p.host, "solo") << p.identity;
}

// --uavs N: a fielded mission's identities, the mission beside the learner
// and uav-K on actor-K's host (a vehicle trains as actor-K, flies as uav-K).
TEST(SecurityDir, UavsGetTheMissionAndOneIdentityEachPlacedLikeTheActors) {
  testing::ScratchDir scratch("secdir");
  const fs::path dir = scratch.path() / "swarm";
  InitOptions o = test_swarm(dir.string(), 2, 2);
  o.hosts = "base,v1,v2";
  const auto report = init_security_dir(o);
  for (const std::string id : {"mission", "uav-0", "uav-1"}) {
    EXPECT_NE(std::find(report.created.begin(), report.created.end(), id), report.created.end())
        << id;
    for (const char* vendor : kCertificateVendors)
      EXPECT_NO_THROW(check_identity(dir.string(), id, vendor)) << id << " " << vendor;
  }
  EXPECT_FALSE(fs::exists(dir / "uav-2"));
  EXPECT_TRUE(fs::exists(dir / "hosts" / "base" / "mission" / "key.pem"));
  EXPECT_TRUE(fs::exists(dir / "hosts" / "v1" / "uav-0" / "key.pem"));
  EXPECT_TRUE(fs::exists(dir / "hosts" / "v2" / "uav-1" / "key.pem"));
  EXPECT_FALSE(fs::exists(dir / "hosts" / "v1" / "uav-1"));
  o.uavs = 65;
  EXPECT_THROW(init_security_dir(o), std::invalid_argument);
}

// A directory whose governance predates the mission topics gets the current
// one on the next init, with the protection it was made with; a current one
// is kept as it is.
TEST(SecurityDir, AnOldGovernanceIsBroughtUpToDateKeepingItsProtection) {
  testing::ScratchDir scratch("secdir");
  const fs::path dir = scratch.path() / "swarm";
  InitOptions o = test_swarm(dir.string(), 1);
  o.protection = Protection::full;
  init_security_dir(o);
  const std::string current = testing::slurp(dir / "governance.xml");
  EXPECT_EQ(current, governance_xml(Protection::full));
  o.protection = Protection::data;
  auto report = init_security_dir(o);
  EXPECT_NE(std::find(report.kept.begin(), report.kept.end(), "governance"), report.kept.end());
  // An older swarmrl's: the same rules without the mission topics.
  std::string older = current;
  older.erase(older.find("        <topic_rule><topic_expression>swarmrl/mission_state"),
              older.find("      </topic_access_rules>") -
                  older.find("        <topic_rule><topic_expression>swarmrl/mission_state"));
  ASSERT_EQ(older.find("swarmrl/uav_command"), std::string::npos);
  { std::ofstream(dir / "governance.xml") << older; }
  report = init_security_dir(o);
  EXPECT_NE(std::find(report.created.begin(), report.created.end(), "governance (updated)"),
            report.created.end());
  EXPECT_EQ(testing::slurp(dir / "governance.xml"), current);  // still full
}

TEST(SecurityDir, BadHostNamesAreRefusedBeforeWritingAnything) {
  testing::ScratchDir scratch("secdir");
  const fs::path dir = scratch.path() / "swarm";
  for (const std::string& bad :
       std::vector<std::string>{"", "a,,b", "a,b,", "a b", "a/b", "..", "-a", "a-", "a..b", "uav_1",
                                "a,b,a", std::string(64, 'x')}) {
    InitOptions o = test_swarm(dir.string(), 1);
    o.hosts = bad.empty() ? "," : bad;
    try {
      init_security_dir(o);
      ADD_FAILURE() << "--hosts '" << o.hosts << "' accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--hosts '" + o.hosts + "'"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_EQ(parse_hosts("10.0.0.2,h2,A-1.b"),
            (std::vector<std::string>{"10.0.0.2", "h2", "A-1.b"}));
}

}  // namespace
}  // namespace swarmrl::security
