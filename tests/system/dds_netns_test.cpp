// DDS across test hosts in network namespaces, below swarmrl
// (tests/system/dds_netns.sh): multicast discovery works between hosts, is
// really off on a network without multicast, and static peers replace it.
#include <gtest/gtest.h>

#include <string>

#include "tests/system/system_run.h"

namespace swarmrl::system_test {
namespace {

TEST(DdsNetns, DiscoveryAcrossHostsWithAndWithoutMulticast) {
  if (!is_root()) GTEST_SKIP() << "network namespaces need root";
  const ScriptResult r = run_script("dds_netns.sh");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("multicast network:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no peers: 0 round trips"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("static peers:"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace swarmrl::system_test

namespace swarmrl::system_test {
namespace {

// deploy/fastdds_loopback.xml (compose test, one-host setups) binds Fast DDS
// to 127.0.0.1 only; the default binds every interface (the control).
TEST(DdsNetns, LoopbackProfileKeepsFastDdsOffOtherInterfaces) {
  if (!is_root()) GTEST_SKIP() << "network namespaces need root";
  const ScriptResult r = run_script("loopback_profile.sh", SWARMRL_BINARY_DIR "/bin/swarmrl");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("with deploy/fastdds_loopback.xml: 127.0.0.1:"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace swarmrl::system_test
