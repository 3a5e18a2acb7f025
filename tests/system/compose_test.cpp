// The compose deployment for real (tests/system/compose.sh): the image of
// deploy/Dockerfile around this build's binary, learner + 2 actors from
// deploy/docker-compose.yml with the host-network override, 3 iterations.
#include <gtest/gtest.h>

#include <string>

#include "system_run.h"

namespace swarmrl::system_test {
namespace {

TEST(Compose, LearnerAndTwoActorsTrainInContainers) {
  if (!is_root()) GTEST_SKIP() << "podman needs root here";
  const std::string out = fresh_output_dir("compose");
  const ScriptResult r = run_script("compose.sh", out + " " SWARMRL_BINARY_DIR "/bin/swarmrl");
  EXPECT_EQ(r.exit_code, 0) << r.output << read_text(out + "/compose.log");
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

}  // namespace
}  // namespace swarmrl::system_test
