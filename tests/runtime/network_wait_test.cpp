// transport::make_transport_on_network (runtime/transport/network_wait.h): a
// participant made while the link went down is made again once it is up.
#include "runtime/transport/network_wait.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace swarmrl::transport {
namespace {

struct FakeNetwork {
  std::deque<bool> answers;  // what network_up() says, in turn; then the last one
  int asked = 0, made = 0;
  bool up() {
    ++asked;
    if (answers.size() > 1) {
      const bool a = answers.front();
      answers.pop_front();
      return a;
    }
    return answers.front();
  }
};

std::unique_ptr<Transport> on_network(FakeNetwork& net, const TransportOptions& options) {
  static const std::atomic<bool> stop{false};
  return make_transport_on_network(
      options, stop, "test", [&net] { return net.up(); },
      [&net](const TransportOptions&) {
        ++net.made;
        return std::unique_ptr<Transport>();
      });
}

// ctest runs every test with SWARMRL_LOOPBACK_ONLY=1 (cmake/swarmrl_test.cmake),
// which skips the wait: unset it, and the vendor profiles, for a test.
class MakeTransportOnNetwork : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : kNames) {
      const char* v = std::getenv(name);
      saved_.push_back(v ? std::optional<std::string>(v) : std::nullopt);
      ::unsetenv(name);
    }
  }
  void TearDown() override {
    for (std::size_t i = 0; i < saved_.size(); ++i) {
      if (saved_[i]) ::setenv(kNames[i], saved_[i]->c_str(), 1);
    }
  }
  static constexpr const char* kNames[] = {"SWARMRL_LOOPBACK_ONLY", "FASTDDS_DEFAULT_PROFILES_FILE",
                                           "FASTRTPS_DEFAULT_PROFILES_FILE", "CYCLONEDDS_URI"};
  std::vector<std::optional<std::string>> saved_;
};

TEST_F(MakeTransportOnNetwork, MadeOnceWhenTheLinkStaysUp) {
  FakeNetwork net{{true}};
  on_network(net, {});
  EXPECT_EQ(net.made, 1);
  EXPECT_EQ(net.asked, 2);  // before, and after it was made
}

// The soak's fault: up at the wait, down by the time the participant chose
// its interfaces; it waits for the link and makes a new one.
TEST_F(MakeTransportOnNetwork, MadeAgainWhenTheLinkWentDownWhileMaking) {
  FakeNetwork net{{true, false, false, true, true}};
  on_network(net, {});
  EXPECT_EQ(net.made, 2);
  EXPECT_EQ(net.asked, 5);
}

TEST_F(MakeTransportOnNetwork, LoopbackOnlyNeitherWaitsNorChecks) {
  FakeNetwork net{{false}};
  TransportOptions options;
  options.loopback_only = true;
  on_network(net, options);
  EXPECT_EQ(net.made, 1);
  EXPECT_EQ(net.asked, 0);
  ::setenv("SWARMRL_LOOPBACK_ONLY", "1", 1);
  on_network(net, {});
  EXPECT_EQ(net.made, 2);
  EXPECT_EQ(net.asked, 0);
}

}  // namespace
}  // namespace swarmrl::transport
