// `swarmrl monitor --once` as a separate process sees a live run: its alive
// actors and the learner's progress, and nothing of another run.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/integration/dds_test_util.h"
#include "tests/integration/process_harness.h"

namespace swarmrl {
namespace {

using namespace std::chrono_literals;

class MonitorTest : public ::testing::TestWithParam<std::string> {};

TEST_P(MonitorTest, ShowsAliveActorsAndLearnerProgress) {
  const auto dir = std::filesystem::temp_directory_path() / ("swarmrl_mon_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string& config = testing::kTinyConfig;
  const std::string domain = std::to_string(testing::test_domain(152, GetParam()));
  const std::vector<std::string> flags{"--config", config, "--run", "watched", "--transport", GetParam(),
                                       "--domain", domain, "--set", "trainer.iterations=100000"};
  auto with = [&](std::vector<std::string> head) {
    head.insert(head.end(), flags.begin(), flags.end());
    return head;
  };
  testing::ChildProcess learner(with({"learner", "--quiet", "--runs-dir", dir.string()}), (dir / "l.log").string());
  testing::ChildProcess a0(with({"actor", "--actor-id", "0"}), (dir / "a0.log").string());
  testing::ChildProcess a1(with({"actor", "--actor-id", "1"}), (dir / "a1.log").string());
  ASSERT_TRUE(testing::wait_for_rows((dir / "watched" / "progress.csv").string(), 2, 30s)) << learner.log();
  testing::ChildProcess monitor({"monitor", "--run", "watched", "--transport", GetParam(), "--domain", domain,
                                 "--once", "--duration", "2.5"},
                                (dir / "monitor.log").string());
  ASSERT_EQ(monitor.wait(20s), 0) << monitor.log();
  const std::string out = monitor.log();
  EXPECT_NE(out.find("run watched: 2 actor(s) alive"), std::string::npos) << out;
  EXPECT_NE(out.find("learner: training"), std::string::npos) << out;
  EXPECT_NE(out.find("steps/s"), std::string::npos) << out;

  testing::ChildProcess other({"monitor", "--run", "unwatched", "--transport", GetParam(), "--domain", domain,
                               "--once", "--duration", "1.5"},
                              (dir / "other.log").string());
  ASSERT_EQ(other.wait(20s), 0) << other.log();
  EXPECT_NE(other.log().find("0 actor(s) alive"), std::string::npos) << other.log();
  EXPECT_NE(other.log().find("learner: not seen"), std::string::npos) << other.log();
  learner.kill(SIGTERM);
  EXPECT_TRUE(learner.wait(15s).has_value());
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Vendors, MonitorTest, ::testing::ValuesIn(testing::vendors()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace swarmrl
