// The Cyclone configuration string: built-in large-sample settings, the
// profile layered after them, and clear errors for what cannot work.
#include "runtime/cyclonedds/internal/domain_config.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>

namespace swarmrl::cyclonedds {
namespace {

transport::TransportOptions options() {
  transport::TransportOptions o;
  o.vendor = "cyclonedds";
  o.partition = "run";
  return o;
}

TEST(CycloneDomainConfig, BuiltinSetsLargeSampleSettings) {
  const std::string xml = builtin_config_xml(options());
  // The writer history holds at least two 8 MB samples (WhcHigh).
  for (const char* part :
       {"<MaxMessageSize>65500B</MaxMessageSize>", "<FragmentSize>62000B</FragmentSize>",
        "SocketReceiveBufferSize min=\"default\" max=\"4194304B\"",
        "<WhcHigh>33554432B</WhcHigh>"}) {
    EXPECT_NE(xml.find(part), std::string::npos) << part << "\n" << xml;
  }
  // Cyclone splits its configuration list on commas.
  EXPECT_EQ(xml.find(','), std::string::npos) << xml;
}

TEST(CycloneDomainConfig, LoopbackOnlyPinsTheLoopbackInterface) {
  auto o = options();
  EXPECT_EQ(builtin_config_xml(o).find("<NetworkInterface name=\"lo\"/>"), std::string::npos);
  o.loopback_only = true;
  EXPECT_NE(builtin_config_xml(o).find("<NetworkInterface name=\"lo\"/>"), std::string::npos);
}

// Over loopback (no multicast) Cyclone numbers a host's participants and by
// default stops at 9: a swarm of UAV processes needs room for kMaxUavs.
TEST(CycloneDomainConfig, LoopbackLeavesRoomForAWholeSwarmOfParticipants) {
  auto o = options();
  o.loopback_only = false;
  EXPECT_EQ(builtin_config_xml(o).find("MaxAutoParticipantIndex"), std::string::npos);
  o.loopback_only = true;
  const std::string xml = builtin_config_xml(o);
  EXPECT_NE(xml.find("<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>100<"),
            std::string::npos)
      << xml;
}

TEST(CycloneDomainConfig, LeaseIsTwiceTheLivelinessLease) {
  auto o = options();
  o.liveliness_lease_s = 1.5;
  EXPECT_NE(builtin_config_xml(o).find("<LeaseDuration>3000ms</LeaseDuration>"), std::string::npos);
  o.liveliness_lease_s = 0.1;  // never below one second
  EXPECT_NE(builtin_config_xml(o).find("<LeaseDuration>1000ms</LeaseDuration>"), std::string::npos);
}

TEST(CycloneDomainConfig, NoProfileNoEnvironmentIsBuiltinOnly) {
  EXPECT_EQ(domain_config(options(), nullptr), builtin_config_xml(options()));
  EXPECT_EQ(domain_config(options(), ""), builtin_config_xml(options()));
}

TEST(CycloneDomainConfig, EnvironmentUriComesAfterBuiltin) {
  const std::string config = domain_config(options(), "file:///etc/cyclone.xml");
  EXPECT_EQ(config, builtin_config_xml(options()) + ",file:///etc/cyclone.xml");
}

TEST(CycloneDomainConfig, ProfileFileWinsOverEnvironment) {
  const auto path = std::filesystem::temp_directory_path() / "swarmrl_cyclone_profile_test.xml";
  { std::ofstream(path) << "<CycloneDDS/>\n"; }
  auto o = options();
  o.profile_file = path.string();
  const std::string config = domain_config(o, "file:///etc/other.xml");
  EXPECT_EQ(config, builtin_config_xml(o) + ",file://" + path.string());
  std::filesystem::remove(path);
}

// domain_config(o) throws a TransportError whose message names every one of
// `mentions`.
void expect_refused(const transport::TransportOptions& o,
                    std::initializer_list<const char*> mentions) {
  try {
    (void)domain_config(o, nullptr);
    FAIL() << "expected TransportError";
  } catch (const transport::TransportError& e) {
    for (const char* m : mentions)
      EXPECT_NE(std::string(e.what()).find(m), std::string::npos) << e.what();
  }
}

TEST(CycloneDomainConfig, MissingProfileFileIsAClearError) {
  auto o = options();
  o.profile_file = "/nonexistent/swarmrl/cyclonedds.xml";
  expect_refused(o, {"/nonexistent/swarmrl/cyclonedds.xml", "expected"});
}

TEST(CycloneDomainConfig, SharedMemoryOnlyMeansLoopbackOnly) {
  auto o = options();
  EXPECT_EQ(builtin_config_xml(o).find("NetworkInterface"), std::string::npos);
  o.udp = false;
  EXPECT_NE(builtin_config_xml(o).find("<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"),
            std::string::npos);
}

TEST(CycloneDomainConfig, NoTransportIsRefused) {
  auto o = options();
  o.udp = false;
  o.shared_memory = false;
  expect_refused(o, {"udp", "expected"});
}

}  // namespace
}  // namespace swarmrl::cyclonedds
