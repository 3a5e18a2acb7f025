// Distributed training across test hosts in network namespaces
// (tests/system/multihost.sh): learner on h1, actors on h2 and h3, with
// multicast discovery, with the Fast DDS Discovery Server or Cyclone static
// peers on a network without multicast, and through a network partition of
// one actor host; secured with multicast and, without it, over Cyclone
// static peers.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/system/system_run.h"

namespace swarmrl::system_test {
namespace {

struct Scenario {
  ScriptResult result;
  std::string out;
  std::vector<CsvRow> progress;
  std::string events;
};

// network namespaces need root.
class MultiHost : public ::testing::Test {
 protected:
  void SetUp() override {}
};

// multihost.sh NAME; every scenario ends by itself, in time, with exit 0.
Scenario run_scenario(const std::string& name) {
  Scenario s;
  s.out = fresh_output_dir("multihost-" + name);
  s.result = run_script("multihost.sh", name + " " + SWARMRL_BINARY_DIR "/bin/swarmrl " + s.out);
  s.progress = read_csv(s.out + "/runs/multihost-" + name + "/progress.csv");
  s.events = read_text(s.out + "/events.txt");
  EXPECT_EQ(s.result.exit_code, 0) << s.result.output;
  return s;
}

// events.txt, the script's account of what happened, holds `text`.
void expect_event(const Scenario& s, const std::string& text) {
  EXPECT_NE(s.events.find(text), std::string::npos) << text << "\nnot in:\n" << s.events;
}

int as_int(const CsvRow& row, const std::string& column) {
  const auto it = row.find(column);
  return it == row.end() ? -1 : std::stoi(it->second);
}

// Every iteration trained on fragments of the current policy from both actors.
void expect_two_actor_iterations(const Scenario& s, std::size_t iterations) {
  ASSERT_EQ(s.progress.size(), iterations) << s.result.output;
  for (std::size_t i = 0; i < s.progress.size(); ++i) {
    const CsvRow& row = s.progress[i];
    EXPECT_EQ(as_int(row, "training_iteration"), static_cast<int>(i + 1));
    EXPECT_EQ(as_int(row, "alive_actors"), 2) << "iteration " << i + 1;
    EXPECT_EQ(as_int(row, "num_fragments"), 2) << "iteration " << i + 1;
  }
}

TEST_F(MultiHost, LearnerAndTwoActorHostsWithMulticastDiscovery) {
  const Scenario s = run_scenario("multicast");
  expect_two_actor_iterations(s, 3);
  expect_event(s, "actor 1 exited 0");
}

TEST_F(MultiHost, DiscoveryServerOnAFourthHostWithoutMulticast) {
  const Scenario s = run_scenario("discovery");
  // The control run proves the network really has no multicast: without the
  // server nobody met and the learner trained nothing until its timeout.
  expect_event(s, "control without discovery server: learner exit 124 after 0 iterations");
  expect_two_actor_iterations(s, 3);
}

// Without multicast Cyclone needs no server: CYCLONEDDS_URI lists the peers.
// (DdsNetns.DiscoveryAcrossHostsWithAndWithoutMulticast shows that without
// peers nobody meets on this network.)
TEST_F(MultiHost, CycloneStaticPeersWithoutMulticast) {
  const Scenario s = run_scenario("cyclone-peers");
  expect_two_actor_iterations(s, 3);
}

// Issue 30 (found by the soak): a learner started while its host's link is
// down waits for it, then trains with both actors. Before, its participant
// was made on loopback only and never met the actors once the link was back.
TEST_F(MultiHost, ALearnerStartedBeforeItsLinkWaitsForItThenTrains) {
  const Scenario s = run_scenario("late-link");
  expect_event(s, "h1 cable up");
  expect_two_actor_iterations(s, 3);
  const std::string learner = read_text(s.out + "/learner.log");
  EXPECT_NE(learner.find("swarmrl learner: no network interface but loopback is up; waiting"),
            std::string::npos)
      << learner;
  EXPECT_NE(learner.find("swarmrl learner: a network interface is up; joining"), std::string::npos)
      << learner;
}

// DDS-Security across hosts: each host holds only the bundle `security init
// --hosts` made for it (the CA keys and the other identities' keys are not
// there) and the swarm trains over it; an actor without credentials on h3
// never joins.
TEST_F(MultiHost, SecureSwarmWithOneBundlePerHost) {
  const Scenario s = run_scenario("secure");
  expect_event(s, "h1 keys: hosts/h1/learner/key.pem hosts/h1/monitor/key.pem \n");
  expect_event(s, "h2 keys: hosts/h2/actor-0/key.pem \n");
  expect_event(s, "h3 keys: hosts/h3/actor-1/key.pem \n");
  // The outsider without credentials on h3 was never a third actor.
  expect_event(s, "outsider actor 2 on h3 without --security");
  expect_two_actor_iterations(s, 3);
}

// A secured swarm on a network without multicast: Fast DDS 2.9.1 has no
// secure Discovery Server (a secured learner given --discovery-server is
// refused with one message), so Cyclone static peers, each host holding only
// its bundle; the outsider without credentials on h3 never joins.
TEST_F(MultiHost, SecureSwarmWithoutMulticastOverCycloneStaticPeers) {
  const Scenario s = run_scenario("secure-peers");
  expect_event(s,
               "secured learner with --discovery-server: exit 1, 1 line(s): swarmrl "
               "learner: error: --discovery-server '10.77.0.4:11811' with DDS-Security");
  EXPECT_NE(read_text(s.out + "/refused-learner.log")
                .find("Fast DDS 2.9.1 has no secure Discovery Server"),
            std::string::npos);
  expect_event(s, "h2 keys: hosts/h2/actor-0/key.pem \n");
  expect_event(s, "cyclonedds with static peers");
  expect_event(s, "outsider actor 2 on h3 without --security");
  expect_two_actor_iterations(s, 3);
}

TEST_F(MultiHost, PartitionedActorHostRejoinsWithLatestWeights) {
  const Scenario s = run_scenario("partition");
  ASSERT_GT(s.progress.size(), 5u) << s.result.output;
  EXPECT_NE(read_text(s.out + "/learner.log").find("actor 1 lost"), std::string::npos);
  // Phases by alive_actors: 2 (before), 1 (during: training went on), 2 (after).
  std::size_t first_single = s.progress.size();
  std::size_t last_single = 0;
  for (std::size_t i = 0; i < s.progress.size(); ++i) {
    if (as_int(s.progress[i], "alive_actors") == 1) {
      first_single = std::min(first_single, i);
      last_single = i;
    }
  }
  ASSERT_LT(first_single, s.progress.size()) << "the partition never showed in progress.csv";
  ASSERT_LT(last_single + 1, s.progress.size()) << "actor 1 never rejoined";
  // Sync mode takes fragments of the current policy version only: after the
  // heal both actors deliver them, so the rejoined actor has the latest weights.
  // (The iteration during which it rejoins began without it: skipped.)
  ASSERT_LT(last_single + 2, s.progress.size()) << "too few iterations after the heal";
  for (std::size_t i = last_single + 2; i < s.progress.size(); ++i) {
    EXPECT_EQ(as_int(s.progress[i], "alive_actors"), 2) << "iteration " << i + 1;
    EXPECT_EQ(as_int(s.progress[i], "num_fragments"), 2) << "iteration " << i + 1;
    EXPECT_EQ(as_int(s.progress[i], "version_diff_max"), 0) << "iteration " << i + 1;
  }
}

}  // namespace
}  // namespace swarmrl::system_test
