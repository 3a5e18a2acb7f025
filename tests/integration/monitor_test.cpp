// `swarmrl monitor --once` as a separate process sees a live run: its alive
// actors and the learner's progress, and nothing of another run (domains
// 152..153); with --mission, the grid of a live fielded mission (90..91),
// secured (214..215).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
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
// No <regex>: g++ 12 warns inside it under the sanitizers (-Werror in CI).
bool one_of(char c, const std::string& set) { return set.find(c) != std::string::npos; }

// "   R  c c c c c": grid row R (0..4) of tiny.pbtxt's 5 x 5 field; its cells
// appended to `cells`.
bool grid_row(const std::string& line, int& row, std::string& cells) {
  if (line.size() != 15 || line.compare(0, 3, "   ") != 0 || !one_of(line[3], "01234") ||
      line.compare(4, 2, "  ") != 0)
    return false;
  for (std::size_t c = 6; c < 15; c += 2) {
    if (!one_of(line[c], ".:#01x") || (c + 1 < 15 && line[c + 1] != ' ')) return false;
  }
  row = line[3] - '0';
  for (std::size_t c = 6; c < 15; c += 2) cells += line[c];
  return true;
}

// "  uav I  at (X,Y)  condition D.DD  active|inactive|lost" for UAV `id`.
bool has_uav_line(const std::string& out, char id) {
  std::istringstream lines(out);
  for (std::string l; std::getline(lines, l);) {
    const std::string head = std::string("  uav ") + id + "  at (";
    if (l.size() < head.size() + 26 || l.compare(0, head.size(), head) != 0) continue;
    const std::string rest = l.substr(head.size());  // "X,Y)  condition D.DD  STATE"
    if (!one_of(rest[0], "01234") || rest[1] != ',' || !one_of(rest[2], "01234") ||
        rest.compare(3, 13, ")  condition ") != 0)
      continue;
    const std::string c = rest.substr(16, 4);
    if (!one_of(c[0], "01") || c[1] != '.' || !std::isdigit(c[2]) || !std::isdigit(c[3])) continue;
    const std::string state = rest.substr(20);
    if (state == "  active" || state == "  inactive" || state == "  lost") return true;
  }
  return false;
}

// A fielded mission of tiny.pbtxt flying (`mission --launch`, a
// one-iteration checkpoint, episodes enough to outlast any monitor).
class LiveMission {
 public:
  LiveMission(const testing::ScratchDir& dir, const std::string& name, const std::string& vendor,
              const std::string& domain, const std::vector<std::string>& extra = {}) {
    const auto trained = testing::run_swarmrl(
        "train --local --config " + testing::kTinyConfig + " --runs-dir " + dir.path().string() +
        " --run tiny --set trainer.iterations=1 --set trainer.eval_episodes=0");
    EXPECT_EQ(trained.exit_code, 0) << trained.output;
    const std::string log = dir.file("mission.jsonl");
    std::vector<std::string> args{"mission",
                                  "--config",
                                  testing::kTinyConfig,
                                  "--checkpoint",
                                  dir.file("tiny/checkpoints/latest.ckpt"),
                                  "--launch",
                                  "--mission",
                                  name,
                                  "--transport",
                                  vendor,
                                  "--domain",
                                  domain,
                                  "--episodes",
                                  "100000",
                                  "--log",
                                  log,
                                  "--set",
                                  "mission.join_timeout_s=30"};
    args.insert(args.end(), extra.begin(), extra.end());
    process_ = std::make_unique<testing::ChildProcess>(args, dir.file("mission.out"));
    // Flying: the (buffered) episode log has reached the disk.
    const auto flying_by = std::chrono::steady_clock::now() + 60s;
    while (!std::filesystem::exists(log) || std::filesystem::file_size(log) == 0) {
      if (!process_->running() || std::chrono::steady_clock::now() > flying_by) {
        ADD_FAILURE() << "the mission never flew\n" << process_->log();
        return;
      }
      std::this_thread::sleep_for(20ms);
    }
    flying_ = true;
  }
  ~LiveMission() {
    process_->kill(SIGINT);
    EXPECT_TRUE(process_->wait(20s).has_value()) << process_->log();
  }
  bool flying() const { return flying_; }
  testing::ChildProcess& process() { return *process_; }

