// The compose deployment for real (tests/system/compose.sh): the image of
// deploy/Dockerfile around this build's binary, learner + 2 actors from
// deploy/docker-compose.yml with the host-network override, 3 iterations;
// the secure variant; a fielded mission with one container per UAV.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>

#include "tests/system/system_run.h"

namespace swarmrl::system_test {
namespace {

// `compose.sh OUT SWARMRL VARIANT` into a fresh OUT; it must exit 0.
ScriptResult run_compose(const std::string& out, const std::string& variant) {
  const ScriptResult r =
      run_script("compose.sh", out + " " SWARMRL_BINARY_DIR "/bin/swarmrl " + variant);
  EXPECT_EQ(r.exit_code, 0) << r.output << read_text(out + "/compose.log");
  return r;
}

TEST(Compose, LearnerAndTwoActorsTrainInContainers) {
  if (!is_root()) GTEST_SKIP() << "podman needs root here";
  const std::string out = fresh_output_dir("compose");
  const ScriptResult r = run_compose(out, "plain");
  // progress.csv was copied out of the `runs` volume before the tear-down.
  const auto progress = read_csv(out + "/progress.csv");
  ASSERT_EQ(progress.size(), 3u) << r.output;
  for (std::size_t i = 0; i < progress.size(); ++i) {
    EXPECT_EQ(progress[i].at("training_iteration"), std::to_string(i + 1));
    EXPECT_EQ(progress[i].at("alive_actors"), "2") << "iteration " << i + 1;
  }
  // Both actor containers ran and ended by themselves (the learner's stop).
  const std::string containers = read_text(out + "/containers.txt");
  EXPECT_NE(containers.find("_actor_1 Exited (0)"), std::string::npos) << containers;
  EXPECT_NE(containers.find("_actor_2 Exited (0)"), std::string::npos) << containers;
  EXPECT_NE(containers.find("_learner_1 Exited (0)"), std::string::npos) << containers;
}

// deploy/docker-compose.secure.yml: DDS-Security on, each container mounts
// the swarm's public files and only its own identity (never the CA keys).
TEST(Compose, SecureLearnerAndTwoActorsEachMountOnlyTheirOwnKey) {
  if (!is_root()) GTEST_SKIP() << "podman needs root here";
  const std::string out = fresh_output_dir("compose-secure");
  const ScriptResult r = run_compose(out, "secure");
  const auto progress = read_csv(out + "/progress.csv");
  ASSERT_EQ(progress.size(), 3u) << r.output;
  for (std::size_t i = 0; i < progress.size(); ++i) {
    EXPECT_EQ(progress[i].at("alive_actors"), "2") << "iteration " << i + 1;
  }
  const std::string containers = read_text(out + "/containers.txt");
  for (const std::string service : {"learner", "actor-0", "actor-1"}) {
    EXPECT_NE(containers.find("_" + service + "_1 Exited (0)"), std::string::npos) << containers;
  }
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
TEST(Compose, MissionAndOneContainerPerUavFlyTheCheckpoint) {
  if (!is_root()) GTEST_SKIP() << "podman needs root here";
  const std::string out = fresh_output_dir("compose-mission");
  const ScriptResult r = run_compose(out, "mission");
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
  const std::string containers = read_text(out + "/containers.txt");
  for (const std::string service : {"mission", "uav-0", "uav-1"}) {
    EXPECT_NE(containers.find("_" + service + "_1 Exited (0)"), std::string::npos) << containers;
  }
  EXPECT_NE(read_text(out + "/compose.log").find("0 UAV(s) lost"), std::string::npos);
  // The tear-down left no container, volume or image of the test's project.
  EXPECT_EQ(read_text(out + "/leftovers.txt"), "containers 0 volumes 0 images 0\n");
}

}  // namespace
}  // namespace swarmrl::system_test
