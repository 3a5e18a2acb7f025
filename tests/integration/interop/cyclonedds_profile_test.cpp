// deploy/cyclonedds.xml loads through the cyclonedds transport (profile file
// layered over the built-in settings) and carries 8 MB weights; a broken
// profile ends with a clear TransportError, not a crash.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "runtime/transport/transport.h"
#include "runtime/transport/weights_checksum.h"

namespace swarmrl::transport {
namespace {

using namespace std::chrono_literals;

TransportOptions cyclone(int domain) {
  TransportOptions o;
  o.vendor = "cyclonedds";
  o.domain = domain;
  o.partition = "profile_" + std::to_string(domain);
  return o;
}

TEST(CycloneProfile, DeployFileCarriesLargeWeights) {
  auto options = cyclone(221);
  options.profile_file = SWARMRL_SOURCE_DIR "/deploy/cyclonedds.xml";
  auto learner = make_transport(options);
  auto actor = make_transport(options);
  auto writer = learner->make_weights_writer();
  auto reader = actor->make_weights_reader();
  ASSERT_TRUE(writer->wait_for_matched(1, 10s));
  PolicyWeights w;
  w.run_id = options.partition;
  w.policy_version = 1;
  w.params.assign(2'000'000, 0.25f);
  w.params.back() = -1.0f;
  w.learner_id = 1;  // a learner's id and checksum: else not admitted (admission.h)
  w.checksum = weights_checksum(w.params);
  ASSERT_TRUE(writer->write(w));
  PolicyWeights got;
  ASSERT_TRUE(reader->take(got, 10s));
  EXPECT_EQ(got.params, w.params);
}

TEST(CycloneProfile, MalformedProfileIsATransportError) {
  const auto path = std::filesystem::temp_directory_path() / "swarmrl_bad_cyclonedds.xml";
  { std::ofstream(path) << "<CycloneDDS><Domain><General><MaxMessageSize>lots</MaxMessageSize>"; }
  auto options = cyclone(222);
  options.profile_file = path.string();
  try {
    (void)make_transport(options);
    FAIL() << "expected TransportError";
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("cyclonedds"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace swarmrl::transport