 private:
  std::unique_ptr<testing::ChildProcess> process_;
  bool flying_ = false;
};

std::string watch(const testing::ScratchDir& dir, const std::string& out_name,
                  std::vector<std::string> args) {
  args.insert(args.end(), {"--once", "--duration", "3"});
  testing::ChildProcess monitor(args, dir.file(out_name));
  EXPECT_EQ(monitor.wait(30s), 0) << monitor.log();
  return monitor.log();
}

class MissionMonitorTest : public ::testing::TestWithParam<std::string> {};

TEST_P(MissionMonitorTest, DrawsTheGridOfALiveMission) {
  testing::ScratchDir dir("monitor_mission", /*keep_on_failure=*/true);
  const std::string name = testing::test_partition("watched_mission");
  const std::string domain = std::to_string(testing::test_domain(90, GetParam()));
  LiveMission mission(dir, name, GetParam(), domain);
  ASSERT_TRUE(mission.flying());
  const std::string out =
      watch(dir, "monitor.out",
            {"monitor", "--mission", name, "--transport", GetParam(), "--domain", domain});
  EXPECT_NE(out.find("mission " + name + ": episode "), std::string::npos) << out;
  EXPECT_NE(out.find("free cells"), std::string::npos) << out;
  EXPECT_EQ(out.find("waiting for mission"), std::string::npos) << out;
  EXPECT_EQ(out.find("\033[2J"), std::string::npos) << "a file is no terminal: no clearing\n"
                                                    << out;
  // North on top: rows y = 4 .. 0 of five cells, one obstacle among them, and
  // the two UAVs (a digit, or x if down).
  std::istringstream lines(out);
  std::string grid;
  int next_row = 4;
  for (std::string line; std::getline(lines, line);) {
    int row = -1;
    if (!grid_row(line, row, grid)) continue;
    EXPECT_EQ(row, next_row) << out;
    --next_row;
  }
  EXPECT_EQ(next_row, -1) << "five grid rows\n" << out;
  EXPECT_EQ(std::count(grid.begin(), grid.end(), '#'), 1) << out;
  const auto uavs = std::count_if(grid.begin(), grid.end(),
                                  [](char c) { return c == '0' || c == '1' || c == 'x'; });
  EXPECT_GE(uavs, 1) << out;
  EXPECT_LE(uavs, 2) << out;
  for (const char id : {'0', '1'})
    EXPECT_TRUE(has_uav_line(out, id)) << "uav " << id << "\n" << out;
  EXPECT_TRUE(mission.process().running()) << mission.process().log();
}

// A secured mission (`security init --uavs 2`, domains 214..215): the
// `monitor` identity draws it; a monitor without credentials sees nothing.
TEST_P(MissionMonitorTest, ASecuredMissionIsDrawnForTheMonitorIdentityOnly) {
  testing::ScratchDir dir("monitor_secure", /*keep_on_failure=*/true);
  const std::string keys = dir.file("keys");
  const auto init =
      testing::run_swarmrl("security init --dir " + keys + " --actors 0 --uavs 2 2>&1");
  ASSERT_EQ(init.exit_code, 0) << init.output;
  const std::string name = testing::test_partition("secure_watch");
  const std::string domain = std::to_string(testing::test_domain(214, GetParam()));
  LiveMission mission(dir, name, GetParam(), domain, {"--security", keys});
  ASSERT_TRUE(mission.flying());
  const std::vector<std::string> monitor{"monitor",  "--mission", name,  "--transport",
                                         GetParam(), "--domain",  domain};
  auto secured = monitor;
  secured.insert(secured.end(), {"--security", keys});
  const std::string seen = watch(dir, "secured.out", secured);
  EXPECT_NE(seen.find("mission " + name + ": episode "), std::string::npos) << seen;
  EXPECT_TRUE(has_uav_line(seen, '1')) << seen;
  const std::string outsider = watch(dir, "outsider.out", monitor);
  EXPECT_NE(outsider.find("waiting for mission"), std::string::npos) << outsider;
  EXPECT_EQ(outsider.find("free cells"), std::string::npos) << outsider;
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
