// check_identity(): each bad file is named with what is wrong, before any
// participant exists.
#include <gtest/gtest.h>

#include <filesystem>

#include "runtime/security/identity_check.h"
#include "runtime/security/internal/pki.h"
#include "runtime/security/security_dir.h"
#include "runtime/security/security_error.h"
#include "tests/common/files.h"
#include "tests/runtime/security/swarm_options.h"

namespace swarmrl::security {
namespace {

namespace fs = std::filesystem;


class IdentityCheck : public ::testing::Test {
 protected:
  void SetUp() override { init_security_dir(test_swarm(dir_.string(), 1)); }
  // The message check_identity() throws, "" if it passes.
  std::string failure(const std::string& identity = "learner",
                      const std::string& vendor = "fastdds") {
    try {
      check_identity(dir_.string(), identity, vendor);
    } catch (const SecurityError& e) {
      return e.what();
    }
    return {};
  }
  IdentityFiles learner() const { return identity_files(dir_.string(), "learner", "fastdds"); }

  testing::ScratchDir scratch_{"idcheck"};
  const fs::path dir_ = scratch_.path() / "swarm";
};

// `message` contains every one of `parts`.
void expect_message(const std::string& message, std::initializer_list<std::string> parts) {
  EXPECT_FALSE(message.empty());
  for (const auto& part : parts)
    EXPECT_NE(message.find(part), std::string::npos) << message << " / " << part;
}

TEST_F(IdentityCheck, AFreshSwarmPassesForEveryIdentityAndVendor) {
  for (const std::string id : {"learner", "monitor", "actor-0"}) {
    for (const char* vendor : kCertificateVendors)
      EXPECT_EQ(failure(id, vendor), "") << id << vendor;
  }
}

TEST_F(IdentityCheck, MissingFilesAreNamed) {
  expect_message(failure("actor-5"),
                 {(dir_ / "actor-5").string(), "no identity 'actor-5'", "add-actor"});
  fs::remove(learner().identity_certificate);
  expect_message(failure(), {learner().identity_certificate, "missing"});
  EXPECT_EQ(failure("monitor"), "");  // another identity is unaffected
  fs::remove(dir_ / "governance.p7s");
  expect_message(failure("monitor"), {(dir_ / "governance.p7s").string(), "missing"});
}

TEST_F(IdentityCheck, ExpiredCertificateIsNamedWithItsDate) {
  const auto ca_key = pki::read_private_key((dir_ / "ca" / "identity_ca_key.pem").string());
  const auto ca = pki::read_certificate((dir_ / "identity_ca.pem").string());
  const auto key = pki::read_private_key(learner().private_key);
  const auto old = pki::issue_certificate({"learner", "swarmrl test", -1, false, "fastdds 0"},
                                          key.get(), ca.get(), ca_key.get());
  testing::spit(learner().identity_certificate, pki::to_pem(old.get()));
  expect_message(failure(), {learner().identity_certificate, "certificate expired on"});
}

TEST_F(IdentityCheck, KeyOfAnotherIdentityIsAMismatch) {
  fs::copy_file(identity_files(dir_.string(), "actor-0", "fastdds").private_key,
                learner().private_key, fs::copy_options::overwrite_existing);
  expect_message(failure(),
                 {learner().private_key, "not the private key of", learner().identity_certificate});
}

TEST_F(IdentityCheck, CertificateOfAnotherCaIsRefused) {
  const fs::path other = scratch_.path() / "other";
  init_security_dir(test_swarm(other.string(), 1));
  fs::copy_file(identity_files(other.string(), "learner", "fastdds").identity_certificate,
                learner().identity_certificate, fs::copy_options::overwrite_existing);
  expect_message(failure(),
                 {learner().identity_certificate, "not issued by", learner().identity_ca});
}

TEST_F(IdentityCheck, UnsignedGovernanceAndTamperedPermissionsAreRefused) {
  const std::string permissions = testing::slurp(learner().permissions);
  std::string tampered = permissions;
  const auto at = tampered.find("swarmrl/control</topic></topics><partitions>");
  ASSERT_NE(at, std::string::npos);
  tampered.replace(tampered.find("<publish><topics>"), 17,
                   "<publish><topics><topic>swarmrl/trajectories</topic>");
  testing::spit(learner().permissions, tampered);
  expect_message(failure(), {learner().permissions, "signature does not verify"});
  testing::spit(learner().permissions, permissions);
  EXPECT_EQ(failure(), "");

  testing::spit(dir_ / "governance.p7s",
                testing::slurp(dir_ / "governance.xml"));  // the document, unsigned
  expect_message(failure(), {(dir_ / "governance.p7s").string(), "not an S/MIME signed document"});
}

TEST_F(IdentityCheck, PermissionsOfAnotherIdentityGrantNothingToThisCertificate) {
  fs::copy_file(identity_files(dir_.string(), "monitor", "fastdds").permissions,
                learner().permissions, fs::copy_options::overwrite_existing);
  expect_message(failure(), {learner().permissions, "grants no permission to"});
}

}  // namespace
}  // namespace swarmrl::security
