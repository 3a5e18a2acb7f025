// The compose deployment for real (tests/system/compose.sh): the image of
// deploy/Dockerfile around this build's binary, learner + 2 actors from
// deploy/docker-compose.yml with the host-network override, 3 iterations;
// the secure variant; a fielded mission with one container per UAV.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>

#include "tests/system/system_run.h"

namespace swarmrl::system_test {
namespace {

// podman needs root here.
class Compose : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!is_root()) GTEST_SKIP() << "podman needs root here";
  }
};

struct ComposeRun {
  std::string out;  // compose.sh's output folder
  ScriptResult result;
};

// `compose.sh OUT SWARMRL VARIANT` into a fresh OUT named `name`; it must exit 0.
ComposeRun run_compose(const std::string& name, const std::string& variant) {
  const std::string out = fresh_output_dir(name);
  ScriptResult r = run_script("compose.sh", out + " " SWARMRL_BINARY_DIR "/bin/swarmrl " + variant);
  EXPECT_EQ(r.exit_code, 0) << r.output << read_text(out + "/compose.log");
  return {out, std::move(r)};
}

// progress.csv, copied out of the `runs` volume before the tear-down: three
// iterations, both actors alive in each.
void expect_three_iterations_of_two_actors(const std::string& out, const ScriptResult& r) {
  const auto progress = read_csv(out + "/progress.csv");
  ASSERT_EQ(progress.size(), 3u) << r.output;
  for (std::size_t i = 0; i < progress.size(); ++i) {
    EXPECT_EQ(progress[i].at("training_iteration"), std::to_string(i + 1));
    EXPECT_EQ(progress[i].at("alive_actors"), "2") << "iteration " << i + 1;
  }
}

// Every container of `names` (service_replica) ran and ended by itself, exit 0.
void expect_exited_cleanly(const std::string& out, std::initializer_list<const char*> names) {
  const std::string containers = read_text(out + "/containers.txt");
  for (const std::string name : names) {
    EXPECT_NE(containers.find("_" + name + " Exited (0)"), std::string::npos) << containers;
  }
}

TEST_F(Compose, LearnerAndTwoActorsTrainInContainers) {
  const auto [out, r] = run_compose("compose", "plain");
  expect_three_iterations_of_two_actors(out, r);
  // Both actor containers ended by themselves (the learner's stop).
  expect_exited_cleanly(out, {"actor_1", "actor_2", "learner_1"});
}

// deploy/docker-compose.secure.yml: DDS-Security on, each container mounts
// the swarm's public files and only its own identity (never the CA keys).
TEST_F(Compose, SecureLearnerAndTwoActorsEachMountOnlyTheirOwnKey) {
  const auto [out, r] = run_compose("compose-secure", "secure");
  expect_three_iterations_of_two_actors(out, r);
  expect_exited_cleanly(out, {"learner_1", "actor-0_1", "actor-1_1"});
  // mounts.txt: one line per container, "NAME SOURCE:DESTINATION ...".
  const std::string mounts = read_text(out + "/mounts.txt");
  const std::string keys = out + "/keys/";
  for (const std::string own : {"learner", "actor-0", "actor-1"}) {
    const auto at = mounts.find("_" + own + "_1 ");
    ASSERT_NE(at, std::string::npos) << mounts;
    const std::string line = mounts.substr(at, mounts.find('\n', at) - at);
    EXPECT_NE(line.find(keys + own + ":/etc/swarmrl/security/" + own), std::string::npos) << line;
    EXPECT_NE(line.find(keys + "governance.p7s:"), std::string::npos) << line;
    EXPECT_EQ(line.find(keys + "ca"), std::string::npos) << line;
    for (const std::string other : {"learner", "actor-0", "actor-1", "monitor"}) {
      if (other == own) continue;
      EXPECT_EQ(line.find(keys + other), std::string::npos) << line;
    }
  }
}

// deploy/docker-compose.mission.yml: the mission container and one container
// per UAV (each its own `swarmrl uav`, one DDS participant) fly 3 episodes of
// a checkpoint; greedy moves, so the log is the rollout's of the same mission.
// The mission log of a compose mission run: the rollout's, both UAV
// containers acting at step 1 of each of the 3 episodes, every container
// ended by itself, nothing left behind.
void expect_the_rollouts_mission(const std::string& out, const ScriptResult& r) {
  const std::string log = read_text(out + "/mission.jsonl");
  ASSERT_FALSE(log.empty()) << r.output << read_text(out + "/compose.log");
  EXPECT_EQ(log, read_text(out + "/rollout.jsonl"));
  int ends = 0, first_steps = 0;
  std::istringstream in(log);
  for (std::string text; std::getline(in, text);) {
    const auto line = nlohmann::json::parse(text);
    ends += line["type"] == "end";
    if (line["type"] != "step" || line["t"] != 1) continue;
    ++first_steps;
    EXPECT_NE(line["actions"][0], -1) << text;  // both UAV containers acted
    EXPECT_NE(line["actions"][1], -1) << text;
  }
  EXPECT_EQ(ends, 3);
  EXPECT_EQ(first_steps, 3);
  expect_exited_cleanly(out, {"mission_1", "uav-0_1", "uav-1_1"});
  EXPECT_NE(read_text(out + "/compose.log").find("0 UAV(s) lost"), std::string::npos);
  // The tear-down left no container, volume or image of the test's project.
  EXPECT_EQ(read_text(out + "/leftovers.txt"), "containers 0 volumes 0 images 0\n");
}

TEST_F(Compose, MissionAndOneContainerPerUavFlyTheCheckpoint) {
  const auto [out, r] = run_compose("compose-mission", "mission");
  expect_the_rollouts_mission(out, r);
  EXPECT_NE(read_text(out + "/networks.txt").find("_uav-0_1 host"), std::string::npos)
      << read_text(out + "/networks.txt");
}

// The compose file alone, as a user runs it with docker compose: each
// container on the project's own bridge network (its own address), the DDS
// participants finding each other by multicast on that bridge.
TEST_F(Compose, MissionOverTheProjectsBridgeNetwork) {
  const auto [out, r] = run_compose("compose-mission-bridge", "mission-bridge");
  expect_the_rollouts_mission(out, r);
  const std::string networks = read_text(out + "/networks.txt");
  for (const std::string c : {"mission_1", "uav-0_1", "uav-1_1"}) {
    const auto at = networks.find("_" + c + " ");
    ASSERT_NE(at, std::string::npos) << networks;
    const std::string line = networks.substr(at, networks.find('\n', at) - at);
    EXPECT_NE(line.find(" bridge "), std::string::npos) << line;
    EXPECT_NE(line.find("_default"), std::string::npos) << line;  // the project's network
  }
}

}  // namespace
}  // namespace swarmrl::system_test
