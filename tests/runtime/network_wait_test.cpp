// transport::make_transport_on_network (runtime/transport/network_wait.h): a
// participant made while the link went down is made again once it is up.
#include "runtime/transport/network_wait.h"

#include <gtest/gtest.h>

#include <deque>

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

TEST(MakeTransportOnNetwork, MadeOnceWhenTheLinkStaysUp) {
  FakeNetwork net{{true}};
  on_network(net, {});
  EXPECT_EQ(net.made, 1);
  EXPECT_EQ(net.asked, 2);  // before, and after it was made
}

// The soak's fault: up at the wait, down by the time the participant chose
// its interfaces; it waits for the link and makes a new one.
TEST(MakeTransportOnNetwork, MadeAgainWhenTheLinkWentDownWhileMaking) {
  FakeNetwork net{{true, false, false, true, true}};
  on_network(net, {});
  EXPECT_EQ(net.made, 2);
  EXPECT_EQ(net.asked, 5);
}

TEST(MakeTransportOnNetwork, LoopbackOnlyNeitherWaitsNorChecks) {
  FakeNetwork net{{false}};
  TransportOptions options;
  options.loopback_only = true;
  on_network(net, options);
  EXPECT_EQ(net.made, 1);
  EXPECT_EQ(net.asked, 0);
}

}  // namespace
}  // namespace swarmrl::transport
