#include "runtime/process/transport_config.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "idl/config_io.h"

namespace swarmrl::process {
namespace {

class TransportConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* v :
         {"SWARMRL_TRANSPORT", "SWARMRL_DOMAIN_ID", "ROS_DISCOVERY_SERVER", "SWARMRL_SECURITY_DIR"})
      ::unsetenv(v);
    config::resolve_defaults(config_);
  }
  void TearDown() override {
    for (const char* v :
         {"SWARMRL_TRANSPORT", "SWARMRL_DOMAIN_ID", "ROS_DISCOVERY_SERVER", "SWARMRL_SECURITY_DIR"})
      ::unsetenv(v);
  }
  pb::Config config_;
};

TEST_F(TransportConfigTest, ConfigDefaultsAndThePartitionIsTheRun) {
  const auto o = transport_options(config_, "my_run", {});
  EXPECT_EQ(o.partition, "my_run");
  EXPECT_EQ(o.vendor, "fastdds");
  EXPECT_EQ(o.domain, 0);
  EXPECT_TRUE(o.shared_memory);
  EXPECT_TRUE(o.udp);
  EXPECT_EQ(o.shm_segment_bytes, 33554432);
  EXPECT_DOUBLE_EQ(o.liveliness_lease_s, 5.0);
}

TEST_F(TransportConfigTest, FlagBeatsEnvironmentBeatsConfig) {
  config_.mutable_transport()->set_domain(3);
  ::setenv("SWARMRL_DOMAIN_ID", "7", 1);
  ::setenv("SWARMRL_TRANSPORT", "cyclonedds", 1);
  ::setenv("ROS_DISCOVERY_SERVER", "10.0.0.1:11811", 1);
  auto o = transport_options(config_, "r", {});
  EXPECT_EQ(o.domain, 7);
  EXPECT_EQ(o.vendor, "cyclonedds");
  EXPECT_EQ(o.discovery_server, "10.0.0.1:11811");
  TransportFlags flags;
  flags.domain = 9;
  flags.vendor = "fastdds";
  flags.discovery_server = "127.0.0.1:11888";
  o = transport_options(config_, "r", flags);
  EXPECT_EQ(o.domain, 9);
  EXPECT_EQ(o.vendor, "fastdds");
  EXPECT_EQ(o.discovery_server, "127.0.0.1:11888");
}

// A run or mission name is the DDS partition: a wildcard in it would make it
// a pattern that reaches other runs (and, for a mission, other missions' UAVs).
TEST_F(TransportConfigTest, ARunNameWithAPartitionWildcardIsRefused) {
  for (const std::string bad : {"a*", "r?", "m[12]", "x\\y"}) {
    try {
      transport_options(config_, bad, {});
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + bad + "'"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(transport_options(config_, "field-1.m_2", {}).partition, "field-1.m_2");
}

TEST_F(TransportConfigTest, BadEnvironmentValuesAreNamed) {
  ::setenv("SWARMRL_DOMAIN_ID", "seven", 1);
  try {
    transport_options(config_, "r", {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SWARMRL_DOMAIN_ID"), std::string::npos);
  }
  ::setenv("SWARMRL_DOMAIN_ID", "300", 1);
  EXPECT_THROW(transport_options(config_, "r", {}), std::invalid_argument);
  ::unsetenv("SWARMRL_DOMAIN_ID");
  ::setenv("SWARMRL_TRANSPORT", "zenoh", 1);
  EXPECT_THROW(transport_options(config_, "r", {}), std::invalid_argument);
}

TEST_F(TransportConfigTest, SecurityDirFlagBeatsEnvironmentBeatsConfigAndNeedsASecureDomain) {
  EXPECT_EQ(transport_options(config_, "r", {}).security_dir, "");  // off by default
  config_.mutable_transport()->set_security_dir("from_config");
  EXPECT_EQ(transport_options(config_, "r", {}).security_dir, "from_config");
  ::setenv("SWARMRL_SECURITY_DIR", "from_env", 1);
  EXPECT_EQ(transport_options(config_, "r", {}).security_dir, "from_env");
  TransportFlags flags;
  flags.security_dir = "from_flag";
  EXPECT_EQ(transport_options(config_, "r", flags).security_dir, "from_flag");
  flags.domain = 231;  // beyond what the security documents cover
  try {
    transport_options(config_, "r", flags);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("domain 231 with DDS-Security"), std::string::npos)
        << e.what();
  }
  flags.domain = 230;
  EXPECT_EQ(transport_options(config_, "r", flags).domain, 230);
}

// Fast DDS 2.9.1 has no secure Discovery Server: a discovery server and a
// security directory together are refused from whichever sources they come,
// the message naming both; each alone is accepted (never security dropped).
TEST_F(TransportConfigTest, DiscoveryServerWithSecurityIsRefusedNamingBothSources) {
  const auto refusal = [this](const TransportFlags& flags) {
    try {
      transport_options(config_, "r", flags);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  TransportFlags flags;
  flags.discovery_server = "10.0.0.4:11811";
  EXPECT_EQ(transport_options(config_, "r", flags).discovery_server, "10.0.0.4:11811");
  flags.security_dir = "keys";
  std::string why = refusal(flags);
  EXPECT_NE(why.find("--discovery-server '10.0.0.4:11811' with DDS-Security (--security 'keys')"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("Fast DDS 2.9.1 has no secure Discovery Server"), std::string::npos) << why;
  EXPECT_NE(why.find("multicast discovery"), std::string::npos) << why;
  EXPECT_NE(why.find("Cyclone DDS static peers"), std::string::npos) << why;

  // Environment and config: each named as what it is.
  const auto expect_refused_naming = [&refusal](const std::string& names) {
    const std::string text = refusal({});
    EXPECT_NE(text.find(names + ": Fast DDS 2.9.1"), std::string::npos) << text;
  };
  ::setenv("ROS_DISCOVERY_SERVER", "h4:11811", 1);
  config_.mutable_transport()->set_security_dir("/etc/keys");
  expect_refused_naming(
      "ROS_DISCOVERY_SERVER 'h4:11811' with DDS-Security (transport.security_dir '/etc/keys')");
  ::unsetenv("ROS_DISCOVERY_SERVER");
  config_.mutable_transport()->set_discovery_server("h5:11811");
  ::setenv("SWARMRL_SECURITY_DIR", "/run/keys", 1);
  expect_refused_naming(
      "transport.discovery_server 'h5:11811' with DDS-Security (SWARMRL_SECURITY_DIR '/run/keys')");
  ::unsetenv("SWARMRL_SECURITY_DIR");
  config_.mutable_transport()->clear_security_dir();
  EXPECT_EQ(transport_options(config_, "r", {}).discovery_server, "h5:11811");
  config_.mutable_transport()->clear_discovery_server();
  config_.mutable_transport()->set_security_dir("/etc/keys");
  EXPECT_EQ(transport_options(config_, "r", {}).security_dir, "/etc/keys");
}

}  // namespace
}  // namespace swarmrl::process
