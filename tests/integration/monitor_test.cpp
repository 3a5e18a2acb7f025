// `swarmrl monitor --once` as a separate process sees a live run: its alive
// actors and the learner's progress, and nothing of another run (domains
// 152..153); with --mission, the grid of a live fielded mission (90..91).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <thread>

#include "tests/common/files.h"
#include "tests/common/swarmrl_binary.h"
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

// `swarmrl monitor --mission NAME --once` beside `swarmrl mission --launch`
// (a one-iteration checkpoint, episodes enough to outlast the monitor).
class MissionMonitorTest : public ::testing::TestWithParam<std::string> {};

TEST_P(MissionMonitorTest, DrawsTheGridOfALiveMission) {
  testing::ScratchDir dir("monitor_mission", /*keep_on_failure=*/true);
  const std::string& config = testing::kTinyConfig;
  const auto trained = testing::run_swarmrl(
      "train --local --config " + config + " --runs-dir " + dir.path().string() +
      " --run tiny --set trainer.iterations=1 --set trainer.eval_episodes=0");
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  const std::string checkpoint = dir.file("tiny/checkpoints/latest.ckpt");
  const std::string name = testing::test_partition("watched_mission");
  const std::string domain = std::to_string(testing::test_domain(90, GetParam()));
  const std::string log = dir.file("mission.jsonl");
  testing::ChildProcess mission(
      {"mission", "--config", config, "--checkpoint", checkpoint, "--launch", "--mission", name,
       "--transport", GetParam(), "--domain", domain, "--episodes", "100000", "--log", log, "--set",
       "mission.join_timeout_s=30"},
      dir.file("mission.out"));
  // Flying: the (buffered) episode log has reached the disk.
  const auto flying_by = std::chrono::steady_clock::now() + 60s;
  while (!std::filesystem::exists(log) || std::filesystem::file_size(log) == 0) {
    ASSERT_TRUE(mission.running()) << mission.log();
    ASSERT_LT(std::chrono::steady_clock::now(), flying_by) << "the mission never flew\n"
                                                           << mission.log();
    std::this_thread::sleep_for(20ms);
  }
  testing::ChildProcess monitor({"monitor", "--mission", name, "--transport", GetParam(),
                                 "--domain", domain, "--once", "--duration", "3"},
                                dir.file("monitor.out"));
  ASSERT_EQ(monitor.wait(30s), 0) << monitor.log();
  const std::string out = monitor.log();
  EXPECT_NE(out.find("mission " + name + ": episode "), std::string::npos) << out;
  EXPECT_NE(out.find("free cells"), std::string::npos) << out;
  EXPECT_EQ(out.find("waiting for mission"), std::string::npos) << out;
  EXPECT_EQ(out.find("\033[2J"), std::string::npos) << "a file is no terminal: no clearing\n"
                                                    << out;
  // tiny.pbtxt's 5 x 5 field, north on top: rows y = 4 .. 0 of five cells,
  // one obstacle among them, and the two UAVs (a digit, or x if down).
  const std::regex row(R"(^   ([0-4])  ([.:#01x]) ([.:#01x]) ([.:#01x]) ([.:#01x]) ([.:#01x])$)");
  std::istringstream lines(out);
  std::string grid;
  int next_row = 4;
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    EXPECT_EQ(m[1].str(), std::to_string(next_row)) << out;
    --next_row;
    for (std::size_t c = 2; c < m.size(); ++c) grid += m[c].str();
  }
  EXPECT_EQ(next_row, -1) << "five grid rows\n" << out;
  EXPECT_EQ(std::count(grid.begin(), grid.end(), '#'), 1) << out;
  const auto uavs = std::count_if(grid.begin(), grid.end(),
                                  [](char c) { return c == '0' || c == '1' || c == 'x'; });
  EXPECT_GE(uavs, 1) << out;
  EXPECT_LE(uavs, 2) << out;
  for (const std::string id : {"0", "1"}) {
    const std::regex uav_line(
        "\n  uav " + id +
        R"(  at \([0-4],[0-4]\)  condition [01]\.[0-9]{2}  (active|inactive|lost)\n)");
    EXPECT_TRUE(std::regex_search(out, uav_line)) << "uav " << id << "\n" << out;
  }
  EXPECT_TRUE(mission.running()) << mission.log();
  mission.kill(SIGINT);
  EXPECT_TRUE(mission.wait(20s).has_value()) << mission.log();
}

INSTANTIATE_TEST_SUITE_P(Vendors, MissionMonitorTest, ::testing::ValuesIn(testing::vendors()),
                         [](const auto& info) { return info.param; });

// A run or a mission, never both, and never neither: refused at parsing
// (exit 2) with the options named.
TEST(MonitorCli, RefusesBothRunAndMissionAndNeither) {
  const auto both = testing::run_swarmrl("monitor --run x --mission y --once");
  EXPECT_EQ(both.exit_code, 2) << both.output;
  EXPECT_NE(both.output.find("--run excludes --mission"), std::string::npos) << both.output;
  const auto neither = testing::run_swarmrl("monitor --once");
  EXPECT_EQ(neither.exit_code, 2) << neither.output;
  EXPECT_NE(neither.output.find("--run or --mission is required"), std::string::npos)
      << neither.output;
}

}  // namespace
}  // namespace swarmrl
