#include "transport_config.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "config_io.h"

namespace swarmrl::process {
namespace {

class TransportConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* v : {"SWARMRL_TRANSPORT", "SWARMRL_DOMAIN_ID", "ROS_DISCOVERY_SERVER"}) ::unsetenv(v);
    config::resolve_defaults(config_);
  }
  void TearDown() override {
    for (const char* v : {"SWARMRL_TRANSPORT", "SWARMRL_DOMAIN_ID", "ROS_DISCOVERY_SERVER"}) ::unsetenv(v);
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

}  // namespace
}  // namespace swarmrl::process
