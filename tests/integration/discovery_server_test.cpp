// Fast DDS Discovery Server: a learner and two actors started with
// --discovery-server HOST:PORT (clients of a `fast-discovery-server` on
// loopback) find each other and train.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "dds_test_util.h"
#include "process_harness.h"

namespace swarmrl {
namespace {

using namespace std::chrono_literals;

TEST(DiscoveryServerTest, ClientsOfAServerTrainTogether) {
  const auto vendors = testing::vendors();
  if (std::find(vendors.begin(), vendors.end(), "fastdds") == vendors.end()) GTEST_SKIP() << "no fastdds";
  if (!std::filesystem::exists("/usr/bin/fast-discovery-server")) GTEST_SKIP() << "fastdds-tools missing";
  const auto dir = std::filesystem::temp_directory_path() / ("swarmrl_ds_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string port = std::to_string(12000 + ::getpid() % 2000);
  testing::ChildProcess server({"-i", "0", "-l", "127.0.0.1", "-p", port}, (dir / "server.log").string(),
                               "/usr/bin/fast-discovery-server");
  std::this_thread::sleep_for(300ms);
  const std::string config = std::string(SWARMRL_SOURCE_DIR) + "/tests/integration/tiny.pbtxt";
  testing::ChildProcess train({"train", "--config", config, "--actors", "2", "--run", "ds", "--runs-dir",
                               dir.string(), "--transport", "fastdds", "--domain", "196",
                               "--discovery-server", "127.0.0.1:" + port, "--set", "trainer.eval_episodes=0"},
                              (dir / "train.log").string());
  ASSERT_EQ(train.wait(60s), 0) << train.log();
  const auto csv = testing::read_progress((dir / "ds" / "progress.csv").string());
  ASSERT_EQ(csv.rows.size(), 3u);
  EXPECT_EQ(csv.at(2, "alive_actors"), 2);
  EXPECT_EQ(train.log().find("restarted"), std::string::npos) << train.log();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmrl
