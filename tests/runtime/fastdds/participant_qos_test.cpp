// The Fast DDS participant QoS of transport.loopback_only: UDPv4 bound to
// 127.0.0.1 only, no multicast locator, unicast discovery to the local host,
// with the built-in transports and with deploy/fastdds_profiles.xml; and the
// default (multicast discovery) left alone without it. No participant is
// created: this reads the QoS the backend would create it with.
#include <gtest/gtest.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "runtime/fastdds/internal/participant.h"

namespace swarmrl::fastdds {
namespace {

using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::LocatorList_t;

transport::TransportOptions options(bool loopback_only, const std::string& profile = {}) {
  transport::TransportOptions o;
  o.partition = "qos_test";
  o.loopback_only = loopback_only;
  o.profile_file = profile;
  return o;
}

bool all_loopback(const LocatorList_t& list) {
  for (const auto& locator : list) {
    if (IPLocator::toIPv4string(locator) != "127.0.0.1") return false;
  }
  return true;
}

void expect_loopback_only(const dds::DomainParticipantQos& qos) {
  const auto& transports = qos.transport();
  EXPECT_FALSE(transports.use_builtin_transports)
      << "built-in transports listen on every interface";
  int udp = 0;
  for (const auto& descriptor : transports.user_transports) {
    if (auto d = std::dynamic_pointer_cast<UDPv4TransportDescriptor>(descriptor)) {
      ++udp;
      EXPECT_EQ(d->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
    }
  }
  EXPECT_GE(udp, 1);
  const auto& builtin = qos.wire_protocol().builtin;
  EXPECT_TRUE(builtin.metatrafficMulticastLocatorList.empty());
  EXPECT_TRUE(qos.wire_protocol().default_multicast_locator_list.empty());
  EXPECT_FALSE(builtin.metatrafficUnicastLocatorList.empty());
  EXPECT_TRUE(all_loopback(builtin.metatrafficUnicastLocatorList));
  EXPECT_TRUE(all_loopback(qos.wire_protocol().default_unicast_locator_list));
  ASSERT_FALSE(builtin.initialPeersList.empty());
  EXPECT_TRUE(all_loopback(builtin.initialPeersList));
}

TEST(FastddsParticipantQos, LoopbackOnlyWithBuiltInTransports) {
  expect_loopback_only(participant_qos(options(true)));
}

TEST(FastddsParticipantQos, LoopbackOnlyAlsoRestrictsTheDeployProfile) {
  expect_loopback_only(participant_qos(
      options(true, std::string(SWARMRL_SOURCE_DIR) + "/deploy/fastdds_profiles.xml")));
}

TEST(FastddsParticipantQos, WithoutLoopbackOnlyDiscoveryStaysMulticast) {
  const dds::DomainParticipantQos qos = participant_qos(options(false));
  EXPECT_TRUE(qos.wire_protocol().builtin.initialPeersList.empty());
  for (const auto& descriptor : qos.transport().user_transports) {
    if (auto d = std::dynamic_pointer_cast<UDPv4TransportDescriptor>(descriptor)) {
      EXPECT_TRUE(d->interfaceWhiteList.empty());
    }
  }
}

}  // namespace
}  // namespace swarmrl::fastdds
